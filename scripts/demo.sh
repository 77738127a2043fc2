#!/usr/bin/env bash
# The main job on the bundled barbell: stretch it 1.5x along its bar with both
# spheres marked important; writes out/barbell_wide.off and out/report/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/car_resize data/barbell.off -o out/barbell_wide.off --scale 1.5 1 1 \
  --important sphere:-1,0,0.45,0.36 --important sphere:1,0,0.45,0.36 --report out/report
echo "wrote out/barbell_wide.off and out/report/ (report.json; resizing.png, distortion.png," \
  "symmetry.png, importance.png, protective_mesh.png; distortion.ply, importance.ply)"
