#!/usr/bin/env bash
# Free holes against holes cut open (README, "Method choices and known failure modes"): each
# holed mesh from Debian's libcgal-demo run with its holes free (as repair_table.sh does) and with
# `--auto-cut --cut-holes`, which joins every hole to the outer loop by a shortest path; both with
# --repair. Faults are fixed-qh's flipped and degenerate faces + boundary crossings; qc and area are the final
# (repaired) map's over all faces, so the two columns compare the same faces.
#   tests/bench/cut_holes_table.sh build/app/bfree /tmp/cgal/data/meshes
# MESHES="pig lion" limits the table to those meshes.
set -euo pipefail
bfree=${1:?bfree binary} dir=${2:?mesh folder}
meshes=(pig head lion mech-holes-shark holes elephant-with-holes)
[ -n "${MESHES:-}" ] && read -r -a meshes <<<"$MESHES"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| mesh | holes | cut edges: free → cut | fixed-qh faults: free → cut | final qc_mean: free → cut | final area_log_abs_mean: free → cut | pipeline s: free → cut | repair s: free → cut |"
echo "|---|---|---|---|---|---|---|---|"
for m in "${meshes[@]}"; do
  f="$dir/$m.off"
  [ -f "$f" ] || continue
  free=""
  "$bfree" info "$f" | grep -q "topology: disk" || free="--auto-cut"  # handles need a cut either way
  for run in 1 2 3; do  # seconds: the median of 3 runs
    "$bfree" param "$f" $free --repair --report "$tmp/free$run.json" > /dev/null 2>&1
    "$bfree" param "$f" --auto-cut --cut-holes --repair --report "$tmp/cut$run.json" > /dev/null 2>&1
  done
  python3 - "$tmp" "$m" <<'PY'
import json, statistics, sys
tmp, name = sys.argv[1], sys.argv[2]
def side(kind):
    runs = [json.load(open(f"{tmp}/{kind}{k}.json")) for k in (1, 2, 3)]
    st = {s["name"]: s for s in runs[0]["stages"]}
    seconds = lambda names: statistics.median(sum(s.get("seconds", 0) for s in r["stages"] if s["name"] in names) for r in runs)
    fq, rep = st["fixed-qh"]["metrics"], st["repaired"]["metrics"]
    return {"edges": runs[0].get("cut", {}).get("edges", 0),
            "faults": fq["flipped"] + fq["degenerate"] + fq["boundary_self_intersections"],
            "left": rep["flipped"] + rep["degenerate"] + rep["boundary_self_intersections"],
            "qc": rep["qc_mean"], "area": rep["area_log_abs_mean"],
            "pipe": seconds(("circle", "free-conformal", "free-qh", "fixed-qh")), "repair": seconds(("repaired",)),
            "holes": len(runs[0]["mesh"]["boundary_loops"]) - 1}
a, b = side("free"), side("cut")
left = "" if a["left"] == 0 and b["left"] == 0 else f" (left after the repair: {a['left']} → {b['left']})"
print(f"| {name} | {a['holes']} | {a['edges']} → {b['edges']} | {a['faults']} → {b['faults']}{left} | "
      f"{a['qc']:.4f} → {b['qc']:.4f} | {a['area']:.4f} → {b['area']:.4f} | "
      f"{a['pipe']:.3f} → {b['pipe']:.3f} | {a['repair']:.3f} → {b['repair']:.3f} |")
PY
done
