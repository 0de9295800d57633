#!/usr/bin/env python3
"""Draws the figures of a dynamic run: one PNG per figure 6-14 of the seed (RAPIDREB paper).

Only reads and draws: every number comes from DIR/timeseries.h5 as written by rebdyn's
TimeSeriesWriter (src/io/time_series.h): one dataset per channel, [rows] or
[rows x columns], with string attributes `units`, `description` and (2-D) `columns`;
`/time` in s. Axis labels take their units from those attributes. Channels absent from the
file are skipped, and so is a figure none of whose channels is present.
Usage: plot_run.py DIR [--ball N]
Writes DIR/plots/figNN_*.png. Exit status: 0 ok, 1 bad input, 3 missing python module.
"""
import argparse
import os
import sys

try:
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    print("plot_run.py: {} (install python3-matplotlib and python3-h5py)".format(error),
          file=sys.stderr)
    sys.exit(3)

# Curve selectors: BALL draws the column of the chosen ball (or pocket); ALL draws every
# column as its own curve (lands, rings); a scalar channel ignores the selector.
BALL = "ball"
ALL = "all"

# (file stem, title, panels); a panel is (quantity, [(channel, selector, legend), ...]).
FIGURES = [
    ("fig06_ball_race", "Fig. 6 - Ball/race load, contact angle and spin-to-roll, ball {ball}", [
        ("Load", [("ball/inner_load", BALL, "inner race"),
                  ("ball/outer_load", BALL, "outer race")]),
        ("Contact angle", [("ball/inner_contact_angle", BALL, "inner race"),
                           ("ball/outer_contact_angle", BALL, "outer race")]),
        ("Spin-to-roll", [("ball/inner_spin_to_roll", BALL, "inner race"),
                          ("ball/outer_spin_to_roll", BALL, "outer race")]),
    ]),
    ("fig07_ball_angular_velocity", "Fig. 7 - Ball angular velocity (orbital frame), ball {ball}", [
        ("x", [("ball/angular_velocity_x", BALL, None)]),
        ("y", [("ball/angular_velocity_y", BALL, None)]),
        ("z", [("ball/angular_velocity_z", BALL, None)]),
    ]),
    ("fig08_ball_cage", "Fig. 8 - Ball/cage interaction, pocket {ball}", [
        ("Force", [("ball_cage/peak_normal_force", BALL, "peak since the previous row"),
                   ("ball_cage/normal_force", BALL, "row")]),
        ("Contact angle", [("ball_cage/contact_angle", BALL, None)]),
        ("Approach / clearance", [("ball_cage/approach_ratio", BALL, None)]),
    ]),
    ("fig09_cage_land", "Fig. 9 - Cage/race (land) interaction", [
        ("Normal force", [("cage_land/peak_normal_force", ALL, "peak, land"),
                          ("cage_land/normal_force", ALL, "land")]),
        ("Traction force", [("cage_land/traction_force", ALL, "land")]),
    ]),
    ("fig11_cage_velocity", "Fig. 11 - Velocity of the cage mass centre", [
        ("x", [("cage/velocity_x", None, None)]),
        ("y", [("cage/velocity_y", None, None)]),
        ("z", [("cage/velocity_z", None, None)]),
        ("Orbital speed", [("cage/orbital_speed", None, None)]),
    ]),
    ("fig12_cage_angular_velocity", "Fig. 12 - Cage angular velocity", [
        ("x", [("cage/angular_velocity_x", None, None)]),
        ("y", [("cage/angular_velocity_y", None, None)]),
        ("z", [("cage/angular_velocity_z", None, None)]),
    ]),
    ("fig13_cage_whirl_skid", "Fig. 13 - Cage whirl and skid; inner-ring speed", [
        ("Whirl ratio (orbital / angular)", [("cage/whirl_ratio", None, None)]),
        ("Skid ratio (cage / shaft)", [("cage/skid_ratio", None, None)]),
        ("Inner-ring speed", [("bearing/inner_speed", None, None)]),
    ]),
    ("fig14_torque_power", "Fig. 14 - Bearing torque, power loss, load-slip integral", [
        ("Torque", [("bearing/torque", ALL, "ring")]),
        ("Power loss", [("bearing/power_loss", None, None)]),
        ("Load-slip integral", [("bearing/load_slip_integral", None, None)]),
    ]),
    ("fig16_cage_wear", "Cage wear (Archard): metal-contact load x slip speed, PV factor; pocket {ball}", [
        ("Land", [("cage_land/metal_sliding_power", ALL, "land")]),
        ("Land PV", [("cage_land/pv_factor", ALL, "land")]),
        ("Pocket", [("ball_cage/metal_sliding_power", BALL, None)]),
    ]),
    ("fig15_inner_ring_force", "Contact forces on the inner ring "
     "(a prescribed ring: minus the force that holds it)", [
        ("Force", [("bearing/inner_ring_force", ALL, None)]),
    ]),
    ("fig17_rings", "Rings: displacements, outer-ring tilt, force on the outer ring", [
        ("Inner ring", [("inner_ring/position", ALL, None)]),
        ("Outer ring", [("outer_ring/position", ALL, None)]),
        ("Outer-ring tilt", [("outer_ring/tilt", ALL, None)]),
        ("Force on the outer ring", [("bearing/outer_ring_force", ALL, None)]),
    ]),
]
# Fig. 10 is an orbit, not a time history: cage/position_z against cage/position_y.
ORBIT = ("fig10_cage_orbit", "Fig. 10 - Orbit of the cage mass centre",
         "cage/position_y", "cage/position_z")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def units(dataset):
    return text(dataset.attrs.get("units", "?"))


def columns(dataset):
    return [text(c) for c in dataset.attrs.get("columns", [])]


def curves(h5, channel, selector, legend, ball):
    """(values, label) pairs of one panel entry; empty if the channel is absent."""
    if channel not in h5:
        return []
    dataset = h5[channel]
    if dataset.ndim == 1:
        return [(dataset[:], legend)]
    labels = columns(dataset)
    if selector == BALL:
        if ball not in labels:
            raise KeyError("{}: no column '{}' (columns: {})".format(
                channel, ball, ", ".join(labels)))
        return [(dataset[:, labels.index(ball)], legend)]
    return [(dataset[:, i], "{} {}".format(legend, label) if legend else label)
            for i, label in enumerate(labels)]


def title_of(h5, title):
    name = text(h5.attrs["case_name"]) if "case_name" in h5.attrs else ""
    return title + ("\n" + name if name else "")


def draw_time_figure(h5, time, time_label, stem, title, panels, ball, out_dir):
    drawn = []
    for quantity, entries in panels:
        lines = []
        unit = None
        for channel, selector, legend in entries:
            found = curves(h5, channel, selector, legend, ball)
            if found and unit is None:
                unit = units(h5[channel])
            lines += found
        if lines:
            drawn.append((quantity, unit, lines))
    if not drawn:
        return None
    fig, axes = plt.subplots(len(drawn), 1, sharex=True, squeeze=False,
                             figsize=(8.0, 2.2 + 2.0 * len(drawn)))
    for ax, (quantity, unit, lines) in zip(axes[:, 0], drawn):
        for values, legend in lines:
            ax.plot(time, values, linewidth=0.8, label=legend)
        ax.set_ylabel("{} [{}]".format(quantity, unit))
        ax.grid(True, linewidth=0.3)
        if any(legend for _, legend in lines):
            ax.legend(loc="best", fontsize="small")
    axes[-1, 0].set_xlabel(time_label)
    fig.suptitle(title_of(h5, title.format(ball=ball)))
    fig.tight_layout()
    path = os.path.join(out_dir, stem + ".png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def draw_orbit(h5, out_dir):
    stem, title, y_name, z_name = ORBIT
    if y_name not in h5 or z_name not in h5:
        return None
    y, z = h5[y_name], h5[z_name]
    fig, ax = plt.subplots(figsize=(6.0, 6.0))
    ax.plot(y[:], z[:], linewidth=0.6)
    ax.set_xlabel("y [{}]".format(units(y)))
    ax.set_ylabel("z [{}]".format(units(z)))
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.3)
    fig.suptitle(title_of(h5, title))
    fig.tight_layout()
    path = os.path.join(out_dir, stem + ".png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", help="run output directory (holds timeseries.h5)")
    parser.add_argument("--ball", type=int, default=1,
                        help="ball (and pocket) number of the per-ball figures (default 1)")
    args = parser.parse_args()
    path = os.path.join(args.dir, "timeseries.h5")
    if not os.path.isfile(path):
        print("plot_run.py: {}: no such file".format(path), file=sys.stderr)
        return 1
    out_dir = os.path.join(args.dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    try:
        with h5py.File(path, "r") as h5:
            if "time" not in h5:
                print("plot_run.py: {}: no /time dataset".format(path), file=sys.stderr)
                return 1
            if "ball/inner_load" in h5:
                balls = h5["ball/inner_load"].shape[1]
                if not 1 <= args.ball <= balls:
                    print("plot_run.py: --ball {}: the run has balls 1..{}".format(args.ball, balls),
                          file=sys.stderr)
                    return 1
            time = h5["time"][:]
            time_label = "Time [{}]".format(units(h5["time"]))
            written = [draw_time_figure(h5, time, time_label, stem, title, panels,
                                        str(args.ball), out_dir)
                       for stem, title, panels in FIGURES]
            written.append(draw_orbit(h5, out_dir))
    except (OSError, KeyError) as error:
        print("plot_run.py: {}: {}".format(path, error), file=sys.stderr)
        return 1
    written = sorted(w for w in written if w)
    for w in written:
        print("wrote " + w)
    if not written:
        print("plot_run.py: {}: none of the channels of Figs. 6-14 is present".format(path),
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
