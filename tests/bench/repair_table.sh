#!/usr/bin/env bash
# Before/after table of the foldover repair (issue 7, README "Valid layouts") on real meshes
# from Debian's libcgal-demo: closed and higher-genus meshes are cut with --auto-cut, disks with
# holes are taken as they are. "before" is the stage the repair starts from (fixed-qh; an earlier
# one, named beside the mesh, where fixed-qh's repair left faults or squeezed faces).
#   apt-get install libcgal-demo && mkdir -p /tmp/cgal && tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C /tmp/cgal
#   tests/bench/repair_table.sh build/app/bfree /tmp/cgal/data/meshes [extra bfree options]
# MESHES="pig lion" limits the table to those meshes.
set -euo pipefail
bfree=${1:?bfree binary} dir=${2:?mesh folder}
shift 2
meshes=(bunny00 cow camel man hand elephant double-torus-example knot1 eight pipe blade elk homer bull
        pig head lion mech-holes-shark holes mannequin-devil elephant-with-holes)
[ -n "${MESHES:-}" ] && read -r -a meshes <<<"$MESHES"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| mesh | faces | cut | flipped before → after | crossings before → after | qc_mean on unflipped faces before → after | area_log_abs_mean on unflipped faces before → after | pipeline s | repair s | moving vertices (last round) |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for m in "${meshes[@]}"; do
  f="$dir/$m.off"
  [ -f "$f" ] || continue
  cut=""
  "$bfree" info "$f" | grep -q "topology: disk" || cut="--auto-cut"
  failed=""
  for run in 1 2 3; do  # the seconds are the median of 3 runs: one run on this machine varies by up to 50%
    if ! out=$("$bfree" param "$f" $cut --repair --report "$tmp/r$run.json" "$@" 2>&1); then
      failed="$out"
      break
    fi
  done
  if [ -n "$failed" ]; then
    echo "| $m | | ${cut:-none} | failed: $(echo "$failed" | tail -1 | cut -c1-80) | | | | | | |"
    continue
  fi
  python3 - "$tmp" "$m" "${cut:-none}" <<'PY'
import json, statistics, sys
runs = [json.load(open(f"{sys.argv[1]}/r{k}.json")) for k in (1, 2, 3)]
j = runs[0]
st = {s["name"]: s for s in j["stages"]}
rep = st["repaired"]
src = st[rep.get("from", j["options"]["repair"]["from"])]  # an earlier stage where the default source could not be repaired
v = rep.get("values", {})
pipe = statistics.median(sum(s.get("seconds", 0) for s in r["stages"] if s["name"] in ("circle", "free-conformal", "free-qh", "fixed-qh"))
                         for r in runs)
repair_seconds = statistics.median(next(s for s in r["stages"] if s["name"] == "repaired")["seconds"] for r in runs)
free = rep["solve"]["unknowns"]
g = lambda k: v.get(k, float("nan"))
if "unflipped_qc_mean_before" not in v:  # nothing to repair: the map came back unchanged
    v = {"unflipped_qc_mean_before": src["metrics"]["qc_mean"], "unflipped_qc_mean_after": rep["metrics"]["qc_mean"],
         "unflipped_area_log_abs_mean_before": src["metrics"]["area_log_abs_mean"],
         "unflipped_area_log_abs_mean_after": rep["metrics"]["area_log_abs_mean"]}
name = sys.argv[2] + ("" if src["name"] == j["options"]["repair"]["from"] else f" (from {src['name']})")
print(f"| {name} | {j['mesh']['faces']} | {sys.argv[3]} | {src['metrics']['flipped']} → {rep['metrics']['flipped']} | "
      f"{src['metrics']['boundary_self_intersections']} → {rep['metrics']['boundary_self_intersections']} | "
      f"{g('unflipped_qc_mean_before'):.4f} → {g('unflipped_qc_mean_after'):.4f} | "
      f"{g('unflipped_area_log_abs_mean_before'):.4f} → {g('unflipped_area_log_abs_mean_after'):.4f} | "
      f"{pipe:.3f} | {repair_seconds:.3f} | {free} |")
PY
done
