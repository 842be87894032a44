#!/usr/bin/env bash
# The README's main command: installs the dependencies, builds Pendular (release
# preset) and runs the main job into out/quickstart/ (or the folder given):
#   1. configs/quickstart.yaml      a small wet sample (2,000 particles, 20 kPa suction)
#   2. configs/quickstart-dry.yaml  its dry twin
# each prepared dense, consolidated to 10 kPa and sheared to 10 % axial strain; then
# plots q and void ratio against axial strain for both (the paper's Fig. 4) and prints
# the wet/dry strength ratio (peak q), and draws the statistics of both runs (the
# paper's Figs. 6-19) into out/quickstart/statistics/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -G Ninja > /dev/null
cmake --build --preset release -j "$(bash scripts/cpu-count.sh)"
bin=build/release/bin/pendular
out=${1:-out/quickstart}
mkdir -p "$out"
for scene in quickstart quickstart-dry; do
  # --force: the main job runs afresh each time (pendular refuses to overwrite a run).
  echo "== pendular run configs/$scene.yaml --out $out/$scene --force"
  "$bin" run "configs/$scene.yaml" --out "$out/$scene" --force
done
/usr/bin/python3 scripts/plot_triaxial.py "$out/fig4_quickstart.png" "$out/quickstart" "$out/quickstart-dry" \
  --labels "wet 20 kPa,dry" --ratio
# The SFF analysis of both runs (the paper's Figs. 6-19 in the quickstart's style).
/usr/bin/python3 scripts/plot_statistics.py "$out/statistics" "$out/quickstart" "$out/quickstart-dry" \
  --labels "wet 20 kPa,dry" > /dev/null
echo "done: $out/fig4_quickstart.png, $out/statistics/*.png, $out/quickstart/summary.json, $out/quickstart-dry/summary.json"
