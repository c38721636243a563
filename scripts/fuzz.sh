#!/usr/bin/env bash
# Builds every libFuzzer target with clang (ASan + UBSan) and runs each for SECONDS (default 120)
# from its seed corpus in tests/fuzz/corpus/<name>/. Prints how long each ran clean.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-120}
if ! log=$(CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPROREFF_FUZZ=ON -DPROREFF_WITH_TORCH=OFF 2>&1); then
  echo "$log" | tail -20; echo "fuzz: configure FAILED"; exit 1
fi
for src in tests/fuzz/*_fuzz.cpp; do
  name=$(basename "$src" .cpp)
  if ! log=$(cmake --build build-fuzz --target "$name" 2>&1); then
    echo "$log" | tail -20; echo "$name: build FAILED"; exit 1
  fi
  corpus=$(mktemp -d)
  seeds=tests/fuzz/corpus/${name%_fuzz}
  [ -d "$seeds" ] && cp -r "$seeds"/. "$corpus"/
  dict=tests/fuzz/${name%_fuzz}.dict
  args=(-max_total_time="$seconds" -max_len=8192)
  [ -f "$dict" ] && args+=(-dict="$dict")
  if build-fuzz/tests/"$name" "${args[@]}" "$corpus" >"build-fuzz/$name.log" 2>&1; then
    echo "$name: ran clean for ${seconds} s ($(grep -o 'Done [0-9]* runs' "build-fuzz/$name.log" | tail -1))"
  else
    echo "$name: FAILED, see build-fuzz/$name.log"; exit 1
  fi
  rm -rf "$corpus"
done
