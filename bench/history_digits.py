#!/usr/bin/python3
"""How far two runs' histories differ, in significant digits: reads the ref/ and new/ output
directories that scripts/compare_histories writes (--out DIR) and prints, per scene and rank
count, the largest difference of any numeric history value relative to the largest magnitude of
its column over the run (so that a column passing through zero does not count as a large
relative change; the components _x, _y, _z of a vector share the largest magnitude of the
three, so that a component that is zero but for rounding counts against the vector), the
column where it is largest, and the digits that agree, -log10 of it.

Usage: bench/history_digits.py DIR      (DIR: the --out of scripts/compare_histories)
Runs from any directory; exit 0 (a report, not a check)."""
import csv, math, os, sys

if len(sys.argv) != 2 or not os.path.isdir(os.path.join(sys.argv[1], "ref")):
    print(__doc__, file=sys.stderr)
    sys.exit(2)
top = sys.argv[1]
print("| scene | rows | largest difference / column max | column | digits |")
print("|---|---|---|---|---|")
for name in sorted(os.listdir(os.path.join(top, "ref"))):
    paths = [os.path.join(top, t, name, "history.csv") for t in ("ref", "new")]
    if not all(os.path.exists(p) for p in paths):
        continue
    tables = []
    for p in paths:
        with open(p) as fh:
            tables.append(list(csv.reader(fh)))
    a, b = tables
    if a[0] != b[0] or len(a) != len(b):
        print(f"| {name} | {len(a) - 1} / {len(b) - 1} | header or rows differ | | |")
        continue
    cols = a[0]
    worst, where = 0.0, ""
    group = lambda col: col[:-2] if col[-2:] in ("_x", "_y", "_z") else col
    scales = {}
    for c, col in enumerate(cols):
        try:
            m = max((abs(float(r[c])) for r in a[1:] if math.isfinite(float(r[c]))), default=0.0)
        except (ValueError, IndexError):
            continue
        scales[group(col)] = max(scales.get(group(col), 0.0), m)
    for c, col in enumerate(cols):
        try:
            xs = [float(r[c]) for r in a[1:]]
            ys = [float(r[c]) for r in b[1:]]
        except (ValueError, IndexError):
            continue
        scale = scales[group(col)]
        if scale == 0.0:
            scale = 1.0
        for x, y in zip(xs, ys):
            d = abs(x - y) / scale if math.isfinite(x) and math.isfinite(y) else (
                0.0 if str(x) == str(y) else math.inf)
            if d > worst:
                worst, where = d, col
    digits = "all" if worst == 0.0 else f"{-math.log10(worst):.1f}"
    print(f"| {name} | {len(a) - 1} | {worst:.2e} | {where} | {digits} |")
