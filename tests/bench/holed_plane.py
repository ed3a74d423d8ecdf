#!/usr/bin/env python3
"""A wavy unit plane of N by N quads (two triangles each) with one quad removed, a hole, at every
STEP-th quad in both directions away from the rim: a mesh with many small holes, for the
cut-holes stress case in README ("Method choices and known failure modes").
    python3 tests/bench/holed_plane.py N STEP OUT.off"""
import math
import sys

n, step, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
V = [(i / n, j / n, 0.3 * math.sin(3 * i / n) * math.cos(2 * j / n)) for j in range(n + 1) for i in range(n + 1)]
F, holes = [], 0
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i
        b, c, d = a + 1, a + n + 1, a + n + 2
        if 1 <= i < n - 1 and 1 <= j < n - 1 and i % step == 1 and j % step == 1:
            holes += 1
            continue
        F += [(a, b, d), (a, d, c)]
with open(out, "w") as f:
    f.write(f"OFF\n{len(V)} {len(F)} 0\n")
    f.writelines(f"{x:g} {y:g} {z:g}\n" for x, y, z in V)
    f.writelines(f"3 {a} {b} {c}\n" for a, b, c in F)
print(f"{out}: {holes} holes, {len(F)} faces")
