#!/usr/bin/env bash
# The kill sweeps as a soak: the CTest kill tests (train, search, extract, human session) with N
# SIGKILLs each instead of their CI counts (10, 10, 10, 30), e.g. `bash scripts/kill_sweep.sh 200`.
# Each kill lands at a random moment; after each one the test checks what is on disk (the model
# loads, no episode is lost or duplicated, every cloud is complete, every written action is kept
# and the session resumes in place), and at the end that the resumed run equals an uninterrupted
# one. Needs the build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-100}
[ "$N" -gt 0 ] 2>/dev/null || { echo "usage: $0 N (kills per sweep, > 0)" >&2; exit 1; }
[ -x build/tests/proreff_app_tests ] || bash scripts/build.sh
export PROREFF_KILLS=$N
build/tests/proreff_app_tests \
  --gtest_filter='TrainCli.KilledAt*:SearchCli.TinyWorldChallengesSearchReport:TinyWorld.ExtractKilled*:HumanStudio.KilledAt*'
