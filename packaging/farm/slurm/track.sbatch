#!/bin/bash
#SBATCH --job-name=tvm-track
#SBATCH --array=@ARRAY@
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=@FARM_DIR@/logs/track_%a.log
#SBATCH --cpus-per-task=@CPUS@
#SBATCH --signal=B:TERM@120
@SBATCH_OPTIONS@
# One sequence per array task: `tvm track`, checkpointed frame by frame. A SIGTERM stops it
# cleanly (the time limit sends one 120 s before) and requeues the task, whose rerun
# continues with --resume; a requeue by the scheduler (preemption, a node lost) likewise.
set -u
farm=@FARM@
tvm=@TVM@
source "$farm/jobs/common.sh"
task=$SLURM_ARRAY_TASK_ID
read_task "$task"
echo "tvm farm: task $task: $input -> $output (job ${SLURM_ARRAY_JOB_ID}_$task, restart ${SLURM_RESTART_COUNT:-0}, $(hostname))"
if tracking_complete "$output"; then
  echo "tvm farm: already tracked"
  record_exit "track_$task" 0
  exit 0
fi
if [ -f "$output/tracking.json" ]; then
  echo "tvm farm: resuming"
  run_forwarding_term "$tvm" track "$input" --resume "$output" --quiet
else
  run_forwarding_term "$tvm" track "$input" --out "$output" --quiet @TRACK_OPTIONS@
fi
record_exit "track_$task" "$code"
requeue_if_interrupted "$code"
exit "$code"
