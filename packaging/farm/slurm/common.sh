# Sourced by every job script of a farm submission (tvm farm submit copies it into
# <farm>/jobs/). The scripts are plain files: to run on another scheduler, keep this file and
# rewrite the #SBATCH lines and the variables the scheduler sets (task index, job id).

# The line of tasks.txt for sequence $1 (0-based): input folder, output folder, name.
read_task() {
  IFS=$'\t' read -r input output name < <(sed -n "$(($1 + 1))p" "$farm/tasks.txt")
  if [ -z "${input:-}" ]; then
    echo "tvm farm: no line $(($1 + 1)) in $farm/tasks.txt" >&2
    exit 2
  fi
}

# Runs a command with SIGTERM forwarded to it (scancel --signal=TERM, preemption, the time
# limit's warning): tvm then stops cleanly and leaves its run resumable. Sets $code.
run_forwarding_term() {
  child=""
  stop=""
  trap 'echo "tvm farm: signal received, stopping the run"; stop=1; [ -n "$child" ] && kill -TERM "$child" 2>/dev/null' TERM INT
  "$@" &
  child=$!
  [ -n "$stop" ] && kill -TERM "$child" 2>/dev/null  # a signal before it started
  wait "$child"
  code=$?
  # wait returns when the trap runs; wait again for the command's own exit.
  while kill -0 "$child" 2>/dev/null; do
    wait "$child"
    code=$?
  done
  trap - TERM INT
}

# Records a task's exit code where tvm farm status and collect look for it.
record_exit() {
  mkdir -p "$farm/state"
  echo "$2" >"$farm/state/$1.exit.partial" && mv "$farm/state/$1.exit.partial" "$farm/state/$1.exit"
}

# After a clean stop by a signal (tvm exits 130, or 143 when killed by TERM before it could
# stop cleanly): put this array task back in the queue; its rerun continues the run.
requeue_if_interrupted() {
  if [ "$1" -eq 130 ] || [ "$1" -eq 143 ]; then
    echo "tvm farm: interrupted (exit $1); requeueing ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} to resume"
    scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
    exit 0
  fi
}

# True when the tracked folder $1 holds a complete run.
tracking_complete() {
  [ -f "$1/tracking.json" ] && grep -q '"complete": true' "$1/tracking.json"
}
