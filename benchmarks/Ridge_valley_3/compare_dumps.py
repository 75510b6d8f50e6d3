#!/usr/bin/env python3
"""Compares two --dump files of bench_estimate_mls_curvature (e.g. before/after a change of the
internal code): largest difference per column, relative to max(|a|, |b|, scale), where scale is the
column's largest magnitude times 1e-6 (so values near zero are not judged by a relative error).
Exit status 1 if any difference exceeds the tolerance (default 1e-12).

  compare_dumps.py before.txt after.txt [tolerance]
"""
import sys

COLUMNS = ["mean", "gaussian", "k_max", "k_min", "max_dir.x", "max_dir.y", "max_dir.z",
           "min_dir.x", "min_dir.y", "min_dir.z", "normal.x", "normal.y", "normal.z"]


def same_sign(ra, rb, first):
    """+1 if the 3-vectors starting at column `first` point the same way, -1 otherwise"""
    dot = sum(ra[first + i] * rb[first + i] for i in range(3))
    return 1.0 if dot >= 0 else -1.0


def read(path):
    blocks, current = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                current = line.split(":")[0].strip("# \n")
                blocks[current] = []
            else:
                blocks[current].append([float(v) for v in line.split()])
    return blocks


def main():
    a, b = read(sys.argv[1]), read(sys.argv[2])
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-12
    worst = 0.0
    for key in a:
        if key not in b or len(a[key]) != len(b[key]):
            print(f"{key}: missing or different size in {sys.argv[2]}")
            return 1
        for c, name in enumerate(COLUMNS):
            scale = 1e-6 * max(max(abs(r[c]) for r in a[key]), 1e-300)
            diff = max(abs(ra[c] - rb[c]) / max(abs(ra[c]), abs(rb[c]), scale)
                       for ra, rb in zip(a[key], b[key]))
            # a principal direction is defined up to sign: compare lines (unit vectors, absolute difference)
            if name.startswith(("max_dir", "min_dir")):
                first = 4 if name.startswith("max_dir") else 7
                diff = max(abs(ra[c] - same_sign(ra, rb, first) * rb[c]) for ra, rb in zip(a[key], b[key]))
            worst = max(worst, diff)
            print(f"{key:24s} {name:10s} max relative difference {diff:.3e}")
    print(f"worst {worst:.3e} (tolerance {tol:g})")
    return 0 if worst <= tol else 1


if __name__ == "__main__":
    sys.exit(main())
