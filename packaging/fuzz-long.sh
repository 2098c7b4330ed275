#!/usr/bin/env bash
# The long fuzz campaign (not part of CI): builds the fuzz preset and runs every reader's
# target under ASan + UBSan, one at a time at the lowest priority (the machine is shared),
# for 10^7 inputs (mesh and centers readers) or 10^6 (the others), from the repository's
# seeds plus small real files from ../shared/data when present. Prints inputs and seconds
# per target; fails when any target found something (the inputs are in
# build/fuzz/fuzz-runs/artifacts). Extra arguments name the targets to run (default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset fuzz >/dev/null
nice -n 19 cmake --build --preset fuzz
FUZZ_EXTRA_SEEDS=1 exec nice -n 19 fuzz/run-fuzzers.sh build/fuzz long "$@"
