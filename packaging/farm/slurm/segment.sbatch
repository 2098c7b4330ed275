#!/bin/bash
#SBATCH --job-name=tvm-segment
#SBATCH --array=@ARRAY@
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=@FARM_DIR@/logs/segment_%a.log
#SBATCH --cpus-per-task=@CPUS@
#SBATCH --signal=B:TERM@120
@SBATCH_OPTIONS@
# One segment of one sequence per array task (task = sequence × @SEGMENTS@ + segment), each on
# its own node: `tvm track --segments @SEGMENTS@ --segment k`, checkpointed and requeued as
# track.sbatch is; the stitch job puts each sequence's segments together.
set -u
farm=@FARM@
tvm=@TVM@
source "$farm/jobs/common.sh"
task=$SLURM_ARRAY_TASK_ID
sequence=$((task / @SEGMENTS@))
segment=$((task % @SEGMENTS@))
read_task "$sequence"
echo "tvm farm: task $task: segment $segment of $input -> $output (job ${SLURM_ARRAY_JOB_ID}_$task, restart ${SLURM_RESTART_COUNT:-0}, $(hostname))"
run_forwarding_term "$tvm" track "$input" --out "$output" --segments @SEGMENTS@ \
  --overlap @OVERLAP@ --segment "$segment" --quiet @TRACK_OPTIONS@
record_exit "segment_$task" "$code"
requeue_if_interrupted "$code"
exit "$code"
