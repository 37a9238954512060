#!/bin/sh
# tentou-view built where OSMesa is absent (Mesa 25.1 removed it; distributions after Debian 13
# will not ship it): the build leaves the OSMesa back end out, offscreen rendering goes through
# EGL without being asked, the goldens of test/golden/ match pixel for pixel, and asking for
# OSMesa is a clear error. Only the viewer is rebuilt (the library's objects are reused): seconds.
B=${B:-build}
SAN=${SAN:-}
[ -f "$B/lib/libtentou.a" ] || { echo "viewer_no_osmesa: $B/lib/libtentou.a is missing: make first"; exit 1; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/b"
cp -Rp "$B/obj" "$B/lib" "$T/b/" && rm -rf "$T/b/obj/viewer" || exit 1
if ! make --no-print-directory -s B="$T/b" SAN="$SAN" HAVE_OSMESA= "$T/b/bin/tentou-view" \
        >"$T/make.log" 2>&1; then
    echo "viewer_no_osmesa: the viewer does not build without OSMesa:"; cat "$T/make.log"; exit 1
fi
V=$T/b/bin/tentou-view
fail=0
if ldd "$V" | grep -qi osmesa; then echo "the viewer built without OSMesa still links it:"; ldd "$V"; fail=1; fi
# Mesa's EGL driver is unloaded before exit, so LeakSanitizer cannot tell its blocks from ours
export LSAN_OPTIONS=detect_leaks=0
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || { echo "cannot write the demo"; exit 1; }
for t in 0.00 0.70 1.20; do
    "$V" "$T/demo.csv" --check "test/golden/demo_fall_t$t.png" --time $t >"$T/check.log" 2>&1 ||
        { echo "golden mismatch without OSMesa at t=$t:"; cat "$T/check.log"; fail=1; }
    if grep -q "trying EGL" "$T/check.log"; then echo "an OSMesa attempt in a build without it"; fail=1; fi
done
for c in "0.60 round_fall_t0.60" "1.30 round_fall_t1.30_peaks --peaks"; do
    set -- $c
    g=test/golden/$2.png t=$1
    shift 2
    "$V" test/data/viewer/round-fall.csv --check "$g" --time $t "$@" >"$T/check.log" 2>&1 ||
        { echo "golden mismatch without OSMesa: $g"; cat "$T/check.log"; fail=1; }
done
if "$V" "$T/demo.csv" --snapshot "$T/x.png" --backend osmesa >"$T/osmesa.log" 2>&1; then
    echo "--backend osmesa succeeded in a build without OSMesa"; fail=1
fi
grep -q "this build has no OSMesa" "$T/osmesa.log" ||
    { echo "no clear error for --backend osmesa:"; cat "$T/osmesa.log"; fail=1; }
[ ! -e "$T/x.png" ] || { echo "a refused snapshot left a file"; fail=1; }
[ $fail = 0 ] && echo "viewer_no_osmesa: EGL alone renders the goldens exactly; --backend osmesa refused"
exit $fail
