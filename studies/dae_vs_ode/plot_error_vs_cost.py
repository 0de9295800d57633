#!/usr/bin/env python3
"""Error of the low-frequency metrics vs wall time, one curve per formulation (plot only).

Usage: plot_error_vs_cost.py RESULTS.csv RESULTS_SAME_MODEL.csv OUT.png
Left: against full dynamics (CVODE BDF, rtol 1e-8). Right: dae and constrained against the
constrained model at rtol 1e-8 (the same equations, so only integration error remains).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def panel(ax, path, title):
    rows = list(csv.DictReader(open(path)))
    for label in sorted({(r["formulation"], r["integrator"]) for r in rows}):
        pts = sorted((float(r["wall_s"]), float(r["err_max"]), r["rtol"]) for r in rows
                     if (r["formulation"], r["integrator"]) == label)
        ax.loglog([p[0] for p in pts], [max(p[1], 1e-12) for p in pts], "o-",
                  label=f"{label[0]} ({label[1]})")
        for x, y, rtol in pts:
            ax.annotate(rtol, (x, max(y, 1e-12)), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
    ax.set_xlabel("wall time for 7 shaft revolutions [s]")
    ax.set_ylabel("largest relative error of the low-frequency metrics [-]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


fig, axes = plt.subplots(1, 2, figsize=(12, 5))
panel(axes[0], sys.argv[1], "against full dynamics (CVODE BDF, rtol 1e-8)")
panel(axes[1], sys.argv[2], "against the constrained model (ERK, rtol 1e-8)")
fig.suptitle("Engine bearing, 7 shaft revolutions: DAE vs constrained ODE vs full dynamics")
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=120)
print("wrote", sys.argv[3])
