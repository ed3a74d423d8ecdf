#!/usr/bin/env bash
# Per-stage numbers of `bfree param` on real meshes from Debian's libcgal-demo, as a Markdown
# table (README "Measured on real meshes"). Closed and higher-genus meshes get --auto-cut.
#   apt-get install libcgal-demo && mkdir -p /tmp/cgal && tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C /tmp/cgal
#   tests/bench/real_meshes.sh build/app/bfree /tmp/cgal/data/meshes [extra bfree options]
set -euo pipefail
bfree=${1:?bfree binary} dir=${2:?mesh folder}
shift 2
meshes=(nefertiti mushroom lion head pig mech-holes-shark holes mannequin-devil bunny00 cow camel man hand
        elephant 3torus double-torus-example knot1 eight pipe blade elephant-with-holes)
echo "| mesh | faces | cut | flipped (stage 0/1/2/3) | qc_mean 0 → 1 → 3 | area_log_abs_mean 0 → 1 → 3 | boundary crossings (3) | seconds (4 stages) |"
echo "|---|---|---|---|---|---|---|---|"
for m in "${meshes[@]}"; do
  f="$dir/$m.off"
  [ -f "$f" ] || continue
  info=$("$bfree" info "$f")
  faces=$(awk '/faces/ {gsub(",", ""); print $4; exit}' <<< "$info")
  cut=""
  grep -q "topology: disk" <<< "$info" || cut="--auto-cut"
  if ! out=$("$bfree" param "$f" $cut "$@" 2>&1); then
    echo "| $m | $faces | ${cut:-none} | failed: $(echo "$out" | tail -1 | cut -c1-80) | | | | |"
    continue
  fi
  echo "$out" | awk -v m="$m" -v n="$faces" -v c="${cut:-none}" '
    $1 == "stage" && !head { head = NR; for (i = 1; i <= NF; ++i) col[$i] = i; next }  # columns by name
    head && NR <= head + 4 { k = NR - head - 1;  # the four stages (refined, repaired follow)
      flip[k] = $col["flipped"]; qc[k] = $col["qc_mean"]; area[k] = $col["area_log_abs_mean"];
      cross = $col["boundary_self_intersections"]; t += $col["seconds"] }
    END { printf "| %s | %s | %s | %s/%s/%s/%s | %s → %s → %s | %s → %s → %s | %s | %.2f |\n",
                 m, n, c, flip[0], flip[1], flip[2], flip[3], qc[0], qc[1], qc[3], area[0], area[1], area[3], cross, t }'
done
