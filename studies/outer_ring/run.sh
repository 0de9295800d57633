#!/bin/sh
# Issue 12 item 5: the engine bearing with its outer ring free in 5 DOF on a housing support
# (docs/physics.md §10.4), against the seed's fixed outer ring. Runs REVS shaft revolutions of
# `dae` for the fixed ring and for a free ring on a soft and a stiff housing, then `rebdyn
# compare` of their steady-state statistics, and `rebdyn plot` of the soft one. Writes
# compare.csv, compare.json and plots/ here; README.md has the numbers.
# Usage: studies/outer_ring/run.sh [path/to/rebdyn] [REVS]   (defaults build/rebdyn, 20)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rebdyn=${1:-build/rebdyn}
revs=${2:-20}
work=${TMPDIR:-/tmp}/rebdyn-outer-ring
rm -rf "$work" && mkdir -p "$work"
base=$root/data/cases/engine_100mm.yaml
# Housing supports (illustrative, not measured; see README.md): radial and axial stiffness K
# [N/m] (soft: 0.4 and 0.7 of the bearing's own radial and axial stiffness at this operating
# point; stiff: 5 times K_soft), tilt stiffness K (0.1 m)² [N m/rad], damping ratio 0.05.
variant() {  # NAME SUPPORT-OR-EMPTY
  if [ -n "$2" ]; then
    sed -e "s#^lubricant: mil_l_7808#lubricant: $root/data/lubricants/mil_l_7808.yaml#" \
        -e "s#^\(  inner_ring_motion: prescribed\)#\1\n  outer_ring_motion: free\n  outer_ring_support: $2\n #" \
        "$base" > "$work/$1.yaml"
  else
    sed -e "s#^lubricant: mil_l_7808#lubricant: $root/data/lubricants/mil_l_7808.yaml#" \
        "$base" > "$work/$1.yaml"
  fi
  "$rebdyn" run "$work/$1.yaml" --formulation dae --revs "$revs" --settle 4 --no-progress \
    --out "$work/$1" > "$work/$1.log"
  grep "outer ring free" "$work/$1/run.log" || true
}
variant fixed ""
variant soft "{axial_stiffness: 2.0e8, radial_stiffness: 2.0e8, tilt_stiffness: 2.0e6, damping_ratio: 0.05}"
variant stiff "{axial_stiffness: 1.0e9, radial_stiffness: 1.0e9, tilt_stiffness: 1.0e7, damping_ratio: 0.05}"
"$rebdyn" compare "$work/fixed" "$work/soft" "$work/stiff" --settle 4 --out "$work/compare" \
  > "$work/compare.txt"
cat "$work/compare.txt"
cp "$work/compare/compare.csv" "$work/compare/compare.json" "$here/"
mkdir -p "$here/plots" && cp "$work/compare/plots/"*.png "$here/plots/" 2>/dev/null || true
"$rebdyn" plot "$work/soft" > /dev/null
cp "$work/soft/plots/fig09_cage_land.png" "$here/plots/fig09_cage_land_soft.png"
cp "$work/soft/plots/fig17_rings.png" "$here/plots/fig17_rings_soft.png"
for v in fixed soft stiff; do
  grep -E "wall_time_s|\"steps\"" "$work/$v/summary.json" | tr -d ' \n'; echo " ($v)"
done
