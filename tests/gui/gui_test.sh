#!/bin/sh
# One GUI test case: runs bfree-view headless under Xvfb and checks its screenshot and output.
# Environment (set by CMakeLists.txt): BFREE_VIEW, PNG_CHECK, BFREE_SOURCE_DIR, GUI_OUT.
# Window 1280x800: sidebar 330 px, statistics 196 px, so in 4 panes pane 1 is (330,0,474,301),
# pane 2 (806,0,474,301); one pane is (330,0,950,604).
set -eu
case_name=$1
mkdir -p "$GUI_OUT"
out="$GUI_OUT/$case_name"
src=$BFREE_SOURCE_DIR
# Runs "$@" under Xvfb and returns its own exit status: xvfb-run can fail removing its temporary
# directory after the command has exited (exit 5, "problem while cleaning up temporary
# directory"), which once failed a CI run whose viewer had done everything right.
xvfb() {
    rm -f "$out.rc"
    RCFILE="$out.rc" timeout 120 xvfb-run -a -s '-screen 0 1280x800x24' sh -c '"$@"; echo $? > "$RCFILE"' xvfb "$@" || true
    [ -s "$out.rc" ] || return 124  # it never ran, or timeout killed it
    return "$(cat "$out.rc")"
}
# The app has its own timeout, shorter than xvfb's and ctest's.
view() { xvfb "$BFREE_VIEW" --timeout 90 "$@"; }
script() { printf '%s\n' "$@" > "$out.txt"; }
# A run whose script provokes errors on purpose exits 1 (a batch run learns of them).
view_with_errors() {
    rc=0
    view "$@" || rc=$?
    test "$rc" -eq 1
}
check() { "$PNG_CHECK" "$@"; }
# Real input through xdotool: the viewer runs $out.txt in the background; once it has printed
# its `layout`, the shell commands $1 run ($wid the window, $px $py the middle of pane 1 below
# its header, where Scene::fit centres the mesh), then
# the viewer is waited for. $2: arguments before --script (a mesh).
drive() {
    cat > "$out-drive.sh" <<EOS
set -eu
"$BFREE_VIEW" --timeout 90 ${2:-} --script "$out.txt" > "$out.log" &
app=\$!
until grep -q "layout run" "$out.log" 2>/dev/null; do sleep 0.2; done
wid=\$(xdotool search --sync --name bfree-view | head -1)
set -- \$(grep "layout pane1" "$out.log" | head -1)
px=\$((\$3 + \$5 / 2)); py=\$((\$4 + (\$6 + 46) / 2))
$1
wait \$app
EOS
    xvfb sh "$out-drive.sh"
}

case $case_name in
checker)
    # The default mesh, 4 panes, checkerboard: many light/dark transitions on the bunny.
    view --screenshot "$out.png" > "$out.log"
    check contrast "$out.png" 430 60 280 200 300
    check contrast "$out.png" 906 363 280 200 300 ;;
wireframe_dense)
    # The 75K-face bunny's wireframe at the default zoom fades out (its edges are about a pixel
    # apart): the checker stays visible under it, where the opaque wire had painted it black.
    script "wait" "wireframe on" "screenshot $out.png"
    view --script "$out.txt" > "$out.log"
    check contrast "$out.png" 430 60 280 200 300
    check contrast "$out.png" 906 363 280 200 300 ;;
extreme_scale)
    # pig scaled by 1e-12 and by 1e140 draws as pig does (the viewer draws in a frame of the
    # mesh's own size): in GL floats the first had been a dot and the second nothing.
    for s in 1e-12 1e140; do
        awk -v s=$s 'NR > 2 && NR <= 470 { printf "%.17g %.17g %.17g\n", $1 * s, $2 * s, $3 * s; next } { print }' \
            "$src/tests/data/pig.off" > "$out-$s.off"
        script "wait" "view 2 uv" "screenshot $out-$s.png"
        view "$out-$s.off" --no-cut --script "$out.txt" > "$out.log"
        check contrast "$out-$s.png" 906 363 280 200 300     # pane 4: fixed-qh's checkered surface
        check contrast "$out-$s.png" 850 60 380 200 300      # pane 2: free-conformal's UV layout
    done ;;
unused_far_vertex)
    # pig with one vertex in no face 1e4 away: the fit and the display frame leave it out (it had
    # shrunk the mesh to a dot), and the log names it.
    awk 'NR == 2 { print $1 + 1, $2, $3; next } NR == 471 { print "10000 10000 10000" } { print }' \
        "$src/tests/data/pig.off" > "$out.off"
    script "wait" "screenshot $out.png"
    view "$out.off" --no-cut --script "$out.txt" > "$out.log"
    grep -q "note: $case_name.off: 1 vertex in no face, left out of the view" "$out.log"
    check contrast "$out.png" 906 363 280 200 300 ;;
heatmap_qc)
    script "view 1 uv" "color qc"  "screenshot $out.png"
    view --script "$out.txt" > "$out.log"
    # viridis ends: dark purple (68,1,84) for QC near 1, yellow at qc_p95 and above
    check color "$out.png" 340 60 450 230 68 1 84 40 300
    check color "$out.png" 340 60 450 230 253 231 37 50 50 ;;
heatmap_qc_log)
    # pig's circle map, one pane: on its own p95 range (1-2.87) the faces above it are all
    # viridis' yellow; on the log scale to its max (84.5) they spread and none is at the top.
    # A pane on a stage with no map (refined, skipped) shares the others' log range: its empty one
    # had started the shared range at 0, and the histogram indexed its bins by NaN (a crash).
    script "wait" "color qc" "panes 1" "stage 1 circle" "view 1 uv" "lock off" "screenshot $out-lin.png" \
           "qclog on" "print" "screenshot $out.png" "panes 4" "lock on" "stage 1 refined" "frames 3" "print"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"
    grep -qE "^ranges: 1-8[0-9.]+ log$" "$out.log"
    grep -qE "^ranges: (1-[0-9.]+ log ?){4}$" "$out.log"
    check color "$out-lin.png" 330 0 950 540 253 231 37 50 5000
    if check color "$out.png" 330 0 950 540 253 231 37 50 100; then exit 1; fi
    check color "$out.png" 330 0 950 540 68 1 84 40 30000 ;;
heatmap_area)
    script "view 1 uv" "color area" "screenshot $out.png"
    view --script "$out.txt" > "$out.log"
    check color "$out.png" 340 60 450 180 178 24 43 45 100
    check color "$out.png" 340 60 450 180 33 102 172 45 20 ;;
colorbar)
    # The colorbar of pane 1 sits at its bottom right: both viridis ends must be in it.
    # --print-layout prints the panes' rectangles first (it had been parsed and ignored).
    view --color qc --print-layout --screenshot "$out.png" > "$out.log"
    grep -q "^layout pane1 330 0 474 301$" "$out.log"
    check color "$out.png" 520 255 275 18 68 1 84 30 15
    check color "$out.png" 520 255 275 18 253 231 37 30 15 ;;
flips_pig)
    # pig.off: stage free-conformal has 166 flipped faces, drawn magenta in 3D (shaded) and UV.
    script "view 2 uv" "screenshot $out-uv.png" "view 2 3d" "screenshot $out-3d.png"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"
    check color "$out-uv.png" 806 0 474 301 255 0 255 8 200
    check magenta "$out-3d.png" 806 0 474 301 200
    # pane 1 (circle, 1 flip) has far fewer magenta pixels than pane 2
    if check magenta "$out-3d.png" 330 0 474 301 200; then exit 1; fi ;;
fault_marks)
    # lion.off's fixed-qh map: 101 flips and 6 crossings, mostly slivers and faces folded under
    # others, so the magenta fill alone shows a few pixels; each fault's dot and outline show.
    script "panes 1" "stage 1 fixed-qh" "view 1 uv" "screenshot $out.png" "marks off" "screenshot $out-off.png"
    view "$src/tests/data/lion.off" --script "$out.txt" > "$out.log"
    check color "$out.png" 330 60 950 540 255 0 255 8 250  # about 400 (12 without the marks)
    if check color "$out-off.png" 330 60 950 540 255 0 255 8 100; then exit 1; fi ;;
closed_mesh_shown)
    # A closed mesh has no stage until it is cut, but it is drawn in 3D (grey, lit) so that the
    # cut can be drawn on it: femur.off without a cut, every pane stale.
    script "frames 3" "print" "screenshot $out.png"
    view "$src/tests/data/femur.off" --script "$out.txt" > "$out.log"
    grep -q "stage circle stale" "$out.log"
    check color "$out.png" 330 0 474 301 170 172 178 60 3000 ;;
repair_pig)
    # Repair on: pane 1 shows fixed-qh (222 flips, magenta), pane 2 the repaired map (none).
    script "set repair on" "wait" "stage 1 fixed-qh" "view 1 uv" "stage 2 repaired" "view 2 uv" \
           "screenshot $out.png" "print"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"
    grep -q "stage repaired done flipped 0" "$out.log"
    check magenta "$out.png" 330 0 474 301 200
    if check magenta "$out.png" 806 0 474 301 1; then exit 1; fi ;;
repair_settings)
    # The repair's settings from a script reach the pipeline (print shows them as the CLI's
    # report does), and a bad value is an error that names the choices, not the default run.
    script "set repair on" "set repair-whole-chart input" "set repair-polish off" "set repair-from free-qh" "wait" \
           "print" "set spacing bogus" "set refine 3x" "print" "screenshot $out.png"
    if view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"; then exit 1; fi
    grep -q '"repair":{"fallback":false,"from":"free-qh","polish":false,"whole_chart":"input"}' "$out.log"
    grep -q "stage repaired done flipped 0" "$out.log"
    grep -q "error: script line 7 (set): set spacing arc-length|uniform|sqrt-length, got 'bogus'" "$out.log"
    grep -q "error: script line 8 (set): not an integer: '3x'" "$out.log"
    # ...and changes nothing: both prints show the same options
    test "$(grep '^params: ' "$out.log" | sort -u | wc -l)" -eq 1
    test -s "$out.png" ;;
annulus_cut)
    # Two separate paths on the closed camel make an annulus, whose map collapses with the hole free:
    # the viewer says what to change and waits (it had shown the cut as good and run into the
    # pipeline's refusal); with holes filled it runs.
    script "cuttool on" "pick 100 900" "wait" "newpath" "pick 2000 2100" "wait" "print" "set holes fill" "wait" "print"
    view "$src/tests/data/camel.off" --script "$out.txt" > "$out.log" || true
    grep -q "cut: annulus (disk with 1 hole): .*Pipeline's holes: fill, or a path from the hole to the outer boundary (the pipeline waits)" "$out.log"
    if grep -q "error" "$out.log"; then exit 1; fi
    grep -q "current again" "$out.log" && exit 1
    grep -q "^results: current" "$out.log"
    grep -q "^stage fixed-qh done flipped [0-9]*$" "$out.log" ;;
autocut_holes_fold)
    # tests/bench/holed_plane.py 20 2: 81 one-quad holes, valid with them free; cut open, fixed-qh
    # folds, and the log and the Cut header say that leaving them free can be better.
    awk 'BEGIN { n = 20; print "OFF"; f = 0
        for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) if (!(i % 2 == 1 && j % 2 == 1 && i < n - 1 && j < n - 1)) f += 2
        print (n + 1) * (n + 1), f, 0
        for (j = 0; j <= n; ++j) for (i = 0; i <= n; ++i) printf "%.17g %.17g %.17g\n", i / n, j / n, 0.3 * sin(3 * i / n) * cos(2 * j / n)
        for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) if (!(i % 2 == 1 && j % 2 == 1 && i < n - 1 && j < n - 1)) {
            a = j * (n + 1) + i; print 3, a, a + 1, a + n + 2; print 3, a, a + n + 2, a + n + 1 } }' > "$out.off"
    script "wait" "print" "screenshot $out-free.png" "autocut auto holes" "wait" "print" "screenshot $out.png"
    view "$out.off" --script "$out.txt" > "$out.log"
    grep -q "^stage fixed-qh done flipped 0$" "$out.log"
    if check color "$out-free.png" 0 0 330 800 255 191 77 30 100; then exit 1; fi
    grep -q 'pipeline finished in [0-9.]* s; [0-9]* faults at fixed-qh with its 81 holes cut open (many small holes can map better left free)' "$out.log"
    check color "$out.png" 0 0 330 800 255 191 77 30 100 ;;  # the orange header and hint (kWarningColor)
autocut_holes)
    # pig's 6 holes stay free after a plain auto cut and fold at fixed-qh (the log says how to cut
    # them, after the run and after the cut); "autocut auto holes" joins them to the outer loop, and fixed-qh is then valid.
    script "autocut auto" "wait" "print" "autocut auto holes" "wait" "print" "screenshot $out.png"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"
    grep -q 'pipeline finished in [0-9.]* s; 222 faults at fixed-qh with 6 holes free ("Auto cut joins the holes too" cuts them)' "$out.log"
    grep -q 'auto cut: no cut needed; its 6 holes stay free ("Auto cut joins the holes too" cuts them)' "$out.log"
    grep -q "auto cut: joined 6 inner loops to the outer one" "$out.log"
    test "$(grep -c '^stage fixed-qh done flipped 0$' "$out.log")" -eq 1
    grep "^stage fixed-qh done flipped" "$out.log" | head -1 | grep -qv "flipped 0$"
    grep -q "cut_edges 31 disk 1 check 'disk'" "$out.log"
    test -s "$out.png"
    # Exported and opened again, the holes stay cut (the file's seams are its cut, though its
    # welded mesh is a disk already), so a run computes the same valid map.
    script "autocut auto holes" "wait" "export $out.glb fixed-qh" "wait"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out-export.log"
    script "run" "wait" "print"
    view "$out.glb" --script "$out.txt" > "$out-reopen.log"
    grep -q "cut along the file's 31 seam edges" "$out-reopen.log"
    grep -q "cut_edges 31 disk 1 check 'disk'" "$out-reopen.log"
    grep -q "^stage fixed-qh done flipped 0$" "$out-reopen.log"
    # --no-cut: no cut at all, the file's seams neither.
    script "print"
    view "$out.glb" --no-cut --script "$out.txt" > "$out-nocut.log"
    grep -q "cut_edges 0 disk 1 check 'disk with 6 holes'" "$out-nocut.log"
    # A handle cut's edges come as chains between branch points, not one path per edge.
    script "autocut auto" "wait" "print"
    view "$src/tests/data/3torus.off" --script "$out.txt" > "$out-torus.log"
    grep -q "polylines 10 cut_edges 16 disk 1 check 'disk'" "$out-torus.log" ;;
repair_fallback)
    # femur's fixed-qh repair leaves a fault; the viewer takes free-conformal's repaired map, says
    # so in its stage list (print) and keeps the warning (README "Valid layouts").
    script "autocut 0" "wait" "set repair on" "wait" "print" "screenshot $out.png"
    view "$src/tests/data/femur.off" --script "$out.txt" > "$out.log"
    grep -q "stage repaired done flipped 0 from free-conformal" "$out.log"
    test -s "$out.png" ;;
panes_differ)
    script "view 1 uv" "view 2 uv" "screenshot $out.png"
    view --script "$out.txt" > "$out.log"
    check differ "$out.png" 400 60 334 200 876 60 20  # the layouts' middle (the fit leaves room for overlays)
    view --screenshot "$out-3d.png" > "$out-3d.log"
    check differ "$out-3d.png" 330 60 474 230 806 60 5 ;;
one_pane_uv)
    script "view 1 uv" "screenshot $out.png"
    view --panes 1 --stage free-qh --script "$out.txt" > "$out.log"
    check contrast "$out.png" 450 100 700 400 600 ;;
cut_script)
    # Replace the default cut by one polyline through three picks; the stages re-run on it.
    script "clear" "pick 17381 1710 5183" "wait" "print" "panes 2" "stage 2 free-qh" "view 2 uv" \
           "screenshot $out.png" "undo" "print" "redo" "savecut $out.cut" "print"
    view --script "$out.txt" > "$out.log"
    grep -q "picks 3 polylines 1 .* disk 1 check 'disk'" "$out.log"
    grep -q "picks 2 polylines 1" "$out.log"
    grep -q "stage free-qh done" "$out.log"
    grep -q "^79 24878$" "$src/assets/bunny.cut"  # the file format we write
    test "$(grep -cv '^#' "$out.cut")" -gt 100
    check contrast "$out.png" 800 60 460 500 300
    # Saved in the format its name asks for, and read back as the same cut (an edge list named
    # .paths had been unreadable); the CLI reads them too.
    script "savecut $out.paths" "savecut $out.selection.txt" "clear" "loadcut $out.paths" "print" \
           "clear" "loadcut $out.selection.txt" "print"
    view "$src/tests/data/hand.off" --script "$out.txt" > "$out-formats.log"
    grep -q "^path 21 20 32 " "$out.paths"
    test "$(sed -n 3p "$out.selection.txt" | wc -w)" -eq 150  # line 3: 75 edges' vertex pairs
    test "$(grep -c "state: mesh .*hand.off picks [0-9]* polylines 7 cut_edges 75 disk 1" "$out-formats.log")" -eq 2
    "$BFREE_CLI" param "$src/tests/data/hand.off" --cut "$out.paths" > /dev/null ;;
bad_input)
    # A missing mesh: the error is in the window, nothing crashes, the screenshot is written, and
    # a headless run exits 2 (as the CLI does), so that a batch of screenshots sees it.
    rc=0
    view /nonexistent/mesh.off --screenshot "$out-missing.png" > "$out-missing.log" || rc=$?
    test "$rc" -eq 2
    grep -q "error: .*nonexistent" "$out-missing.log"
    test -s "$out-missing.png"
    # A broken mesh and a bad cut on top of a loaded mesh: the mesh and its cut stay.
    printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' > "$out-broken.off"
    printf '1 2\n3 999999\n' > "$out-bad.cut"
    # A named pipe (it had frozen the window, waiting for a writer) and a glTF whose error
    # quotes 40 KB of base64 (the message had overflowed ImGui's draw list and aborted).
    rm -f "$out-pipe.off" && mkfifo "$out-pipe.off"
    printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,%s"}]}' \
        "$(head -c 30000 /dev/zero | base64 -w0)" > "$out-long.gltf"
    script "wait" "open $out-broken.off" "loadcut $out-bad.cut" "loadcut /nonexistent.cut" "open $out-pipe.off" \
           "open $out-long.gltf" "print" "screenshot $out.png"
    view_with_errors --script "$out.txt" > "$out.log"
    test "$(grep -c 'error:' "$out.log")" -ge 5
    grep -q "pipe.off: not a regular file" "$out.log"
    test "$(grep "long.gltf" "$out.log" | wc -c)" -lt 2000
    grep -q "state: mesh .*bunny.off .* disk 1" "$out.log"
    check contrast "$out.png" 430 60 280 200 300
    # The last error shows over the panes (the Messages list can be below the fold): its red
    # text and frame, about 1,900 pixels; none in the panes without it.
    check color "$out.png" 330 0 950 604 255 115 102 30 300 ;;
options_during_run)
    # An option changed while a run goes on (femur's repair and its fallbacks, seconds) stops it
    # and goes on from its pipeline: the stages before the change are kept (a fresh pipeline had
    # recomputed all six), so the last run computes the repair alone.
    script "autocut auto" "wait" "set repair on" "waitrunning repaired" "set repair-whole-chart input" "wait" "print"
    view "$src/tests/data/femur.off" --panes 1 --size 480x320 --script "$out.txt" > "$out.log"
    test "$(grep -c "pipeline finished" "$out.log")" -eq 2  # the cut's run and the last: the first repair was stopped
    grep -q "stage repaired done" "$out.log"
    grep -q '"whole_chart":"input"' "$out.log"
    grep -q "results: current (last run [0-9.]* m\?s: 1 stage computed)" "$out.log" ;;
outdated_cut)
    # Results of an earlier cut stay on screen, marked outdated (orange, about 570 pixels in the
    # pane headers), and are not exported; the 3D camera the user turned stays as it was.
    script "frames 2" "orbit 1 90 0" "screenshot $out-turned.png" "autocut auto" "wait" \
           "screenshot $out-cut.png" "clear" "export $out.glb fixed-qh" "print" "screenshot $out.png" "undo" "print"
    view_with_errors "$src/tests/data/femur.off" --script "$out.txt" > "$out.log"
    grep -q "error: not exported: the cut changed since the maps on screen were computed" "$out.log"
    grep -q "results: outdated (the cut changed)" "$out.log"
    # Undo brings back the cut the results were computed on: current again, without a re-run.
    grep -q "cut: the one the results on screen were computed on" "$out.log"
    test "$(grep -c "pipeline finished" "$out.log")" -eq 1
    tail -9 "$out.log" | grep -q "results: current"
    test ! -e "$out.glb"
    check color "$out.png" 330 0 950 300 255 191 77 30 300
    if check color "$out-cut.png" 330 0 950 300 255 191 77 30 100; then exit 1; fi
    # Options changed with "re-run after edits" off: outdated too, and not exported.
    script "wait" "rerun off" "set holes fill" "frames 3" "export $out-options.glb" "screenshot-now $out-options.png"
    view_with_errors --script "$out.txt" > "$out-options.log"
    grep -q "error: not exported: the options changed since" "$out-options.log"
    test ! -e "$out-options.glb"
    check color "$out-options.png" 330 0 950 300 255 191 77 30 300
    # Pane 1 keeps its turned (end-on) view when the first results come: the left part of the
    # pane, where the side view's long bone lies (pane 2: about 2,000 pixels of it), stays nearly
    # empty (about 340).
    mesh_pixels() { echo $((40800 - $(check color "$out-cut.png" "$1" 60 170 240 33 36 41 4 0 | sed 's/.*: \([0-9]*\) .*/\1/'))); }
    test "$(mesh_pixels 335)" -lt "$(($(mesh_pixels 811) / 3))" ;;
drop_files)
    # Files dropped on the window: a mesh replaces the mesh, a cut file applies to it.
    # A PNG is neither (it had been read as a cut file, its bytes quoted in the error).
    script "drop $src/tests/data/pig.off" "wait" "print" "drop $src/assets/screenshot.png" "drop $src/assets/bunny.off" "wait" \
           "drop $src/assets/bunny.cut" "wait" "print" "screenshot $out.png"
    view_with_errors --script "$out.txt" > "$out.log"
    grep -q "state: mesh .*pig.off picks 0 polylines 0 cut_edges 0 disk 1" "$out.log"
    grep -q "screenshot.png: neither a mesh nor a cut file by its name (meshes: .obj .off .ply .stl .glb .gltf" "$out.log"
    grep -q "state: mesh .*bunny.off .* cut_edges 337 disk 1" "$out.log"
    tail -8 "$out.log" | grep -q "stage fixed-qh done"
    check contrast "$out.png" 430 60 280 200 300 ;;
open_replaces_drawing)
    # A second mesh opened by the Open dialog's path (the `open` action): nothing of the first
    # is drawn on it. pig's yellow hole outlines had stayed beside the closed femur, which has
    # no boundary at all, as the new document's revision counters matched the old ones.
    # The Pipeline options stay as set (they had been reset unseen).
    script "wait" "set weights mean-value" "wait" "open $src/tests/data/femur.off" "frames 5" "print" "screenshot $out.png"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out.log"
    grep -q "state: mesh .*femur.off picks 0 polylines 0 cut_edges 0 disk 0" "$out.log"
    grep -q '^params: .*"weights":"mean-value"' "$out.log"
    if check color "$out.png" 330 0 950 604 255 235 64 40 20; then exit 1; fi
    # A cut drawn and not saved is not thrown away without a question (a drop asks as the Open
    # dialog does; a script's `open` replaces as told).
    # (The pick makes hand's cut an annulus, which waits for a fix: no run, no error.)
    script "pick 100 200" "drop $src/tests/data/femur.off" "frames 3" "print" "open $src/tests/data/femur.off" "frames 3" "print"
    view "$src/tests/data/hand.off" --script "$out.txt" > "$out-unsaved.log"
    grep -q "cut: annulus (disk with 1 hole): .*(the pipeline waits)" "$out-unsaved.log"
    grep -q "confirm: The cut drawn on hand.off is not saved (Save keeps it). Discard it and open femur.off?" "$out-unsaved.log"
    test "$(grep -c "^state: mesh .*hand.off picks 2" "$out-unsaved.log")" -eq 1
    test "$(grep -c "^confirm:" "$out-unsaved.log")" -eq 1
    grep -q "state: mesh .*femur.off" "$out-unsaved.log" ;;
export)
    # Export from the viewer through app/io: GLB with QC colours, OBJ+MTL+PNG, and a bad path.
    # The texture has the panes' checker cells (`cells 8`: 8 squares along a side).
    script "export $out.glb fixed-qh qc" "cells 8" "export $out-obj.obj free-qh" "export /nonexistent/dir/x.glb" "help on" \
           "screenshot $out.png"
    view_with_errors --script "$out.txt" > "$out.log"
    grep -q "exported fixed-qh: export.glb" "$out.log"
    grep -q "exported free-qh: export-obj.obj, export-obj.mtl" "$out.log"
    grep -q "error: export: .*nonexistent" "$out.log"
    test -s "$out.glb" && test -s "$out-obj.obj" && test -s "$out-obj.mtl"
    test "$(head -c 4 "$out.glb")" = glTF
    check color "$out-obj.png" 0 0 128 1 240 240 240 2 128  # 1024 pixels: a square is 128 wide
    check color "$out-obj.png" 128 0 128 1 128 128 128 2 128 ;;
file_map)
    # A textured OBJ opens on its own map: surface and layout side by side (two panes, not four
    # panes of the same map), no stage claimed as computed; a run brings the four panes back.
    script "export $out.obj fixed-qh"
    view "$src/tests/data/pig.off" --script "$out.txt" > "$out-export.log"
    script "print" "screenshot $out.png" "run" "wait" "print"
    view "$out.obj" --script "$out.txt" > "$out.log"
    grep -q "view: color checker panes 2 (3d uv)" "$out.log"
    grep -q "results: none yet, showing the texture coordinates of file_map.obj" "$out.log"
    grep -q "stage fixed-qh not-run" "$out.log"
    grep -q "view: color checker panes 4 (3d 3d 3d 3d)" "$out.log"
    grep -q "stage fixed-qh done flipped" "$out.log"
    # both panes drawn: the checker on the surface and on the layout
    check contrast "$out.png" 340 60 450 500 300
    check contrast "$out.png" 815 60 450 500 300 ;;
write_guards)
    # Save cut and Export never write over the open mesh; Export takes the final stage (the
    # repaired map once the repair is on), and the last pane shows it.
    # hand.off as an OBJ without texture coordinates (an exportable extension)
    awk 'NF == 0 || $1 ~ /^#/ {next} {n++} n == 2 {nv = $1; next}
         n > 2 && n <= 2 + nv {print "v", $1, $2, $3; next} n > 2 + nv {print "f", $2 + 1, $3 + 1, $4 + 1}' \
        "$src/tests/data/hand.off" > "$out-mesh.obj"
    cp "$out-mesh.obj" "$out-mesh.orig"
    script "wait" "savecut $out-mesh.obj" "export $out-mesh.obj" "set repair on" "wait" "export $out.glb" "print" \
           "set repair off" "set fixed-qh off" "wait" "print"
    view_with_errors "$out-mesh.obj" --cut "$src/tests/data/hand.cut" --script "$out.txt" > "$out.log"
    cmp "$out-mesh.obj" "$out-mesh.orig"
    test "$(grep -c "is the open mesh; choose another name" "$out.log")" -eq 2
    grep -q "exported repaired: write_guards.glb" "$out.log"
    grep -q "panes: circle free-conformal free-qh repaired" "$out.log"
    # the repair off: the last pane goes back; stage 3 off leaves the panes as they are
    tail -8 "$out.log" | grep -q "panes: circle free-conformal free-qh fixed-qh"
    test -s "$out.glb" ;;
stage_currency)
    # An option of a later stage leaves the earlier ones current (only the repair is outdated);
    # an option change on a mesh that needs a cut waits for it without an error; Run with the
    # cut cleared says why it does not run; Reset and Cancel say what they did.
    script "wait" "rerun off" "set repair on" "export $out.glb" "print" "clear" "run" "frames 3" "print" "undo" "reset" "print"
    view_with_errors "$src/tests/data/hand.off" --cut "$src/tests/data/hand.cut" --script "$out.txt" > "$out.log"
    grep -q "stage fixed-qh done flipped 1$" "$out.log"
    grep -q "stage refined skipped flipped 0$" "$out.log"  # still switched off: nothing to catch up on
    grep -q "stage repaired skipped flipped 0 outdated" "$out.log"
    # the final stage is the repair now, not run yet: no export of the fixed-qh map in its place
    grep -q "error: not exported: the options changed since the maps on screen were computed" "$out.log"
    test ! -e "$out.glb"
    grep -q "error: not run: " "$out.log"
    grep -q "results: none (reset) (reset: no stage computed)" "$out.log"
    # the last pane follows the repair, and gives back the stage it showed when it is off again
    script "wait" "panes 1" "stage 1 circle" "set repair on" "wait" "print" "set repair off" "wait" "print"
    view "$src/tests/data/hand.off" --cut "$src/tests/data/hand.cut" --script "$out.txt" > "$out-follow.log"
    test "$(grep "^panes:" "$out-follow.log" | tr '\n' ' ')" = "panes: repaired panes: circle "
    script "set weights mean-value" "frames 3" "print"
    cp "$src/tests/data/hand.off" "$out-uncut.off"  # no hand.cut beside it
    view "$out-uncut.off" --script "$out.txt" > "$out-uncut.log"
    if grep -q "error" "$out-uncut.log"; then exit 1; fi
    grep -q '"weights":"mean-value"' "$out-uncut.log"
    grep -q "state: mesh .* cut_edges 0 disk 0" "$out-uncut.log"
    # hand.cut beside hand.off comes with it; a cut beside a mesh that does not fit it is an
    # error, and the mesh stays loaded without it.
    script "print"
    view "$src/tests/data/hand.off" --script "$out.txt" > "$out-sibling.log"
    grep -q "cut from hand.cut beside the mesh" "$out-sibling.log"
    grep -q "state: mesh .*hand.off .* disk 1" "$out-sibling.log"
    cp "$src/tests/data/pig.off" "$out-pig.off" && printf '1 2\n3 999999\n' > "$out-pig.cut"
    view_with_errors "$out-pig.off" --script "$out.txt" > "$out-badsibling.log"
    grep -q "error: .*stage_currency-pig.cut.* (the cut file beside the mesh; the mesh is loaded without it)" "$out-badsibling.log"
    grep -q "state: mesh .*stage_currency-pig.off picks 0 polylines 0 cut_edges 0 disk 1" "$out-badsibling.log" ;;
hover_check)
    # The topology check of the hovered preview: one pick on the closed bunny is not a disk; with
    # the path to a second vertex it would be.
    script "clear" "pick 17381" "preview 1710" "frames 10" "print"
    view --script "$out.txt" > "$out.log"
    grep -q "check 'closed genus 0: draw a cut'" "$out.log"
    grep -q "preview: disk 1 'disk'" "$out.log" ;;
reimport)
    # Issue 5: the viewer's own re-import of its GLB shows the checker through the file's UVs.
    script "panes 1" "stage 1 fixed-qh" "export $out.glb fixed-qh" "screenshot $out-original.png"
    view --script "$out.txt" > "$out.log"
    script "panes 1" "screenshot $out.png" "run" "wait" "print"
    view "$out.glb" --script "$out.txt" > "$out-reimport.log"
    grep -q "showing the texture coordinates of reimport.glb" "$out-reimport.log"
    # Its welded mesh is the closed bunny again; the file's texture seams are its cut (the
    # bunny's 337 edges), so Run works at once.
    grep -q "cut along the file's 337 seam edges" "$out-reimport.log"
    grep -q "pipeline finished" "$out-reimport.log"
    grep -q "stage fixed-qh done flipped 0" "$out-reimport.log"
    # The Export panel's file passes the Khronos validator like the CLI's.
    node "$src/tests/gltf_validator/validate.js" "$out.glb" > "$out-validator.txt"
    grep -q "errors=0 warnings=0" "$out-validator.txt"
    check contrast "$out-original.png" 450 100 700 400 600
    check contrast "$out.png" 450 100 700 400 600 ;;
xdotool_fault_hover)
    # The mouse over a flipped face of pig's fixed-qh layout: a tooltip with its id and QC.
    script "panes 1" "stage 1 fixed-qh" "view 1 uv" "wait" "layout" "frames 80" "print" "screenshot $out.png"
    drive 'xdotool mousemove --window $wid 650 240; sleep 0.3; xdotool mousemove --window $wid 650 241' "$src/tests/data/pig.off"
    grep -Eq "^hover: face [0-9]+: flipped, QC .* \(fixed-qh\)" "$out.log" ;;
xdotool_pick_run)
    # Real input: a click on the mesh picks a vertex (cut tool on), a click on Run runs stage 0.
    script "cuttool on" "wait" "layout" "waitpicks 1" "print" "wait" "reset" "print" "layout" \
           "waitdone circle" "print"
    drive "xdotool mousemove --window \$wid \$px \$py; sleep 0.3; xdotool click 1
until grep -q 'stage circle stale' '$out.log' 2>/dev/null; do sleep 0.2; done
sleep 0.5
set -- \$(grep 'layout run' '$out.log' | tail -1)
xdotool mousemove --window \$wid \$((\$3 + \$5 / 2)) \$((\$4 + \$6 / 2)); sleep 0.3; xdotool click 1"
    grep -q "picks 1 polylines" "$out.log"
    tail -6 "$out.log" | grep -q "stage circle done" ;;
xdotool_short_tap)
    # A tap of Q shorter than a frame switches the colour to QC: the key's press is latched until
    # the next frame (ImGui 1.86 alone sees only keys held down at a frame).
    script "wait" "layout" "frames 80" "print"
    drive 'xdotool mousemove --window $wid $px $py; sleep 0.3; xdotool key --delay 1 q'
    grep -q "view: color qc" "$out.log"
    # Ctrl+Z the same way: Ctrl is taken from the key's own press (read at the frame, it had
    # been lost 3 times in 6), so the cut's last edit is undone: two picks, then one.
    # Then Ctrl+Shift+Z redoes it.
    script "wait" "newpath" "pick 20" "pick 500" "layout" "frames 80" "print" "frames 80" "print"
    drive 'xdotool mousemove --window $wid $px $py; sleep 0.3; xdotool key --delay 1 ctrl+z
until grep -q "^state:" "'"$out.log"'"; do sleep 0.2; done
xdotool key --delay 1 ctrl+shift+z' "$src/tests/data/hand.off --cut $src/tests/data/hand.cut"
    test "$(grep -o "picks [0-9]* polylines 8" "$out.log" | tr '\n' ' ')" = "picks 1 polylines 8 picks 2 polylines 8 " ;;
xdotool_export_button)
    # The sidebar's Export section is below the fold at 1280x800; Export... opens it and brings
    # its Export button into the window.
    script "wait" "layout" "frames 40" "layout"
    drive 'set -- $(grep "layout export_open" "'"$out.log"'" | head -1)
xdotool mousemove --window $wid $(($3 + $5 / 2)) $(($4 + $6 / 2)); sleep 0.3
xdotool mousedown 1; sleep 0.3; xdotool mouseup 1'
    test "$(grep -c "^layout export " "$out.log")" -eq 1
    set -- $(grep "^layout export " "$out.log")  # layout NAME X Y W H
    test "$4" -ge 0 && test "$(($4 + $6))" -le 800 ;;
xdotool_replace_confirm)
    # A click on Export where the file exists asks first (Replace / Cancel); nothing is written
    # until Replace. (Script commands replace without asking: they say so themselves.)
    rm -f bfree-export.glb
    script "wait" "export bfree-export.glb" "layout" "frames 150" "layout" "frames 150" "print" "screenshot $out.png"
    drive 'set -- $(grep "layout export_open" "'"$out.log"'" | head -1)
xdotool mousemove --window $wid $(($3 + $5 / 2)) $(($4 + $6 / 2)); sleep 0.3
xdotool mousedown 1; sleep 0.3; xdotool mouseup 1
until grep -q "^layout export " "'"$out.log"'"; do sleep 0.2; done
set -- $(grep "^layout export " "'"$out.log"'" | head -1)
xdotool mousemove --window $wid $(($3 + $5 / 2)) $(($4 + $6 / 2)); sleep 0.3
xdotool mousedown 1; sleep 0.3; xdotool mouseup 1' "$src/tests/data/hand.off --cut $src/tests/data/hand.cut"
    grep -q "confirm: Replace bfree-export.glb in " "$out.log"
    test "$(grep -c "exported fixed-qh" "$out.log")" -eq 1  # the script's export only
    check color "$out.png" 330 0 950 604 255 191 77 40 300 ;;  # the question's orange border
xdotool_open_typed)
    # Ctrl+O, then a path typed at once and Return: the keys go to the path field, not to the
    # shortcuts (A would switch the colour to area), and the mesh opens. The keys are taps of
    # 1 ms, shorter than a frame, which ImGui 1.86 alone loses (it reads key state once a
    # frame): two Backspaces mend the typed path, and a Ctrl+A selects a wrong one to replace it,
    # the path typed at once after it (its first characters had gone in before the Ctrl+A).
    script "wait" "reset" "layout" "waitdone circle" "print"
    drive "xdotool mousemove --window \$wid \$px \$py; sleep 0.3
xdotool key --delay 1 ctrl+o; sleep 1
xdotool type --delay 30 'wrong'; sleep 0.5; xdotool key --delay 1 ctrl+a
xdotool type --delay 30 '$src/tests/data/pig.offxy'; xdotool key --delay 1 BackSpace BackSpace; sleep 0.3
xdotool key --delay 1 Return"
    grep -q "opened .*pig.off" "$out.log"
    tail -12 "$out.log" | grep -q "color checker" ;;
small_window)
    # At 960x600 (panes 315x201) the colorbar is one line and the fit leaves the mesh the rest:
    # the full colorbar and its margin had left the QC-coloured bunny about 7,000 pixels of
    # pane 1 (purple, QC near 1), now about 8,500.
    script "wait" "color qc" "screenshot $out.png"
    view --size 960x600 --script "$out.txt" > "$out.log"
    check color "$out.png" 330 0 315 200 70 40 120 45 7800 ;;
xdotool_open_browse)
    # The Open dialog lists the typed path's folder; Return on a folder goes into it (it had
    # tried to open the folder as a mesh), and a name typed after it, completed by Tab, opens.
    script "wait" "panes 1" "layout" "waitmesh /pig.off" "print"
    drive "xdotool mousemove --window \$wid \$px \$py; sleep 0.3
xdotool key --delay 1 ctrl+o; sleep 1
xdotool type --delay 30 '$src/tests/data'; xdotool key --delay 1 Return; sleep 0.5
xdotool type --delay 30 'pi'; xdotool key --delay 1 Tab; sleep 0.3; xdotool key --delay 1 Return"
    grep -q "opened $src/tests/data/pig.off" "$out.log"
    if grep -q "error" "$out.log"; then exit 1; fi
    printf '%s\n' "openui $src/tests/data/" "frames 3" "print" > "$out-list.txt"
    view --script "$out-list.txt" > "$out-list.log"
    n=$(ls "$src/tests/data" | grep -c -E '\.(off|cut|txt)$')
    grep -q "open: '$src/tests/data/' lists $src/tests/data: $n entries, 1 other files" "$out-list.log" ;;
*)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "PASS $case_name"
