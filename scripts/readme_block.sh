#!/usr/bin/env bash
# Replaces the block between "<!-- NAME:begin -->" and "<!-- NAME:end -->" in README.md with the
# contents of FILE, so the README's measured tables come from the commands that measure them.
# Usage: bash scripts/readme_block.sh NAME FILE [README]
set -euo pipefail
name=$1
file=$2
readme=${3:-$(dirname "$0")/../README.md}
[ -f "$file" ] || { echo "readme_block: $file: missing" >&2; exit 1; }
grep -q "<!-- $name:begin -->" "$readme" && grep -q "<!-- $name:end -->" "$readme" ||
  { echo "readme_block: $readme has no block '$name'" >&2; exit 1; }
tmp=$(mktemp "$readme.XXXXXX")
awk -v name="$name" -v file="$file" '
  $0 == "<!-- " name ":begin -->" { print; while ((getline line < file) > 0) print line; skip = 1; next }
  $0 == "<!-- " name ":end -->" { skip = 0 }
  !skip { print }
' "$readme" > "$tmp"
mv "$tmp" "$readme"
