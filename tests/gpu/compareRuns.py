#!/usr/bin/env python3
"""Compares the fields of one time of two runs of the same case (ascii field files):
prints, per cloud and field, the max absolute difference and the max relative to the
field's range. Exit code 1 when a relative difference exceeds the tolerance (argv[4])."""
import os
import re
import sys


def read_field(path):
    text = open(path).read()
    m = re.search(r"\n(\d+)\s*\n\(\n(.*?)\n\)", text, re.S)
    if not m:
        raise SystemExit(f"{path}: not an ascii field list")
    rows = []
    for line in m.group(2).split("\n"):
        rows.append([float(v) for v in line.strip("()").split()])
    return rows


def main():
    a, b, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    worst = 0.0
    for cloud in ("fluid", "boundary"):
        for field in ("positions", "U", "p", "rho"):
            fa = read_field(os.path.join(a, time, "lagrangian", cloud, field))
            fb = read_field(os.path.join(b, time, "lagrangian", cloud, field))
            if len(fa) != len(fb):
                raise SystemExit(f"{cloud}/{field}: {len(fa)} against {len(fb)} entries")
            flat_a = [v for r in fa for v in r]
            flat_b = [v for r in fb for v in r]
            span = max(flat_a) - min(flat_a) or max(abs(v) for v in flat_a) or 1.0
            diff = max(abs(x - y) for x, y in zip(flat_a, flat_b))
            worst = max(worst, diff / span)
            print(f"{cloud:8s} {field:9s} max |a-b| {diff:.3e}  relative to its range {diff / span:.3e}")
    print(f"worst relative difference {worst:.3e} (tolerance {tol:g})")
    return 0 if worst <= tol else 1


if __name__ == "__main__":
    sys.exit(main())
