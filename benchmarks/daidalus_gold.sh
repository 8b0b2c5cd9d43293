#!/usr/bin/env bash
# Gold files for the DAA tests (tests/daa/): NASA DAIDALUS v2.0.4's alerting and
# horizontal-direction bands on DAIDALUS's own example encounters and on 50 encounters
# of this project. DAIDALUS is built and run OUTSIDE the project; only its outputs (and
# the .daa inputs written by this project) are committed.
#
#   bash benchmarks/daidalus_gold.sh [DAIDALUS_DIR] [OUT_DIR]
#
# DAIDALUS_DIR (default /work/ext/daidalus) holds the v2.0.4 source, made with e.g.
#   git clone https://github.com/nasa/daidalus && cd daidalus && git checkout v2.0.4
#   (v2.0.4 is commit bd853a959b093350a82a79a95c41f041380b4e70)
# and this script runs `make` in its C++/ if the programs are missing. The DAIDALUS
# example encounters C0_0_120, C1_0_120, H0_0_120 come from its later Scenarios/ (commit
# e043925); set DAIDALUS_SCENARIOS to a folder holding them (default DAIDALUS_DIR/Scenarios).
# OUT_DIR defaults to tests/daa/data. Run from the repository root with the project
# importable (PYTHONPATH=$PWD).
set -euo pipefail
D=${1:-/work/ext/daidalus}
OUT=${2:-tests/daa/data}
SCEN=${DAIDALUS_SCENARIOS:-$D/Scenarios}
PY=${PYTHON:-python}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

if [ ! -x "$D/C++/DaidalusAlerting" ] || [ ! -x "$D/C++/DaidalusBatch" ]; then
  make -C "$D/C++" all
fi
# DO-365B without SUM, hysteresis, persistence and M-of-N off (alerting_m = alerting_n = 1)
CONF=(--conf "$D/Configurations/DO_365B_no_SUM.conf" --hysteresis_time=0[s]
      --persistence_time=0[s] --alerting_m=1 --alerting_n=1 --precision 10)

mkdir -p "$OUT/daidalus" "$OUT/encounters"
# 1. DAIDALUS's examples, rewritten in Euclidean SI (tangent plane at the first ownship)
for f in H1 C0_0_120 C1_0_120 H0_0_120; do
  if [ -f "$SCEN/$f.daa" ]; then
    "$PY" - "$SCEN/$f.daa" "$OUT/daidalus/$f.daa" <<'PYTHON'
import pathlib, sys
from cosim.daafile import format_daa, read_daa
src, dst = sys.argv[1:3]
d = read_daa(src)
note = (f"{pathlib.Path(src).name} (NASA DAIDALUS example) rewritten in Euclidean SI units by "
        "benchmarks/daidalus_gold.sh: tangent plane at the ownship's first position")
pathlib.Path(dst).write_text(format_daa(d.names, d.times, d.position, d.velocity, comment=note))
PYTHON
  fi
done
# 2. 50 of the project's encounters (every kind), flown with guidance, exported at 1 Hz
"$PY" -m cosim.cli encounters --n 50 --seed 27 --mcap "$TMP/enc" --no-plots --workers 1 \
  --no-progress --out "$TMP/enc.csv" > /dev/null
for m in "$TMP"/enc/*.mcap; do
  b=$(basename "$m"); b=${b%%-case*}
  "$PY" -m cosim.cli export-daa "$m" --out "$OUT/encounters/$b.daa" --rate 1 > /dev/null
done
# 3. DAIDALUS on every .daa: the alerting CSV, and the horizontal-direction and the
#    vertical-speed bands from DaidalusBatch's report (its "Time:" lines and "Horizontal
#    Direction Bands:" and "Vertical Speed Bands:" blocks)
for f in "$OUT"/daidalus/*.daa "$OUT"/encounters/*.daa; do
  g=${f%.daa}
  "$D/C++/DaidalusAlerting" "${CONF[@]}" --out "$g.alerting.csv" "$f" 2> /dev/null
  "$D/C++/DaidalusBatch" "${CONF[@]}" --out "$TMP/batch.out" "$f" 2> /dev/null
  awk '/^Time: /{print; next}
       /^Ownship Horizontal Direction:/{print; next}
       /^Horizontal Direction Bands:/{keep=1; print; next}
       keep && /^  \[/{print; next}
       {keep=0}' "$TMP/batch.out" > "$g.hdir.txt"
  awk '/^Time: /{print; next}
       /^Ownship Vertical Speed:/{print; next}
       /^Vertical Speed Bands:/{keep=1; print; next}
       keep && /^  \[/{print; next}
       {keep=0}' "$TMP/batch.out" > "$g.vs.txt"
done
echo "gold files in $OUT: $(ls "$OUT"/*/*.daa | wc -l) encounters"
