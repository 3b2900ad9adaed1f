#!/usr/bin/env python3
"""Compares the fields of one time of two runs of the same case (ascii field files):
prints, per cloud and field, the max absolute difference and the max relative to the
field's range. Exit code 1 when a relative difference exceeds the tolerance (argv[4]).

The particles of the two runs are paired by position, not by index: the clouds are written
in the solver's sorted-by-cell order, and a particle within round-off of a cell face (the
lattice puts them on the faces of cells R/2 wide) may sort into the other cell on the other
back-end in float. Each particle of run a is paired with the nearest one of run b; the
pairing must be one to one (else exit 1), and the positions' difference is that distance."""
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


def pairing(xa, xb):
    """For each particle of xa the index of the nearest particle of xb (one to one)."""
    if len(xa) != len(xb):
        raise SystemExit(f"positions: {len(xa)} against {len(xb)} particles")
    dist2 = lambda p, q: sum((u - v) ** 2 for u, v in zip(p, q))
    pair = []
    for i, p in enumerate(xa):
        if dist2(p, xb[i]) == 0.0:  # the same index (on one back-end against itself; across
            # back-ends in float 782 of the quick cavity's 800 fluid particles move, H200)
            pair.append(i)
            continue
        pair.append(min(range(len(xb)), key=lambda j: dist2(p, xb[j])))
    if len(set(pair)) != len(pair):
        raise SystemExit("positions: the particles of the two runs do not pair one to one")
    return pair


def main():
    a, b, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    worst = 0.0
    for cloud in ("fluid", "boundary"):
        pair = pairing(read_field(os.path.join(a, time, "lagrangian", cloud, "positions")),
                       read_field(os.path.join(b, time, "lagrangian", cloud, "positions")))
        moved = sum(1 for i, j in enumerate(pair) if i != j)
        print(f"{cloud:8s} {len(pair)} particles paired by position, {moved} in another place of the order")
        for field in ("positions", "U", "p", "rho"):
            fa = read_field(os.path.join(a, time, "lagrangian", cloud, field))
            fb = read_field(os.path.join(b, time, "lagrangian", cloud, field))
            if len(fa) != len(fb):
                raise SystemExit(f"{cloud}/{field}: {len(fa)} against {len(fb)} entries")
            fb = [fb[j] for j in pair]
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
