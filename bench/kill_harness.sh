#!/usr/bin/env bash
# The kill harness's long mode: kills saves, edit runs, tracking runs and autosaves with SIGKILL
# at random moments, TRIALS times each (default 120), and checks every time that the input
# is untouched, nothing half-written shows under a final name and the recovery (--resume, the
# same command again, or the autosave replayed) gives the uninterrupted run's files bit for bit
# (tests/app/kill_harness.h).
# Prints one line of figures per scenario. Needs the release build (tvm_app_tests, tvm).
#   bench/kill_harness.sh [TRIALS]        TVM_KILL_SEED=N picks other moments (default: random)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
trials=${1:-120}
seed=${TVM_KILL_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}
echo "kill harness: $trials trials per scenario, seed $seed"
TVM_KILL_TRIALS=$trials TVM_KILL_SEED=$seed \
  exec "$root/build/release/tests/tvm_app_tests" --gtest_filter='KillHarnessTest.*'
