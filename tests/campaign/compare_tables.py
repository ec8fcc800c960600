#!/usr/bin/env python3
"""Compares the tables two bench output folders hold, byte for byte except timing columns.

    compare_tables.py DIR_A DIR_B

Every *.csv, *.md and *.log file of DIR_A must exist in DIR_B (and the other way round) and
agree once the wall/CPU-time figures are masked: CSV columns named in TIMING_CSV, markdown
table columns whose header names a time, the "field built in ... s" and "Total ... s" sentences,
and in an OMPL log the per-run time field, the start time and the collection time. Exit 0 when
equal, 1 with the first difference per file otherwise, 2 on bad arguments.
"""
import csv
import io
import os
import re
import sys

TIMING_CSV = {"planning_time_s", "frontend_time_s", "optimizer_time_s", "verify_time_s", "time_s", "wall_s",
              "clearance_cpu_ns", "fcl_cpu_ns"}
TIME_HEADER = re.compile(r"time|ns/query")


def mask_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return text
    drop = {i for i, name in enumerate(rows[0]) if name in TIMING_CSV}
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in rows:
        writer.writerow(["T" if i in drop else cell for i, cell in enumerate(row)])
    return out.getvalue()


def mask_md(text):
    lines, drop = text.split("\n"), set()
    separator = re.compile(r"^\|[-|]+\|$")
    for k, line in enumerate(lines):
        if line.startswith("|"):
            cells = line.split("|")
            if k + 1 < len(lines) and separator.match(lines[k + 1]):  # a header row
                drop = {i for i, c in enumerate(cells) if TIME_HEADER.search(c)}
            line = "|".join("T" if i in drop else c for i, c in enumerate(cells))
        else:
            drop = set()
        line = re.sub(r"field built in [0-9.]+ s", "field built in T s", line)
        lines[k] = re.sub(r"^Total [0-9.]+ s\.", "Total T s.", line)
    return "\n".join(lines)


def mask_log(text):
    out = []
    for line in text.split("\n"):
        if line.startswith("Starting at ") or line.endswith(" seconds spent to collect the data"):
            line = "T"
        elif "; " in line:
            line = "T; " + line.split("; ", 1)[1]
        out.append(line)
    return "\n".join(out)


MASKS = {".csv": mask_csv, ".md": mask_md, ".log": mask_log}
# Figure inputs, not tables: an unsharded `bench figure8` flies every controller once more for
# its track figures (bench/bench_plots.h); shards and merges do not, so they have no such file.
FIGURE_INPUTS = {"figure8_tracks.csv"}


def tables(folder):
    return sorted(f for f in os.listdir(folder)
                  if os.path.splitext(f)[1] in MASKS and f not in FIGURE_INPUTS)


def main(argv):
    if len(argv) != 3 or not all(os.path.isdir(d) for d in argv[1:]):
        print("error: usage: compare_tables.py DIR_A DIR_B", file=sys.stderr)
        return 2
    a, b = argv[1], argv[2]
    names_a, names_b = tables(a), tables(b)
    if names_a != names_b or not names_a:
        print(f"error: {b}: tables {names_b} differ from {a}'s {names_a}", file=sys.stderr)
        return 1
    status = 0
    for name in names_a:
        mask = MASKS[os.path.splitext(name)[1]]
        with open(os.path.join(a, name), encoding="utf-8") as fa, open(os.path.join(b, name), encoding="utf-8") as fb:
            ta, tb = mask(fa.read()), mask(fb.read())
        if ta != tb:
            la, lb = ta.split("\n"), tb.split("\n")
            k = next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y), min(len(la), len(lb)))
            print(f"error: {b}/{name}: line {k + 1} differs from {a}/{name}:\n  {la[k] if k < len(la) else '<end>'}\n"
                  f"  {lb[k] if k < len(lb) else '<end>'}", file=sys.stderr)
            status = 1
        else:
            print(f"equal (timing aside): {name}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
