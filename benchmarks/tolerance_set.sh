#!/usr/bin/env bash
# The runs the tolerance rule compares before and after a change to the numerics:
# every scenario in scenarios/ (exact mode as written), the paper's two encounters in
# paper mode, and the look-ahead's acceptance set (60 mixed encounters of seed 4711
# with guidance.verify: plant), each as MCAP logs in OUT/.
#
#     bash benchmarks/tolerance_set.sh OUT_DIR
#     python benchmarks/tolerance.py OLD_DIR/scenarios NEW_DIR/scenarios
#     python benchmarks/tolerance.py OLD_DIR/acceptance NEW_DIR/acceptance
set -euo pipefail
out=${1:?usage: tolerance_set.sh OUT_DIR}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out/scenarios" "$out/acceptance" "$out/yaml"
for s in "$root"/scenarios/*.yaml; do
  cosim run "$s" --log-dir "$out/scenarios" --no-progress > /dev/null
done
for name in pairwise two_targets; do
  sed -e 's/^  mode: exact/  mode: paper/' -e "s/^name: $name/name: $name-paper/" \
    "$root/scenarios/$name.yaml" > "$out/yaml/$name-paper.yaml"
  cosim run "$out/yaml/$name-paper.yaml" --log-dir "$out/scenarios" --no-progress > /dev/null
done
cosim encounters --kind mixed --n 60 --seed 4711 --duration 40 --lead 0.5,8 \
  --cpa 0.55,0.75 --margin 1.0 --set guidance.verify=plant --workers 2 \
  --out "$out/acceptance.csv" --mcap "$out/acceptance" --no-plots --no-progress > "$out/acceptance.txt"
