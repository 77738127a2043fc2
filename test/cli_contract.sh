#!/usr/bin/env bash
# The command-line contract of car_resize, through the real executable:
# a successful run with its report, and every bad input exiting 2 with a
# one-line message, no output written and the input unchanged.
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
           '"kept_by": "mirrored mesh"' \
           '"protective_mesh_mirrored_about": \["x", "y"\]'; do
  check "report has $key" grep -q "$key" rep/report.json
done
check "input unchanged" cmp -s barbell.off barbell.orig
"$CAR_RESIZE" barbell.off -o paper.off --scale 1.5 1 1 --energy paper --tets 5000 --quiet
check "paper energy runs" test $? -eq 0
check "same number of vertex lines" test "$(head -2 paper.off | tail -1)" = "$(head -2 barbell.off | tail -1)"
check "faces kept exactly" cmp -s <(tail -n 6896 paper.off) <(tail -n 6896 barbell.off)
check "report has importance.ply" grep -q "property float importance" rep/importance.ply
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
check "analyze exit code: $(cat err.txt)" test $? -eq 0
for key in '"saliency"' '"vulnerability"' '"fraction_above_half"' '"timings_s"'; do
  check "analysis report has $key" grep -q "$key" ana/report.json
done
check "analysis reports symmetries" grep -q '"type": "reflection"' ana/report.json
check "analysis writes no resizing" test -z "$(grep -l '"quality"' ana/report.json || true)"
check "importance.ply has every vertex" grep -q "element vertex 3456" ana/importance.ply
check "importance.ply has colours" grep -q "property uchar red" ana/importance.ply
"$CAR_RESIZE" --help >help.txt
check "help" grep -q "usage: car_resize" help.txt

# --- bad input: exit 2, one line on stderr, no output file
printf 'OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n' > nan.off
: > empty.off
head -c 2000 /dev/urandom > junk.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n' > badindex.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n' > degenerate.off
printf '5\n99999\n' > ids_out_of_range.txt
bad() {  # bad NAME ARGS...
  local name=$1; shift
  rm -f out.off
  "$CAR_RESIZE" "$@" --quiet >/dev/null 2>err.txt
  local rc=$?
  check "$name: exit 2 (got $rc)" test $rc -eq 2
  check "$name: one line" test "$(wc -l <err.txt)" -eq 1
  check "$name: says error" grep -q "error" err.txt
  check "$name: no output" test ! -e out.off
  check "$name: no stray temporary" test -z "$(ls -A | grep '^\.tmp-' || true)"
}
bad "missing file"      missing.off -o out.off --scale 1 1 1
bad "empty mesh"        empty.off -o out.off --scale 1 1 1
bad "garbage mesh"      junk.off -o out.off --scale 1 1 1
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
# the report's importance.ply is a model; given back as input with the same
# report folder it must not be overwritten
"$CAR_RESIZE" barbell.off --analyze --report clobber --quiet
cp clobber/importance.ply importance.orig
"$CAR_RESIZE" clobber/importance.ply --analyze --report clobber --quiet 2>err.txt
check "report would overwrite the input: exit 2" test $? -eq 2
check "report would overwrite the input: one line" test "$(wc -l <err.txt)" -eq 1
check "report would overwrite the input: input unchanged" cmp -s clobber/importance.ply importance.orig
bad "missing out dir"   barbell.off -o nodir/out.off --scale 1 1 1
# --- no valid result: a fold that survives every retry exits 1, writes nothing
rm -f out.off
"$CAR_RESIZE" barbell.off -o out.off --scale 0.05 20 1 "${spheres[@]}" --contrast 1000000 \
  --tets 2000 --symmetry none --quiet 2>err.txt
rc=$?
check "fold-over: exit 1 (got $rc)" test $rc -eq 1
check "fold-over: one line naming it" grep -q "inverted" err.txt
check "fold-over: one line" test "$(wc -l <err.txt)" -eq 1
check "fold-over: no output" test ! -e out.off
"$CAR_RESIZE" nan.off -o out.off --scale 1 1 1 2>err.txt
check "without --quiet the error is the last line" grep -q "error" <(tail -1 err.txt)
"$CAR_RESIZE" barbell.off -o barbell.off --scale 1.2 1 1 --quiet 2>err.txt
check "output equal to input refused" test $? -eq 2
check "input survives refusal" cmp -s barbell.off barbell.orig

echo "$pass passed, $failures failed"
test $failures -eq 0
