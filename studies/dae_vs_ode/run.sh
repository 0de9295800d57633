#!/usr/bin/env bash
# Reproduces the dae_vs_ode study: the engine bearing over 7 shaft revolutions with every
# formulation at several tolerances, against two references: full dynamics (CVODE BDF,
# rtol 1e-8), and the constrained model itself (RAPIDREB, ERK, rtol 1e-8), since dae and
# constrained solve the same equations and differ from full dynamics by the model error.
# Usage (from the repository root, after building): studies/dae_vs_ode/run.sh [OUTDIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$root/out/dae_vs_ode}"
bin="$root/build/rebdyn"
case="$root/data/cases/engine_100mm.yaml"
mkdir -p "$out"
run() {  # name formulation integrator rtol; a solver failure is recorded, not fatal
  [ -f "$out/$1/summary.json" ] || "$bin" run "$case" --formulation "$2" --integrator "$3" \
      --rtol "$4" --revs 7 --out "$out/$1" --no-progress > /dev/null ||
      echo "run $1 failed: see $out/$1/run.log" >&2
}
run reference full bdf 1e-8
run reference_constrained constrained erk 1e-8
for rtol in 1e-3 1e-4 1e-5 1e-6; do
  run "dae_$rtol" dae ida "$rtol"
  run "constrained_$rtol" constrained erk "$rtol"
  run "full_bdf_$rtol" full bdf "$rtol"
  run "full_erk_$rtol" full erk "$rtol"
done
dirs=()
for d in "$out"/*/; do
  case "$(basename "$d")" in reference*) ;; *) dirs+=("${d%/}") ;; esac
done
same=()
for d in "${dirs[@]}"; do
  case "$(basename "$d")" in dae_* | constrained_*) same+=("$d") ;; esac
done
compare="$root/build/studies/dae_vs_ode/compare_runs"
"$compare" "$out/reference" "${dirs[@]}" > "$out/results.csv"
"$compare" "$out/reference_constrained" "${same[@]}" > "$out/results_same_model.csv"
/usr/bin/python3 "$root/studies/dae_vs_ode/plot_error_vs_cost.py" "$out/results.csv" \
    "$out/results_same_model.csv" "$out/error_vs_cost.png"
cat "$out/results.csv" "$out/results_same_model.csv"
