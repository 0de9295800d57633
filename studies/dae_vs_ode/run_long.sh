#!/usr/bin/env bash
# Error against cost over 100 shaft revolutions of the engine case (study dae_vs_ode, §13):
# every formulation and both DAE constraints at rtol 1e-3, 1e-4 and 1e-5, against full dynamics
# (CVODE BDF, rtol 1e-6); the steady-state statistics of revolutions 10-100 (`rebdyn compare
# --settle 10`), reduced by `steady_errors` (C++) to the largest relative error of the mean
# metrics and of the event statistics; cost is each run's CPU time (summary.json), one thread.
# Usage (from the repository root, after building): studies/dae_vs_ode/run_long.sh [OUTDIR]
# About 15 minutes on one core.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$root/out/dae_vs_ode_long}"
bin="${REBDYN:-$root/build/rebdyn}"  # REBDYN: another build of rebdyn
case="$root/data/cases/engine_100mm.yaml"
mkdir -p "$out/cases"
rapidreb="$out/cases/engine_100mm_rapidreb.yaml"  # the same case with the seed's constraint
sed -e 's/^\(  dae_constraint:\) complete /\1 rapidreb /' "$case" > "$rapidreb"
grep -q '^  dae_constraint: rapidreb ' "$rapidreb"
mkdir -p "$out/lubricants" && cp "$root"/data/lubricants/*.yaml "$out/lubricants/"
run() {  # name case formulation integrator rtol; a solver failure is recorded, not fatal
  [ -f "$out/$1/summary.json" ] || "$bin" run "$2" --formulation "$3" --integrator "$4" \
      --rtol "$5" --revs 100 --threads 1 --out "$out/$1" --overwrite --no-progress \
      > /dev/null || echo "run $1 failed: see $out/$1/run.log" >&2
}
run reference "$case" full bdf 1e-6
: > "$out/failed.txt"
dirs=()
for rtol in 1e-3 1e-4 1e-5; do
  run "dae_complete_$rtol" "$case" dae ida "$rtol"
  run "dae_rapidreb_$rtol" "$rapidreb" dae ida "$rtol"
  run "constrained_$rtol" "$case" constrained erk "$rtol"
  run "full_bdf_$rtol" "$case" full bdf "$rtol"
  for d in dae_complete dae_rapidreb constrained full_bdf; do
    # Only runs that reached revolution 100 are compared; a failed one is listed in failed.txt.
    if grep -q '"exit_code": 0,' "$out/${d}_$rtol/summary.json" 2>/dev/null; then
      dirs+=("$out/${d}_$rtol")
    else
      echo "${d}_$rtol: $(grep -o '"message": "[^"]*' "$out/${d}_$rtol/summary.json" 2>/dev/null |
          cut -c13- | cut -c1-200)" >> "$out/failed.txt"
    fi
  done
done
"$bin" compare "$out/reference" "${dirs[@]}" --settle 10 --out "$out/compare" --no-plot \
    > /dev/null
"$root/build/studies/dae_vs_ode/steady_errors" "$out/compare/compare.json" \
    > "$out/long_errors.csv"
/usr/bin/python3 "$root/studies/dae_vs_ode/plot_long_error_vs_cost.py" "$out/long_errors.csv" \
    "$out/error_vs_cost_100revs.png"
cat "$out/long_errors.csv" "$out/failed.txt"
