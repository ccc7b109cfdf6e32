#!/bin/sh
# testgen_test.sh MODE LOBE WORK: one `lobe testgen` check (tests/testgen/CMakeLists.txt).
#   passes         a 20-program bundle passes on this GL (llvmpipe) for every target, via its run.sh
#   corrupted      one checked expected value changed: run.sh fails and names case, target, point, values;
#                  marked as a known issue of the case, it is reported and not counted (but with --strict)
#   deterministic  the same seed and count write byte-identical bundles; another seed does not; seed 7's
#                  programs are the pinned ones (the same whichever compiler built lobe)
set -u
mode=$1 lobe=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "testgen_test $mode: FAIL: $*"; exit 1; }
"$lobe" testgen --seed 7 --count 20 -o "$work/b" >"$work/gen.log" 2>&1 || { cat "$work/gen.log"; fail "testgen"; }
cat "$work/gen.log"
case $mode in
passes)
    LOBE=$lobe "$work/b/run.sh" >"$work/run.log" 2>&1
    rc=$?
    cat "$work/run.log"
    [ $rc -eq 0 ] || fail "run.sh exited $rc"
    grep -q '20 cases × 3 targets: 60 passed, 0 failed' "$work/run.log" || fail "summary"
    ;;
corrupted)
    # The first checked output of case 0003 (one with a "tolerance"): its value becomes 12345.5.
    f=$work/b/0003/case.json
    line=$(grep -n '"tolerance"' "$f" | head -n 1 | cut -d: -f1)
    [ -n "$line" ] || fail "case 0003 has no checked output"
    sed -i "${line}s/{\"value\": [^,]*, \"tolerance\"/{\"value\": 12345.5, \"tolerance\"/" "$f"
    grep -q '"value": 12345.5' "$f" || fail "could not corrupt $f"
    LOBE=$lobe "$work/b/run.sh" --target glsl450 >"$work/run.log" 2>&1
    rc=$?
    cat "$work/run.log"
    [ $rc -eq 1 ] || fail "run.sh exited $rc on a corrupted bundle (expected 1)"
    grep -q '^FAIL 0003 glsl450 point [0-9]* output [rgb]: got .*, expected 12345.5 within ' "$work/run.log" ||
        fail "no FAIL line naming case 0003, the point, the output and the values"
    grep -q '20 cases × 1 targets: 19 passed, 1 failed' "$work/run.log" || fail "summary"
    # The same failure in a case with a known driver issue: reported, not counted, unless --strict.
    sed -i 's/"known_issues": \[\]/"known_issues": ["a known bug (test)"]/' "$f"
    LOBE=$lobe "$work/b/run.sh" --target glsl450 >"$work/known.log" 2>&1
    rc=$?
    cat "$work/known.log"
    [ $rc -eq 0 ] || fail "run.sh exited $rc on a known failure (expected 0)"
    grep -q '19 passed, 0 failed, 1 known failures' "$work/known.log" || fail "known-failure summary"
    LOBE=$lobe "$work/b/run.sh" --target glsl450 --strict >"$work/strict.log" 2>&1
    [ $? -eq 1 ] || fail "run.sh --strict did not fail on a known failure"
    ;;
deterministic)
    "$lobe" testgen --seed 7 --count 20 -o "$work/again" >/dev/null || fail "second testgen"
    diff -r "$work/b" "$work/again" || fail "the same seed wrote different bundles"
    "$lobe" testgen --seed 8 --count 20 -o "$work/other" >/dev/null || fail "third testgen"
    if diff -r -q "$work/b" "$work/other" >/dev/null; then fail "another seed wrote the same bundle"; fi
    # The programs themselves are pinned, so that a seed names the same materials whichever compiler
    # built lobe (the sanitized suite is clang's, `make test` g++'s; the generator once drew in call
    # arguments, whose order C++ leaves open). A change to the generator moves this sum on purpose:
    # update it and say so (docs/testing.md, "Test bundles").
    sum=$(cat "$work"/b/*/material.lobe | sha256sum | cut -d' ' -f1)
    [ "$sum" = 71846bf5e758f6f04707f63eaac53215bafdc636645505a55b88be04ad046224 ] ||
        fail "seed 7's 20 programs changed (sha256 of their material.lobe files: $sum)"
    ;;
*) fail "unknown mode" ;;
esac
rm -rf "$work"
echo "testgen_test $mode: ok"
