#!/bin/bash
#SBATCH --job-name=tvm-stitch
#SBATCH --array=@ARRAY@
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=@FARM_DIR@/logs/stitch_%a.log
#SBATCH --cpus-per-task=@CPUS@
#SBATCH --signal=B:TERM@120
@SBATCH_OPTIONS@
# One sequence per array task, after every segment job ended: stitches its segments (a
# segment that did not finish is tracked here first, so a lost node costs time, not the run).
set -u
farm=@FARM@
tvm=@TVM@
source "$farm/jobs/common.sh"
task=$SLURM_ARRAY_TASK_ID
read_task "$task"
echo "tvm farm: task $task: stitching $output (job ${SLURM_ARRAY_JOB_ID}_$task, $(hostname))"
if tracking_complete "$output"; then
  record_exit "track_$task" 0
  exit 0
fi
run_forwarding_term "$tvm" track "$input" --out "$output" --segments @SEGMENTS@ \
  --overlap @OVERLAP@ --quiet @TRACK_OPTIONS@
record_exit "track_$task" "$code"
requeue_if_interrupted "$code"
exit "$code"
