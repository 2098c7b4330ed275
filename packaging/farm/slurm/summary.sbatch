#!/bin/bash
#SBATCH --job-name=tvm-summary
#SBATCH --open-mode=append
#SBATCH --output=@FARM_DIR@/logs/summary.log
@SBATCH_OPTIONS@
# After every tracking and QA task ended, however (afterany): one index of all sequences with
# their metrics and the failures with their reasons (<farm>/index.json, index.txt).
set -u
farm=@FARM@
tvm=@TVM@
"$tvm" farm collect "$farm"
