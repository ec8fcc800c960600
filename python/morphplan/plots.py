"""Figures of the morphplan benchmarks, drawn from their CSV files alone.

    python3 -m morphplan.plots DIR [--out OUT]      # or: python3 plots.py DIR (no module needed)
    morphplan bench plots DIR                       # the same, from the command line

Reads whichever of these DIR holds and writes the PNG beside it (or into OUT):

    table1.csv                      -> table1.png          Table I as bars, one panel per column
    figure8.csv                     -> figure8_rmse.png    RMSE per controller and peak speed
    figure8_tracks.csv              -> figure8_tracks.png  x-y tracks against the reference
                                    -> figure8_error.png   position error over time
    collision.csv                   -> collision.png       missed collisions and CPU time over
                                                           the sampling resolution
    payload_study.csv               -> payload_study.png   the same per payload shape and offset

Prints one line per figure written; exits 2 with "error: DIR: ..." when DIR holds none of them.
Only matplotlib is needed (Debian's python3-matplotlib under /usr/bin/python3).
"""

import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402

DPI = 120


def _read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _save(fig, path):
    if not fig.get_constrained_layout():
        fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")  # keeps legends placed beside the axes
    plt.close(fig)
    return path


# Table I columns: (CSV key, panel title with units, scale).
TABLE1_PANELS = [
    ("pce", "PCE  ∫|p'''|² dt  (m²/s⁵)", 1.0),
    ("rce", "RCE  ∫r'''² dt  (m²/s⁵)", 1.0),
    ("sorr", "SORR  (weighted, s)", 1.0),
    ("time_cost", "time cost  w_T·T", 1.0),
    ("total_cost", "total cost", 1.0),
    ("energy_kj", "energy (kJ)", 1.0),
    ("success_rate", "success rate (%)", 100.0),
    ("planning_time_s", "planning time (s)", 1.0),
]
MODE_COLOURS = {"shape_adaptive": "tab:green", "adaptive": "tab:green", "max_size": "tab:blue", "min_size": "tab:orange"}


def plot_table1(csv_path, out_dir):
    """Table I (bench table1): one bar per radius mode in each metric's panel."""
    rows = _read(csv_path)
    modes = [r["mode"] for r in rows]
    colours = [MODE_COLOURS.get(m, "tab:gray") for m in modes]
    fig, axes = plt.subplots(2, 4, figsize=(13, 6))
    for ax, (key, title, scale) in zip(axes.flat, TABLE1_PANELS):
        values = [float(r[key]) * scale for r in rows]
        bars = ax.bar(modes, values, color=colours)
        ax.bar_label(bars, fmt="%.3g", fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.tick_params(axis="x", labelsize=8)
        ax.margins(y=0.15)
    runs = rows[0]["runs"] if rows else "0"
    common = rows[0]["common_runs"] if rows else "0"
    plural = {"1": ""}
    fig.suptitle(f"Table I: radius modes on {runs} narrow-gap scene{plural.get(runs, 's')} (means over the "
                 f"{common} scene{plural.get(common, 's')} where all modes verified; success and time over all)")
    return _save(fig, os.path.join(out_dir, "table1.png"))


def plot_figure8_rmse(csv_path, out_dir):
    """bench figure8 summary: RMSE per controller at each peak speed (diverged runs hatched)."""
    rows = _read(csv_path)
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    speeds = sorted({float(r["speed_mps"]) for r in rows})
    width = 0.8 / max(1, len(controllers))
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, name in enumerate(controllers):
        sel = [r for r in rows if r["controller"] == name]
        for j, r in enumerate(sel):
            x = speeds.index(float(r["speed_mps"])) + (k - (len(controllers) - 1) / 2) * width
            ax.bar(x, float(r["rmse_m"]), width, color=f"C{k}", hatch="//" if r["diverged"] == "1" else None,
                   label=name if j == 0 else None)
    ax.set_xticks(range(len(speeds)), [f"{s:g}" for s in speeds])
    ax.set_xlabel("peak speed (m/s)")
    ax.set_ylabel("position RMSE (m)")
    ax.set_title("Figure-eight tracking with morphing (hatched: diverged)")
    ax.legend()
    return _save(fig, os.path.join(out_dir, "figure8_rmse.png"))


def _tracks(csv_path):
    """Track CSV rows grouped by controller: {name: {column: [floats]}}."""
    by = {}
    for r in _read(csv_path):
        cols = by.setdefault(r["controller"], {})
        for key in ("t", "p_ref_x", "p_ref_y", "p_x", "p_y", "r_ref", "r", "pos_error"):
            cols.setdefault(key, []).append(float(r[key]))
    return by


def plot_figure8_tracks(csv_path, out_dir):
    """The flown x-y tracks against the reference (one panel per controller) and the position
    error over time (all controllers in one panel, the radius reference below)."""
    by = _tracks(csv_path)
    names = list(by)
    fig, axes = plt.subplots(1, len(names), figsize=(4.5 * len(names) + 1, 4), squeeze=False,
                             layout="constrained")
    top = max(max(by[name]["pos_error"]) for name in names) or 1e-9
    for ax, name in zip(axes[0], names):
        c = by[name]
        ax.plot(c["p_ref_x"], c["p_ref_y"], "k--", lw=1, label="reference")
        # Colour by the error: the tracks of good controllers lie on the reference at this scale.
        points = ax.scatter(c["p_x"], c["p_y"], c=c["pos_error"], s=4, cmap="viridis", vmin=0.0, vmax=top,
                            label=f"{name} (flown)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{name}: max error {max(c['pos_error']) * 1000:.2f} mm", fontsize=10)
        ax.legend(fontsize=8, loc="upper right")
    fig.colorbar(points, ax=list(axes[0]), label="position error |p - p_ref| (m)", shrink=0.9)
    fig.suptitle("Figure-eight tracks (top view)")
    tracks = _save(fig, os.path.join(out_dir, "figure8_tracks.png"))

    fig, (ax, axr) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
    for name in names:
        c = by[name]
        ax.plot(c["t"], c["pos_error"], lw=1, label=name)
    ax.set_ylabel("position error |p - p_ref| (m)")
    ax.set_title("Figure-eight tracking error over time")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5))
    first = by[names[0]]
    axr.plot(first["t"], first["r_ref"], "k--", lw=1, label="r_ref")
    for name in names:
        axr.plot(by[name]["t"], by[name]["r"], lw=0.8, label=f"r ({name})")
    axr.set_xlabel("time (s)")
    axr.set_ylabel("radius (m)")
    axr.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    error = _save(fig, os.path.join(out_dir, "figure8_error.png"))
    return [tracks, error]


def _missed_percent(r):
    hits = float(r["fcl_collisions"])
    return 100.0 * float(r["missed"]) / hits if hits > 0 else 0.0


def _resolution_curves(ax_miss, ax_time, rows):
    """Missed collisions and CPU time over N_theta, one curve per N_l (shrinking markers and
    different dashes, so curves that coincide stay visible)."""
    styles = [("-", "o", 9), ("--", "s", 6), (":", "^", 4), ("-.", "D", 3)]
    for k, n_l in enumerate(sorted({int(r["n_l"]) for r in rows})):
        sel = sorted((r for r in rows if int(r["n_l"]) == n_l), key=lambda r: int(r["n_theta"]))
        x = [int(r["n_theta"]) for r in sel]
        ls, marker, size = styles[k % len(styles)]
        style = dict(ls=ls, marker=marker, markersize=size, color=f"C{k}")
        ax_miss.plot(x, [_missed_percent(r) for r in sel], label=f"N_l = {n_l}", **style)
        ax_time.plot(x, [float(r["clearance_cpu_ns"]) / 1000.0 for r in sel],
                     label=f"sampled model, N_l = {n_l}", **style)


def _label_resolution_axes(ax_miss, ax_time, fcl_us, rows):
    ticks = sorted({int(r["n_theta"]) for r in rows})
    ax_miss.set_xlabel("N_theta (sample points per ring)")
    ax_miss.set_ylabel("missed collisions (% of FCL collisions)")
    ax_miss.set_title("Collisions the sampled-point model misses")
    ax_time.axhline(fcl_us, color="k", ls="--", lw=1, label="exact FCL check")
    ax_time.set_xlabel("N_theta (sample points per ring)")
    ax_time.set_ylabel("CPU time per query (µs)")
    ax_time.set_title("Cost per query")
    for ax in (ax_miss, ax_time):
        ax.set_xticks(ticks)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)


def plot_collision(csv_path, out_dir):
    """bench collision: missed collisions and time per query over N_theta, one curve per N_l."""
    rows = _read(csv_path)
    fig, (ax_miss, ax_time) = plt.subplots(1, 2, figsize=(11, 4.2))
    _resolution_curves(ax_miss, ax_time, rows)
    fcl_us = float(rows[0]["fcl_cpu_ns"]) / 1000.0 if rows else 0.0
    _label_resolution_axes(ax_miss, ax_time, fcl_us, rows)
    if rows:
        fig.suptitle(f"Sampled-point model vs exact FCL on {rows[0]['scene']}: {rows[0]['states']} states "
                     f"near obstacles, {rows[0]['fcl_collisions']} in collision")
    return _save(fig, os.path.join(out_dir, "collision.png"))


def plot_payload_study(csv_path, out_dir):
    """examples/payload_collision_study.py: per payload case (one colour each), missed collisions
    and CPU time over N_theta at the case's finest N_l, with its exact FCL time dashed."""
    rows = _read(csv_path)
    cases = list(dict.fromkeys(r["case"] for r in rows))
    fig, (ax_miss, ax_time) = plt.subplots(1, 2, figsize=(12, 5))
    markers = "osv^Dx*P"
    for k, case in enumerate(cases):
        sel = [r for r in rows if r["case"] == case]
        # One curve per case at its finest N_l keeps the figure readable; the table has them all.
        finest = max(int(r["n_l"]) for r in sel)
        sel = sorted((r for r in sel if int(r["n_l"]) == finest), key=lambda r: int(r["n_theta"]))
        x = [int(r["n_theta"]) for r in sel]
        style = dict(color=f"C{k}", marker=markers[k % len(markers)])
        ax_miss.plot(x, [_missed_percent(r) for r in sel], label=f"{case} (N_l = {finest})", **style)
        ax_time.plot(x, [float(r["clearance_cpu_ns"]) / 1000.0 for r in sel], **style)
        ax_time.axhline(float(sel[0]["fcl_cpu_ns"]) / 1000.0, color=f"C{k}", ls="--", lw=1)
    ticks = sorted({int(r["n_theta"]) for r in rows})
    ax_miss.set_ylabel("missed collisions (% of FCL collisions)")
    ax_miss.set_title("Collisions the sampled-point model misses (clearance >= 0)")
    ax_time.set_ylabel("CPU time per query (µs)")
    ax_time.set_title("Cost per query: sampled model (solid), exact FCL (dashed)")
    for ax in (ax_miss, ax_time):
        ax.set_xlabel("N_theta (sample points per ring)")
        ax.set_xticks(ticks)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    fig.legend(*ax_miss.get_legend_handles_labels(), loc="lower center", ncol=min(3, len(cases)),
               bbox_to_anchor=(0.5, -0.02), fontsize=9, title="payload (centre offset in the body frame, m)")
    fig.suptitle("Payload shapes and offsets: how often the sampled model misses an exact FCL collision")
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    fig.set_constrained_layout(False)
    path = os.path.join(out_dir, "payload_study.png")
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


PLOTTERS = [
    ("table1.csv", plot_table1),
    ("figure8.csv", plot_figure8_rmse),
    ("figure8_tracks.csv", plot_figure8_tracks),
    ("collision.csv", plot_collision),
    ("payload_study.csv", plot_payload_study),
]


def plot_directory(directory, out_dir=None):
    """Writes every figure whose CSV `directory` holds; returns the PNG paths (empty: none)."""
    out_dir = out_dir or directory
    written = []
    for name, plotter in PLOTTERS:
        path = os.path.join(directory, name)
        if os.path.isfile(path):
            result = plotter(path, out_dir)
            written.extend(result if isinstance(result, list) else [result])
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m morphplan.plots", description=__doc__.split("\n")[0])
    parser.add_argument("dir", help="directory with the benchmark CSV files")
    parser.add_argument("--out", help="directory for the PNG files (default: DIR)")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.dir):
        print(f"error: {args.dir}: not a directory", file=sys.stderr)
        return 2
    if args.out and not os.path.isdir(args.out):
        print(f"error: {args.out}: not a directory", file=sys.stderr)
        return 2
    try:
        written = plot_directory(args.dir, args.out)
    except (KeyError, ValueError) as e:
        print(f"error: {args.dir}: malformed benchmark CSV ({e})", file=sys.stderr)
        return 2
    if not written:
        names = ", ".join(n for n, _ in PLOTTERS)
        print(f"error: {args.dir}: no benchmark CSV found (looked for {names})", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
