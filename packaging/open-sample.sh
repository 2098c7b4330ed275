#!/usr/bin/env bash
# Generates the sample sequence once (a humanoid waving, 120 frames of ~10k vertices with 1000
# tracked centers and ground truth) and opens it in TVM Studio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/release/src/app"
sample="$root/sample/humanoid-wave"
if [ ! -d "$sample" ]; then
  mkdir -p "$root/sample"
  "$bin/tvm" synth "$sample" --clip wave --frames 120 --vertices 10000 --centers 1000 --seed 1
fi
exec "$root/packaging/with-display.sh" "$bin/tvm-studio" "$sample"
