#!/bin/bash
#SBATCH --job-name=tvm-qa
#SBATCH --array=@ARRAY@
#SBATCH --open-mode=append
#SBATCH --output=@FARM_DIR@/logs/qa_%a.log
#SBATCH --cpus-per-task=@CPUS@
#SBATCH --kill-on-invalid-dep=yes
@SBATCH_OPTIONS@
# Task k runs once tracking task k succeeded (aftercorr): `tvm inspect --report` into
# <farm>/qa/<name>.html and its figures into <farm>/qa/<name>.json. When tracking failed the
# dependency can never be met and the task is cancelled, so the summary still runs.
set -u
farm=@FARM@
tvm=@TVM@
source "$farm/jobs/common.sh"
task=$SLURM_ARRAY_TASK_ID
read_task "$task"
mkdir -p "$farm/qa"
echo "tvm farm: task $task: QA of $output (job ${SLURM_ARRAY_JOB_ID}_$task, $(hostname))"
"$tvm" inspect "$output" --json --report "$farm/qa/$name.html" >"$farm/qa/$name.json.partial"
code=$?
[ "$code" -eq 0 ] && mv "$farm/qa/$name.json.partial" "$farm/qa/$name.json"
record_exit "qa_$task" "$code"
exit "$code"
