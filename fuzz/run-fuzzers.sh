#!/usr/bin/env bash
# Runs the libFuzzer targets of a build (the fuzz or asan preset) one at a time, each for a
# fixed number of inputs, starting from its seeds in fuzz/corpus/<target> (never written:
# new inputs go to a scratch copy). Prints one line per target: inputs, seconds, result.
# A crash, leak, sanitizer report, uncaught exception or exceeded heap bound fails the run;
# the input is kept in <out>/artifacts/ (a regression test in tests/pipeline is next).
#
#   fuzz/run-fuzzers.sh BUILD_DIR RUNS [TARGET...]    e.g. build/asan 2000 obj off
#   RUNS may be "long": 10^7 inputs for the mesh and centers readers, 10^6 for the others.
#   FUZZ_OUT (default BUILD_DIR/fuzz-runs) holds the logs, artifacts and grown corpora.
#   FUZZ_EXTRA_SEEDS=1 adds small real files from ../shared/data to the seeds when present.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:?usage: fuzz/run-fuzzers.sh BUILD_DIR RUNS|long [TARGET...]}
runs=${2:?usage: fuzz/run-fuzzers.sh BUILD_DIR RUNS|long [TARGET...]}
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(obj ply off centers_bin centers_xyz tracker_transforms settings_xml edit_log autosave
           mask tracking_json tracking_checkpoint reference_edit ground_truth brush_presets
           material_library review_json center_metrics_cache voxel_grids_cache)
fi
out=${FUZZ_OUT:-$build/fuzz-runs}
mkdir -p "$out/artifacts" "$out/logs"

# Inputs per target in a long run: the readers of the big per-frame files get ten times more.
long_runs() {
  case $1 in
    obj | ply | off | centers_bin | centers_xyz) echo 10000000 ;;
    *) echo 1000000 ;;
  esac
}

# Real files small enough to be seeds (the repository keeps only a few of its own).
extra_seeds() {
  local data=../shared/data
  [ "${FUZZ_EXTRA_SEEDS:-0}" = 1 ] && [ -d "$data" ] || return 0
  case $1 in
    obj) find "$data/prism/meshes" -name '*.obj' -size -4k | head -20 ;;
    centers_bin) find "$data/pent/centers" -name '*.bin' | head -3 ;;
    centers_xyz) find "$data/bcn/centers" -name '*.xyz' -size -16k | head -3 ;;
    settings_xml) find "$data" -name settings.xml ;;
  esac
}

failed=0
for target in "${targets[@]}"; do
  binary=$build/fuzz/fuzz_$target
  [ -x "$binary" ] || { echo "fuzz: $binary not built" >&2; exit 1; }
  count=$runs
  [ "$runs" = long ] && count=$(long_runs "$target")
  work=$out/corpus/$target
  mkdir -p "$work"
  while read -r seed; do
    [ -n "$seed" ] && cp "$seed" "$work/extra-$(basename "$seed")"
  done < <(extra_seeds "$target")
  log=$out/logs/$target.log
  : > "$log"
  start=$(date +%s%N)
  status=0
  executed=0
  note=""
  # libFuzzer's timeout is wall time: on a loaded machine at nice 19 an ordinary input can
  # wait longer than that for the CPU. An input that timed out is replayed alone; when it
  # finishes then, the run goes on from the grown corpus for the inputs still to do.
  while [ "$executed" -lt "$count" ]; do
    status=0
    # -malloc_limit_mb catches one huge allocation before it happens (the heap bound of each
    # target, support/heap_bound.h, catches the sum); inputs up to 8 KiB.
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
    UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
      "$binary" -runs=$((count - executed)) -max_len=8192 -malloc_limit_mb=256 \
      -rss_limit_mb=2048 -timeout="${FUZZ_TIMEOUT:-60}" -print_final_stats=1 \
      -artifact_prefix="$out/artifacts/$target-" "$work" "fuzz/corpus/$target" \
      >> "$log" 2>&1 || status=$?
    units=$(grep -o 'number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
    executed=$((executed + units))
    [ $status -eq 0 ] && break
    slow=$(grep -o 'Test unit written to .*timeout-[0-9a-f]*' "$log" | tail -1 | sed 's/.* //' || true)
    [ -n "$slow" ] || break
    if "$binary" -timeout="${FUZZ_TIMEOUT:-60}" "$slow" >> "$log" 2>&1; then
      note="$note, a timeout replayed alone in time (loaded machine)"
      rm -f "$slow"
      status=0
    else
      break
    fi
  done
  tenths=$((($(date +%s%N) - start) / 100000000))
  seconds=$((tenths / 10)).$((tenths % 10))
  if [ $status -eq 0 ]; then
    printf 'fuzz %-20s %10s inputs %8s s  ok%s\n' "$target" "$executed" "$seconds" "$note"
  else
    failed=1
    printf 'fuzz %-20s %10s inputs %8s s  FAILED (status %d, %s)\n' "$target" "$executed" \
      "$seconds" "$status" "$log"
    grep -m3 -E 'ERROR|runtime error|heap bound|uncaught|out-of-memory|Test unit written' "$log" \
      | sed 's/^/    /' || true
  fi
done
exit $failed
