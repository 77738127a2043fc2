#!/usr/bin/env bash
# The command-line contract of car_resize, through the real executable:
# a successful run with its report, and every bad input exiting 2 with a
# one-line message, no output written and the input unchanged. Every run
# has its exit code checked, so a crash or a sanitizer abort (134) fails.
set -u
work=${1:?usage: cli_contract.sh WORKDIR}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
pass=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}

"$CAR_SCENE" barbell barbell.off >/dev/null || exit 1
cp barbell.off barbell.orig
spheres=(--important sphere:-1,0,0.45,0.36 --important sphere:1,0,0.45,0.36)

# --- success: output, report, same faces, moved vertices
"$CAR_RESIZE" barbell.off -o wide.ply --scale 1.5 1 1 "${spheres[@]}" --tets 15000 --report rep --quiet 2>err.txt
rc=$?
check "success exit code ($rc): $(cat err.txt)" test $rc -eq 0
check "quiet prints nothing" test ! -s err.txt
check "output written" test -s wide.ply
check "report written" test -s rep/report.json
for key in '"input"' '"vertices"' '"faces"' '"components": 4' '"protective_mesh"' '"tets"' \
           '"min_dihedral_deg"' '"timings_s"' '"read"' '"analysis"' '"source": "user"' \
           '"importance"' '"tetmesh"' '"embed"' '"transfer"' \
           '"factor"' '"solve"' '"interpolate"' '"write"' '"total"' '"quality"' '"min_det_J"' \
           '"inverted_tets": 0' '"bbox_error"' '"important_anisotropy_mean"' \
           '"important_anisotropy_max"' '"naive_important_anisotropy_mean"' '"symmetries"' \
           '"type": "reflection"' '"residual_result"' '"residual_naive"' '"symmetry"' \
           '"kept_by": "mirrored mesh"' '"peak_memory_mb": [1-9]' \
           '"protective_mesh_mirrored_about": \["x", "y"\]'; do
  check "report has $key" grep -q "$key" rep/report.json
done
check "input unchanged" cmp -s barbell.off barbell.orig
"$CAR_RESIZE" barbell.off -o paper.off --scale 1.5 1 1 --energy paper --tets 5000 --quiet
check "paper energy runs" test $? -eq 0
check "same number of vertex lines" test "$(head -2 paper.off | tail -1)" = "$(head -2 barbell.off | tail -1)"
check "faces kept exactly" cmp -s <(tail -n 6896 paper.off) <(tail -n 6896 barbell.off)
check "report has importance.ply" grep -q "property float importance" rep/importance.ply
is_png() { test "$(head -c 4 "$1" | tail -c 3)" = PNG; }
for picture in importance symmetry resizing distortion protective_mesh; do
  check "report has $picture.png" is_png rep/$picture.png
done
check "distortion.ply: every triangle" grep -q "element face 6896" rep/distortion.ply
check "distortion.ply: per-face anisotropy" grep -q "property float naive_anisotropy" rep/distortion.ply
check "distortion.ply: a model" "$CAR_RESIZE" rep/distortion.ply --analyze --report disrep --quiet
cp -r rep rep_again
"$CAR_RESIZE" barbell.off --analyze --report rep_again --quiet
check "analysis removes a resizing's pictures" test ! -e rep_again/resizing.png -a ! -e rep_again/distortion.ply
"$CAR_RESIZE" barbell.off -o pcg.off --scale 1.5 1 1 --linear-solver pcg --tets 5000 --report pcgrep --quiet
check "pcg runs" test $? -eq 0
check "pcg reported" grep -q '"factorization": "Eigen ConjugateGradient' pcgrep/report.json

# --- the user's symmetries, without detection
"$CAR_RESIZE" barbell.off -o sym.off --scale 1.5 1 1 "${spheres[@]}" --tets 8000 --symmetry none \
  --reflect 1,0,0,0 --rigid-pair sphere:-1,0,0.45,0.36 sphere:1,0,0.45,0.36 --report symrep --quiet
check "user symmetries run" test $? -eq 0
check "user relations reported" test "$(grep -c '"origin": "user"' symrep/report.json)" -eq 2
check "no detected relation with --symmetry none" test -z "$(grep -l '"origin": "detected"' symrep/report.json || true)"
check "user rigid pair reported" grep -q '"type": "rigid"' symrep/report.json

# --- automatic importance, and the analysis alone
"$CAR_RESIZE" barbell.off -o auto.off --scale 1.5 1 1 --tets 8000 --report autorep --quiet
check "automatic importance runs" test $? -eq 0
check "automatic is the default without regions" grep -q '"source": "auto"' autorep/report.json
"$CAR_RESIZE" barbell.off --analyze --report ana --quiet 2>err.txt
rc=$?
check "analyze exit code ($rc): $(cat err.txt)" test $rc -eq 0
for key in '"saliency"' '"vulnerability"' '"fraction_above_half"' '"timings_s"'; do
  check "analysis report has $key" grep -q "$key" ana/report.json
done
check "analysis reports symmetries" grep -q '"type": "reflection"' ana/report.json
check "analysis writes no resizing" test -z "$(grep -l '"quality"' ana/report.json || true)"
check "importance.ply has every vertex" grep -q "element vertex 3456" ana/importance.ply
check "importance.ply has colours" grep -q "property uchar red" ana/importance.ply
check "analysis pictures its symmetries" is_png ana/symmetry.png
check "analysis pictures no resizing" test ! -e ana/resizing.png -a ! -e ana/distortion.ply -a ! -e ana/protective_mesh.png
"$CAR_RESIZE" barbell.off --analyze --report anay --report-up y --quiet
check "report-up y" is_png anay/symmetry.png
"$CAR_RESIZE" --help >help.txt
check "help: exit 0" test $? -eq 0
check "help" grep -q "usage: car_resize" help.txt
"$CAR_RESIZE" --version >version.txt
check "version: exit 0" test $? -eq 0
check "version" grep -Eq "^car_resize [0-9]+\.[0-9]+\.[0-9]+ \(Content_aware_resizing_3; CGAL 5\." version.txt

# --- user control: a turned wheel, repeated resizing, a scene in several files
"$CAR_SCENE" car car.off --important-ids wheels.txt >/dev/null || exit 1
wheel=box:-0.9,0.452,0,-0.4,0.7,0.5  # the rear left wheel, not the body beside it
"$CAR_RESIZE" car.off -o car_turned.off --scale 1.4 1 1 --important ids:wheels.txt \
  --rotate "$wheel" 0,1,0,20 --tets 15000 --report turnrep --quiet 2>err.txt
rc=$?
check "rotate runs ($rc): $(cat err.txt)" test $rc -eq 0
check "rotation reported" grep -q '"option": "--rotate"' turnrep/report.json
check "rotation-aware iterations reported" grep -q '"rotations": true' turnrep/report.json
number() {  # number KEY FILE: the first value of "KEY" in a report
  grep -o "\"$1\": [-0-9.e+]*" "$2" | head -1 | cut -d' ' -f2
}
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
check "turned within 1 degree ($(number angle_error_deg turnrep/report.json))" \
  below "$(number angle_error_deg turnrep/report.json)" 1
check "turned in place, within 1% ($(number centroid_error turnrep/report.json))" \
  below "$(number centroid_error turnrep/report.json)" 0.01
"$CAR_RESIZE" barbell.off -o steps.off --scale 1 0.8 1 --pin sphere:1,0,0.45,0.36 \
  --then 1 1 1.3 "${spheres[@]}" --tets 8000 --report steprep --quiet 2>err.txt
rc=$?
check "two steps run ($rc): $(cat err.txt)" test $rc -eq 0
check "two steps reported" test "$(grep -c '"solves"' steprep/report.json)" -eq 2
extent=$(grep -o '"bbox_error": \[[^]]*\]' steprep/report.json | tr -d '[],' | cut -d' ' -f2-)
for e in $extent; do check "the two steps' combined extent within 1% ($e)" below "$e" 0.01; done
check "pin of step 1 reported" grep -q '"option": "--pin"' steprep/report.json

"$CAR_SCENE" table_vase tv.off --parts tvparts >/dev/null || exit 1
parts=(tvparts/table_top.off tvparts/leg_front_left.off tvparts/leg_front_right.off
       tvparts/leg_rear_left.off tvparts/leg_rear_right.off tvparts/vase.off)
cp tv.off tv_copy.off
mkdir -p tvout
"$CAR_RESIZE" "${parts[@]}" -o tvout --scale 1.5 1 1 --tets 8000 --also tv_copy.off --quiet 2>err.txt
rc=$?
check "scene in several files runs ($rc): $(cat err.txt)" test $rc -eq 0
for p in "${parts[@]}" tv_copy.off; do check "$(basename "$p") written" test -s "tvout/$(basename "$p")"; done
"$CAR_RESIZE" tv.off -o tv_whole.off --scale 1.5 1 1 --tets 8000 --quiet
check "the whole file runs" test $? -eq 0
vertices() { awk 'NR == 2 { n = $1; next } NR > 2 && NF > 0 && k < n { print; ++k }' "$1"; }
max_difference() {  # the largest coordinate difference of two vertex lists
  paste -d' ' "$1" "$2" | awk '{ for (i = 1; i <= 3; ++i) { d = $i - $(i + 3); if (d < 0) d = -d;
                                  if (d > m) m = d } } END { print m + 0 }'
}
for p in "${parts[@]}"; do vertices "tvout/$(basename "$p")"; done > from_parts.txt
vertices tvout/tv_copy.off > carried.txt
for p in "${parts[@]}"; do vertices "$p"; done > parts_in.txt
vertices tv.off > whole_in.txt
# The parts resize as the whole file: read, they are the whole file's
# vertices, and in one run the whole file carried along (--also) lands
# exactly on them.
check "the parts are the whole file" cmp -s parts_in.txt whole_in.txt
check "parts resize as the whole file, carried in the same run ($(max_difference carried.txt from_parts.txt))" \
  below "$(max_difference carried.txt from_parts.txt)" 1e-12
# A separate run of the whole file meshes its protective mesh again, the
# same mesh as the run is deterministic: the same result, bit for bit.
vertices tv_whole.off > from_whole.txt
check "a separate run of the whole file lands on the parts ($(max_difference from_parts.txt from_whole.txt))" \
  test "$(max_difference from_parts.txt from_whole.txt)" = 0
check "a separate run of the whole file writes the same file" cmp -s tvout/tv_copy.off tv_whole.off

# --- determinism: the same command gives the same file, also run side by
# side (under load Mesh_3 used to optimise for as long as it had refined:
# 7763-7769 tets for this command in 8 parallel runs)
pids=()
for k in 1 2 3; do
  "$CAR_RESIZE" tv.off -o "tv_again$k.off" --scale 1.5 1 1 --tets 8000 --quiet &
  pids+=($!)
done
for k in 1 2 3; do
  wait "${pids[k - 1]}"
  check "run $k side by side: exit 0" test $? -eq 0
  check "run $k side by side: the same file" cmp -s "tv_again$k.off" tv_whole.off
done
check "inputs unchanged" cmp -s tv.off tv_copy.off

# --- --timings and --cache: a second target on the cached model gives the
# result a fresh cached run gives, and a damaged cache is only a miss
"$CAR_RESIZE" tv.off -o timed.off --scale 1.5 1 1 --tets 8000 --timings timings.json --quiet
check "--timings runs" test $? -eq 0
for key in '"faces"' '"tets": [1-9]' '"retries"' '"saliency"' '"symmetry"' '"tetmesh"' \
           '"factor"' '"init": [0-9]' '"space_beside_detection": false' \
           '"factorised_beside_detection": false' '"solve"' '"interpolate"' \
           '"write"' '"total"' '"peak_memory_mb": [1-9]'; do
  check "timings have $key" grep -q "$key" timings.json
done
# car_resize restarts itself under glibc.malloc.hugetlb=1 where transparent
# huge pages are not off; the result does not change
thp=$(cat /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null)
if [ -n "$thp" ] && [[ "$thp" != *"[never]"* ]]; then
  check "--timings: malloc asks for huge pages" grep -q '"huge_pages": true' timings.json
fi
CAR3_NO_HUGE_PAGES=1 "$CAR_RESIZE" tv.off -o timed_small_pages.off --scale 1.5 1 1 --tets 8000 \
  --timings small_pages.json --quiet
check "CAR3_NO_HUGE_PAGES: no huge pages" grep -q '"huge_pages": false' small_pages.json
check "CAR3_NO_HUGE_PAGES: the same result" cmp -s timed.off timed_small_pages.off
"$CAR_RESIZE" tv.off -o cached_a.off --scale 1.5 1 1 --tets 8000 --cache cache --quiet
check "--cache, first run: exit 0" test $? -eq 0
check "--cache: one file" test "$(ls cache | wc -l)" -eq 1
"$CAR_RESIZE" tv.off -o cached_b.off --scale 1 1.3 1 --tets 8000 --cache cache --timings hit.json \
  2>hit_err.txt
check "--cache, another target: exit 0" test $? -eq 0
check "--cache, another target: read from the cache" grep -q "reading the cache" hit_err.txt
check "--cache, another target: no Mesh_3" grep -q '"tetmesh": 0,' hit.json
if "$CAR_RESIZE" --version | grep -q CHOLMOD; then  # only CHOLMOD's factors are kept
  check "--cache, another target: the factorisations taken" grep -q "factorisations taken" hit_err.txt
fi
"$CAR_RESIZE" tv.off -o fresh_b.off --scale 1 1.3 1 --tets 8000 --cache fresh_cache --quiet
check "--cache: the cached run gives the fresh run's file" cmp -s cached_b.off fresh_b.off
"$CAR_RESIZE" tv.off -o cached_a2.off --scale 1.5 1 1 --tets 8000 --cache cache --quiet
check "--cache: the first target again, the same file" cmp -s cached_a.off cached_a2.off
for f in cache/*; do head -c 5000 "$f" > "$f.cut" && mv "$f.cut" "$f"; done
"$CAR_RESIZE" tv.off -o damaged.off --scale 1.5 1 1 --tets 8000 --cache cache --quiet
check "--cache: a truncated cache is a miss" test $? -eq 0
check "--cache: rebuilt after truncation, the same file" cmp -s cached_a.off damaged.off
# one byte changed in the middle: the payload's hash no longer matches
for f in cache/*; do
  size=$(stat -c %s "$f")
  printf '\xff' | dd of="$f" bs=1 seek=$((size / 2)) conv=notrunc status=none
done
"$CAR_RESIZE" tv.off -o flipped.off --scale 1.5 1 1 --tets 8000 --cache cache 2>flip_err.txt
check "--cache: a changed byte is a miss" grep -q "not cached yet" flip_err.txt
check "--cache: rebuilt after a changed byte, the same file" cmp -s cached_a.off flipped.off
"$CAR_RESIZE" tv.off -o uncached.off --scale 1.5 1 1 --tets 3000 --cache tv.off 2>cache_warn.txt
check "--cache in a file: the run goes on" test $? -eq 0 -a -s uncached.off
check "--cache in a file: a warning" grep -q "warning" cache_warn.txt
"$CAR_RESIZE" tv.off -o tuned.off --scale 1.5 1 1 --tets 9000 --cache cache --quiet
check "--cache: other options, another file" test "$(ls cache | wc -l)" -eq 2
check "--cache: inputs unchanged" cmp -s tv.off tv_copy.off

# --- bad input: exit 2, one line on stderr, no output file
printf 'OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n' > nan.off
: > empty.off
head -c 2000 /dev/urandom > junk.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n' > badindex.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n' > degenerate.off
printf '5\n99999\n' > ids_out_of_range.txt
bad() {  # bad NAME INPUT ARGS...
  local name=$1; shift
  rm -f out.off
  local before; before=$(md5sum "$1" 2>/dev/null)
  "$CAR_RESIZE" "$@" --quiet >/dev/null 2>err.txt
  local rc=$?
  check "$name: exit 2 (got $rc)" test $rc -eq 2
  check "$name: one line" test "$(wc -l <err.txt)" -eq 1
  check "$name: says error" grep -q "error" err.txt
  check "$name: no output" test ! -e out.off
  check "$name: no stray temporary" test -z "$(ls -A | grep '^\.tmp-' || true)"
  check "$name: input unchanged" test "$(md5sum "$1" 2>/dev/null)" = "$before"
}
bad "missing file"      missing.off -o out.off --scale 1 1 1
bad "empty mesh"        empty.off -o out.off --scale 1 1 1
bad "garbage mesh"      junk.off -o out.off --scale 1 1 1
bad "report-up w"       barbell.off -o out.off --scale 1 1 1 --report-up w
bad "nan coordinate"    nan.off -o out.off --scale 1 1 1
bad "index out of range" badindex.off -o out.off --scale 1 1 1
bad "all degenerate"    degenerate.off -o out.off --scale 1 1 1
bad "scale zero"        barbell.off -o out.off --scale 0 1 1
bad "scale negative"    barbell.off -o out.off --scale 1 -2 1
bad "scale nan"         barbell.off -o out.off --scale 1 1 nan
bad "scale inf"         barbell.off -o out.off --scale inf 1 1
bad "scale missing"     barbell.off -o out.off --scale 1 1
bad "no output"         barbell.off --scale 1 1 1
bad "unknown option"    barbell.off -o out.off --scale 1 1 1 --frobnicate
bad "malformed spec"    barbell.off -o out.off --scale 1 1 1 --important sphere:1,2
bad "unknown spec"      barbell.off -o out.off --scale 1 1 1 --important cube:1,2,3
bad "spec not numbers"  barbell.off -o out.off --scale 1 1 1 --important box:a,b,c,d,e,f
bad "empty region"      barbell.off -o out.off --scale 1 1 1 --important sphere:50,50,50,1
bad "component range"   barbell.off -o out.off --scale 1 1 1 --important component:9
bad "ids out of range"  barbell.off -o out.off --scale 1 1 1 --important ids:ids_out_of_range.txt
bad "ids missing file"  barbell.off -o out.off --scale 1 1 1 --important ids:nothere.txt
bad "bad contrast"      barbell.off -o out.off --scale 1 1 1 --contrast 0.5
bad "bad tets"          barbell.off -o out.off --scale 1 1 1 --tets 12.5
bad "bad energy"        barbell.off -o out.off --scale 1 1 1 --energy magic
bad "bad linear solver" barbell.off -o out.off --scale 1 1 1 --linear-solver magic
bad "unknown out ext"   barbell.off -o out.xyz --scale 1 1 1
bad "bad importance"    barbell.off -o out.off --scale 1 1 1 --importance magic
bad "user, no region"   barbell.off -o out.off --scale 1 1 1 --importance user
bad "zero weights"      barbell.off -o out.off --scale 1 1 1 --importance-weights 0,0
bad "one weight"        barbell.off -o out.off --scale 1 1 1 --importance-weights 1
bad "bad transfer"      barbell.off -o out.off --scale 1 1 1 --transfer magic
bad "bad symmetry mode" barbell.off -o out.off --scale 1 1 1 --symmetry magic
bad "zero plane normal" barbell.off -o out.off --scale 1 1 1 --reflect 0,0,0,1
bad "analyze, cache"     barbell.off --analyze --report anrep --cache cache_an
bad "timings over input" barbell.off -o out.off --scale 1 1 1 --timings barbell.off
bad "cache, no folder"  barbell.off -o out.off --scale 1 1 1 --cache ""
bad "timings, no file"  barbell.off -o out.off --scale 1 1 1 --timings ""
bad "plane, 3 numbers"  barbell.off -o out.off --scale 1 1 1 --reflect 1,0,0
bad "plane off model"   barbell.off -o out.off --scale 1 1 1 --reflect 1,0,0,40
bad "rigid pair, one spec" barbell.off -o out.off --scale 1 1 1 --rigid-pair component:1
bad "rigid pair, empty" barbell.off -o out.off --scale 1 1 1 --rigid-pair component:1 sphere:50,50,50,1
printf '0\n' > one_id.txt
printf '1\n' > other_id.txt
bad "rigid pair, one vertex" barbell.off -o out.off --scale 1 1 1 --rigid-pair ids:one_id.txt ids:other_id.txt
bad "rigid pair, same region" barbell.off -o out.off --scale 1 1 1 --rigid-pair component:1 component:1
bad "rigid pair, not congruent" barbell.off -o out.off --scale 1 1 1 --rigid-pair component:0 component:1
bad "bad symmetry weight" barbell.off -o out.off --scale 1 1 1 --symmetry-weight -1
bad "analyze no report" barbell.off --analyze
bad "analyze and -o"    barbell.off --analyze --report r2 -o out.off
printf 'OFF\n4 1 0\n0 0 0\n1e200 0 0\n0 1e200 0\n0 0 1e200\n3 0 1 2\n' > huge.off
bad "coordinates 1e200" huge.off -o out.off --scale 1.5 1 1
bad "coordinates 1e200, analysis" huge.off --analyze --report r3
head -c 3000 barbell.off > truncated.off
bad "truncated file"    truncated.off -o out.off --scale 1 1 1
cp barbell.off barbell.xyz
bad "unknown input ext" barbell.xyz -o out.off --scale 1 1 1
printf 'OFF\n1 0 0\n0 0 0\n' > point.off
bad "a single point"    point.off -o out.off --scale 1 1 1
bad "absurd scale"      barbell.off -o out.off --scale 1 1001 1
check "absurd scale: names the axis and value" grep -q "the y scale factor (1001)" err.txt
bad "unwritable output" barbell.off -o /proc/out.off --scale 1 1 1
check "unwritable output: names the output" grep -q "/proc/out.off: cannot be written" err.txt
bad "region moved out of the box" barbell.off -o out.off --scale 1 1 1 --tets 2000 \
  --translate component:1 100,0,0
check "region moved out of the box: says so" grep -q "out of the protective box" err.txt
# --- extreme but valid models resize: tiny, huge, flat, duplicated vertices
printf 'OFF\n4 2 0\n0 0 0\n1e-30 0 0\n0 1e-30 0\n0 0 1e-30\n3 0 1 2\n3 0 1 3\n' > tiny.off
printf 'OFF\n4 2 0\n0 0 0\n1e30 0 0\n0 1e30 0\n0 0 1e30\n3 0 1 2\n3 0 1 3\n' > large.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' > flat.off
printf 'OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n1 0 0\n0 0 1\n3 0 1 2\n3 3 4 5\n' > dup.off
for m in tiny large flat dup; do
  "$CAR_RESIZE" $m.off -o "${m}_out.off" --scale 1.5 1 1.2 --tets 2000 --quiet 2>err.txt
  rc=$?
  check "$m model resizes ($rc): $(cat err.txt)" test $rc -eq 0
done
check "tiny model: x extent 1.5e-30" awk 'NR > 3 && NF == 3 { if ($1 < lo) lo = $1; if ($1 > hi) hi = $1 }
  END { d = hi - lo - 1.5e-30; exit !(d < 1e-33 && d > -1e-33) }' tiny_out.off
check "flat model: stays exactly flat" awk 'NR > 3 && NF == 3 && $3 != 0 { bad = 1 } END { exit bad }' flat_out.off
# the report's importance.ply is a model; given back as input with the same
# report folder it must not be overwritten
"$CAR_RESIZE" barbell.off --analyze --report clobber --quiet
check "first analysis into clobber runs" test $? -eq 0
cp clobber/importance.ply importance.orig
"$CAR_RESIZE" clobber/importance.ply --analyze --report clobber --quiet 2>err.txt
check "report would overwrite the input: exit 2" test $? -eq 2
check "report would overwrite the input: one line" test "$(wc -l <err.txt)" -eq 1
check "report would overwrite the input: input unchanged" cmp -s clobber/importance.ply importance.orig
bad "missing out dir"   barbell.off -o nodir/out.off --scale 1 1 1
bad "then before scale"  barbell.off -o out.off --then 1 1 1 --scale 1 1 1
bad "then, 2 numbers"    barbell.off -o out.off --scale 1 1 1 --then 1 1
bad "then zero"          barbell.off -o out.off --scale 1 1 1 --then 1 0 1
bad "scale twice"        barbell.off -o out.off --scale 1 1 1 --scale 1 1 1
bad "rotate zero axis"   barbell.off -o out.off --scale 1 1 1 --rotate component:1 0,0,0,10
bad "rotate 3 numbers"   barbell.off -o out.off --scale 1 1 1 --rotate component:1 0,0,1
bad "translate, empty region" barbell.off -o out.off --scale 1 1 1 --translate sphere:50,50,50,1 0,0,1
bad "scale-region zero"  barbell.off -o out.off --scale 1 1 1 --scale-region component:1 0
bad "pin, no spec"       barbell.off -o out.off --scale 1 1 1 --pin
bad "overlapping targets" barbell.off -o out.off --scale 1 1 1 --tets 2000 --pin component:1 \
  --translate component:1 0,0,0.1
bad "bad region weight"  barbell.off -o out.off --scale 1 1 1 --pin component:1 --region-weight 0
bad "analyze with a target" barbell.off --analyze --report r4 --pin component:1
bad "two inputs, -o a file" barbell.off tv.off -o out.off --scale 1 1 1
bad "also, -o a file"    barbell.off -o out.off --scale 1 1 1 --also tv.off
bad "two inputs, no folder" barbell.off tv.off -o nofolder --scale 1 1 1
# several outputs: nothing at all is written to the folder on failure
mkdir -p outdir sub && cp barbell.off sub/barbell.off
printf 'OFF\n3 1 0\n100 100 100\n101 100 100\n100 101 100\n3 0 1 2\n' > far.off
bad_folder() {  # bad_folder NAME ARGS...
  local name=$1; shift
  "$CAR_RESIZE" "$@" --quiet >/dev/null 2>err.txt
  local rc=$?
  check "$name: exit 2 (got $rc)" test $rc -eq 2
  check "$name: one line" test "$(wc -l <err.txt)" -eq 1
  check "$name: nothing written" test -z "$(ls -A outdir)"
}
bad_folder "also missing"       barbell.off -o outdir --scale 1 1 1 --also missing.off
bad_folder "two inputs, one name" barbell.off sub/barbell.off -o outdir --scale 1 1 1
bad_folder "also outside the box" barbell.off -o outdir --scale 1.2 1 1 --tets 2000 --also far.off
bad_folder "an input as output" outdir/../barbell.off -o . --scale 1 1 1 --also tv.off
mkdir -p clobber2 && cp barbell.off clobber2/importance.ply 2>/dev/null
"$CAR_RESIZE" barbell.off clobber2/importance.ply -o outdir --scale 1 1 1 --report clobber2 \
  --quiet 2>err.txt
check "report over an input part: exit 2" test $? -eq 2
check "report over an input part: says so" grep -q "report would overwrite the input" err.txt
bad_folder "report over an --also input" barbell.off -o outdir --scale 1 1 1 \
  --also clobber2/importance.ply --report clobber2
check "report over an --also input: says so" grep -q "report would overwrite the input" err.txt
check "report over an --also input: input unchanged" cmp -s clobber2/importance.ply barbell.off
# --- no valid result: a fold that survives every retry exits 1, writes nothing
rm -f out.off
"$CAR_RESIZE" barbell.off -o out.off --scale 0.01 100 1 "${spheres[@]}" --contrast 1000000 \
  --tets 2000 --symmetry none --quiet 2>err.txt
rc=$?
check "fold-over: exit 1 (got $rc)" test $rc -eq 1
check "fold-over: one line naming it" grep -q "inverted" err.txt
check "fold-over: one line" test "$(wc -l <err.txt)" -eq 1
check "fold-over: no output" test ! -e out.off
"$CAR_RESIZE" nan.off -o out.off --scale 1 1 1 2>err.txt
check "without --quiet: exit 2" test $? -eq 2
check "without --quiet the error is the last line" grep -q "error" <(tail -1 err.txt)
"$CAR_RESIZE" barbell.off -o barbell.off --scale 1.2 1 1 --quiet 2>err.txt
check "output equal to input refused" test $? -eq 2
check "input survives refusal" cmp -s barbell.off barbell.orig

echo "$pass passed, $failures failed"
test $failures -eq 0
