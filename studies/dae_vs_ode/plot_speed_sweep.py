#!/usr/bin/env python3
"""Wall time of one shaft revolution vs shaft speed, one curve per formulation (plot only).

Usage: plot_speed_sweep.py SPEED_SWEEP.csv OUT.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
for label in sorted({(r["formulation"], r["integrator"]) for r in rows}):
    pts = sorted((float(r["speed_rpm"]), float(r["wall_s"]), float(r["steps"])) for r in rows
                 if (r["formulation"], r["integrator"]) == label)
    name = f"{label[0]} ({label[1]})"
    axes[0].loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
    axes[1].loglog([p[0] for p in pts], [p[2] for p in pts], "o-", label=name)
for ax, what in zip(axes, ["wall time [s]", "integration steps"]):
    ax.set_xlabel("inner-ring speed [rpm]")
    ax.set_ylabel(what + " for one shaft revolution")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("Engine bearing (18 kN axial, 4.5 kN radial), rtol 1e-4: cost against shaft speed")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
