#!/usr/bin/env python3
"""Error against cost over 100 revolutions, one curve per formulation (plot only; §13).

Usage: plot_long_error_vs_cost.py LONG_ERRORS.csv OUT.png
LONG_ERRORS.csv is steady_errors' output (the numbers are computed there, in C++).
Left: the largest relative error of the mean metrics against full dynamics at rtol 1e-6.
Right: the same for the event statistics (pocket force RMS, impact rates).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
labels = {("dae", "complete"): "dae, complete balance (default)",
          ("dae", "rapidreb"): "dae, seed's constraint",
          ("constrained", "-"): "constrained (ERK)",
          ("full", "-"): "full dynamics (BDF)"}
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
for ax, column, title in ((axes[0], "err_mean_max", "mean metrics"),
                          (axes[1], "err_event_max", "event statistics")):
    for key, label in labels.items():
        pts = sorted((float(r["cpu_s"]), float(r[column]), r["rtol"]) for r in rows
                     if (r["formulation"], r["constraint"]) == key)
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [max(p[1], 1e-7) for p in pts], "o-", label=label)
        for x, y, rtol in pts:
            ax.annotate(rtol, (x, max(y, 1e-7)), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
    if column == "err_mean_max":
        ax.axhline(0.03, color="grey", linestyle="--", linewidth=0.8)
        ax.annotate("issue 11 target 3 %", (ax.get_xlim()[0], 0.03), fontsize=7,
                    xytext=(4, 3), textcoords="offset points", color="grey")
    ax.set_xlabel("CPU time for 100 shaft revolutions [s] (one thread)")
    ax.set_ylabel("largest relative error against full dynamics [-]")
    ax.set_title(f"{title}, revolutions 10-100, reference: full BDF rtol 1e-6", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("Engine bearing, 20 000 rpm: error against cost over 100 shaft revolutions")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
