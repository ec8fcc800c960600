#!/usr/bin/python3
"""How often does the sampled-point body model miss a collision that the exact FCL check finds,
for each payload shape and offset and each body sampling N_theta x N_l, and what does it cost?

For every payload case (none, box and cylinder at several offsets in the body frame) this runs
morphplan's own collision study (`morphplan bench collision`, through morphplan.collision_bench):
random states with the body near obstacles, the distance-field clearance at the N_theta x
(N_l + 1) surface points (plus the payload's surface samples) against FCL's exact verdict, and
the CPU time of each query. It writes

    OUT/payload_study.csv   one row per (case, N_theta, N_l)
    OUT/payload_study.md    the same as a table, with the answer per case
    OUT/payload_study.png   missed collisions and CPU time over N_theta per case

    /usr/bin/python3 examples/payload_collision_study.py --out study            # full setting
    /usr/bin/python3 examples/payload_collision_study.py --out study --small    # CI setting

Needs the morphplan package on PYTHONPATH (build/python, or installed; docs/PYTHON.md).
The figure can be drawn again from the CSV alone: python3 -m morphplan.plots OUT.
"""

import argparse
import csv
import os
import sys

import morphplan as mp
from morphplan import plots

# (case name, payload or None). Offsets are the payload centre in the body frame, m; the default
# 0.2 x 0.2 x 0.4 m box hangs through the ring at z = -0.10 m (the paper's grasp experiment).
CASES = [
    ("none", None),
    ("box z-0.10", mp.Payload("box", offset=[0.0, 0.0, -0.10])),
    ("box z-0.25", mp.Payload("box", offset=[0.0, 0.0, -0.25])),
    ("box x+0.05 z-0.10", mp.Payload("box", offset=[0.05, 0.0, -0.10])),
    ("cylinder z-0.10", mp.Payload("cylinder", size=[0.2, 0.2, 0.4], offset=[0.0, 0.0, -0.10])),
    ("cylinder z-0.25", mp.Payload("cylinder", size=[0.2, 0.2, 0.4], offset=[0.0, 0.0, -0.25])),
]
SMALL_CASES = ["none", "box z-0.10", "cylinder z-0.25"]

COLUMNS = ["case", "payload", "offset_x_m", "offset_y_m", "offset_z_m", "n_theta", "n_l", "points",
           "states", "fcl_collisions", "missed", "false_alarms", "missed_at_margin",
           "false_alarms_at_margin", "worst_missed_clearance_m", "clearance_cpu_ns", "fcl_cpu_ns"]


def int_list(text):
    return [int(x) for x in text.split(",") if x]


def study(cases, n_theta, n_l, samples, seed, scene_path, margin):
    """Runs the bench for every case; returns the CSV rows as dicts."""
    rows = []
    for name, payload in cases:
        print(f"payload study: {name}", file=sys.stderr)
        r = mp.collision_bench(scene_path=scene_path, payload=payload, n_theta=n_theta, n_l=n_l,
                               samples=samples, seed=seed, margin=margin)
        offset = payload.offset if payload is not None else [0.0, 0.0, 0.0]
        for i in range(len(r["n_theta"])):
            row = {"case": name, "payload": payload.shape if payload is not None else "none",
                   "offset_x_m": offset[0], "offset_y_m": offset[1], "offset_z_m": offset[2]}
            for key in COLUMNS[5:]:
                value = r[key][i]
                row[key] = int(value) if key not in ("worst_missed_clearance_m", "clearance_cpu_ns",
                                                     "fcl_cpu_ns") else float(value)
            rows.append(row)
    return rows


def answer(rows, margin):
    """Per case: missed collisions at the coarsest and the finest sampling, with and without the
    planners' margin, and what a query costs against FCL."""
    lines = []
    for case in dict.fromkeys(r["case"] for r in rows):
        sel = sorted((r for r in rows if r["case"] == case), key=lambda r: r["points"])
        coarse, fine = sel[0], sel[-1]
        hits = max(1, coarse["fcl_collisions"])

        def describe(r):
            return (f"{100.0 * r['missed'] / hits:.1f}% at N_theta {r['n_theta']} x N_l {r['n_l']} "
                    f"({r['points']} points, {r['clearance_cpu_ns'] / 1000:.2f} µs)")

        worst = max(r["worst_missed_clearance_m"] for r in sel)
        at_margin = max(r["missed_at_margin"] for r in sel)
        lines.append(f"- **{case}**: {coarse['fcl_collisions']} of {coarse['states']} states collide (FCL, "
                     f"{coarse['fcl_cpu_ns'] / 1000:.2f} µs per query); the model misses {describe(coarse)} "
                     f"down to {describe(fine)}; the worst missed state has clearance {worst:.3f} m, so "
                     f"counting a clearance below the {margin:g} m margin as a collision misses at most "
                     f"{at_margin}.")
    return "\n".join(lines)


def markdown(rows, args):
    out = ["# Payload collision study: sampled-point model vs exact FCL", "",
           f"{args.samples} random states near obstacles per case, seed {args.seed}, scene "
           f"{args.scene or 'generated narrow_gaps'}; missed = FCL collides but the clearance is >= 0; with the "
           f"margin = FCL collides but the clearance is >= D_margin = {args.margin:g} m (the planners' safety margin). "
           "CPU times per query (best of several passes).", "", answer(rows, args.margin), "",
           "| case | N_theta | N_l | points | FCL collisions | missed | missed (margin) | false alarms | "
           "worst missed (m) | clearance µs | FCL µs |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['case']} | {r['n_theta']} | {r['n_l']} | {r['points']} | {r['fcl_collisions']} | "
                   f"{r['missed']} | {r['missed_at_margin']} | {r['false_alarms']} | {r['worst_missed_clearance_m']:.3f} | "
                   f"{r['clearance_cpu_ns'] / 1000:.2f} | {r['fcl_cpu_ns'] / 1000:.2f} |")
    return "\n".join(out) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="output directory (created if missing)")
    parser.add_argument("--small", action="store_true", help="CI setting: 3 cases, 150 states, 2 x 2 samplings")
    parser.add_argument("--samples", type=int, default=None, help="random states per case (default 1000)")
    parser.add_argument("--n-theta", type=int_list, default=None, help="N_theta list (default 8,12,16,24,32)")
    parser.add_argument("--n-l", type=int_list, default=None, help="N_l list (default 1,2,4)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the states and the generated scene")
    parser.add_argument("--margin", type=float, default=0.05, help="D_margin, m (default 0.05, the pipelines')")
    parser.add_argument("--scene", default="", help="scene YAML or map (default: generated narrow_gaps)")
    args = parser.parse_args(argv)
    cases = [c for c in CASES if c[0] in SMALL_CASES] if args.small else CASES
    args.samples = args.samples or (150 if args.small else 1000)
    n_theta = args.n_theta or ([8, 16] if args.small else [8, 12, 16, 24, 32])
    n_l = args.n_l or ([1, 2] if args.small else [1, 2, 4])
    try:
        os.makedirs(args.out, exist_ok=True)
        rows = study(cases, n_theta, n_l, args.samples, args.seed, args.scene, args.margin)
    except (mp.InputError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    csv_path = os.path.join(args.out, "payload_study.csv")
    with open(csv_path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    text = markdown(rows, args)
    with open(os.path.join(args.out, "payload_study.md"), "w") as f:
        f.write(text)
    png = plots.plot_payload_study(csv_path, args.out)
    print(text)
    print(f"payload study: wrote {csv_path}, payload_study.md and {png}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
