#!/usr/bin/env python3
"""Removes every STRIDE-th face of a triangle OFF mesh that shares no vertex with a face removed
before it, each a hole of three vertices: a real surface with many small holes, for README's
cut-holes measurements ("Method choices and known failure modes").
    python3 tests/bench/punch_holes.py MESH.off STRIDE OUT.off"""
import sys

src, stride, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
lines = [l for l in open(src).read().split("\n") if l.strip() and not l.startswith("#")]
if lines[0].strip() != "OFF":
    sys.exit(f"{src}: not an OFF file")
nv, nf = map(int, lines[1].split()[:2])
V = lines[2 : 2 + nv]
F = [list(map(int, l.split()[1:4])) for l in lines[2 + nv : 2 + nv + nf]]
used, drop = set(), set()
for f in range(0, nf, stride):
    if not used.intersection(F[f]):
        drop.add(f)
        used.update(F[f])
with open(out, "w") as o:
    o.write(f"OFF\n{nv} {nf - len(drop)} 0\n")
    o.write("\n".join(V) + "\n")
    o.writelines(f"3 {a} {b} {c}\n" for i, (a, b, c) in enumerate(F) if i not in drop)
print(f"{out}: {len(drop)} holes, {nf - len(drop)} faces")
