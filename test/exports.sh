#!/bin/sh
# The library's interface is its TN_API functions and nothing else: libtentou.so exports only
# tn_ names (its internal tni_/tnl_ functions stay hidden), every function declared in
# include/tentou/ carries TN_API, and every TN_API function of the core is exported. The static
# libtentou-bridge.a keeps the same rule: its visible functions are exactly bridge.h's TN_API
# ones. Each check is also shown to fail: on a planted header declaration without TN_API, and
# on a planted shared library built without hidden visibility. Costs one small compile (well
# under a second).
set -u
B=${B:-build}
LIB=$B/lib/libtentou.so
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$LIB" ] || fail "no $LIB (run make first)"

# the defined dynamic symbols of a shared library that are not tn_ names
foreign_exports() {
    nm -D --defined-only "$1" | awk '{print $NF}' | grep -v '^tn_'
}
# public function declarations (a name tn_... followed by '(' at column 0) without TN_API
bare_declarations() {
    grep -HnE '^[A-Za-z_][A-Za-z0-9_ *]*[ *]tn_[a-z0-9_]+ *\(' "$@" | grep -vE ':[0-9]+:(TN_API |typedef )'
}

bad=$(foreign_exports "$LIB") && fail "$LIB exports names outside the interface:" $bad
bad=$(bare_declarations include/tentou/*.h include/tentou.h) &&
    fail "public declarations without TN_API: $bad"
# every TN_API function of the core library is exported by it (bridge.h is libtentou-bridge's)
nm -D --defined-only "$LIB" | awk '{print $NF}' | sort > "$tmp/exported"
ls include/tentou/*.h | grep -v '/bridge\.h$' | xargs sed -n 's/^TN_API .*[ *]\(tn_[a-z0-9_]*\) *(.*/\1/p' |
    sort -u > "$tmp/declared"
[ -s "$tmp/declared" ] || fail "found no TN_API declarations in include/tentou/"
missing=$(comm -23 "$tmp/declared" "$tmp/exported")
[ -z "$missing" ] || fail "declared TN_API but not exported by $LIB:" $missing

# the bridge archive: its globals of default visibility are bridge.h's TN_API functions
BRIDGE=$B/lib/libtentou-bridge.a
[ -f "$BRIDGE" ] || fail "no $BRIDGE (run make first)"
readelf -sW "$BRIDGE" | awk '$5 == "GLOBAL" && $7 != "UND" && $6 == "DEFAULT" {print $8}' |
    sort -u > "$tmp/bridge_visible"
sed -n 's/^TN_API .*[ *]\(tn_[a-z0-9_]*\) *(.*/\1/p' include/tentou/bridge.h | sort -u > "$tmp/bridge_api"
[ -s "$tmp/bridge_api" ] || fail "found no TN_API declarations in bridge.h"
cmp -s "$tmp/bridge_api" "$tmp/bridge_visible" ||
    fail "libtentou-bridge.a's visible functions differ from bridge.h's TN_API ones:" \
         $(comm -3 "$tmp/bridge_api" "$tmp/bridge_visible")

# the checks catch what they are for
cp include/tentou/model.h "$tmp/model.h"
echo 'int tn_planted(const tn_model *m);' >> "$tmp/model.h"
bare_declarations "$tmp/model.h" > /dev/null || fail "a declaration without TN_API went unnoticed"
cat > "$tmp/planted.c" <<'EOF'
#include "tentou/base.h"
int tni_planted(void) { return 1; }
TN_API int tn_planted(void) { return tni_planted(); }
EOF
cc -std=c99 -Iinclude -fPIC -shared -o "$tmp/open.so" "$tmp/planted.c" || fail "cannot build the planted library"
foreign_exports "$tmp/open.so" | grep -qx tni_planted || fail "an exported tni_ function went unnoticed"
cc -std=c99 -Iinclude -fPIC -shared -fvisibility=hidden -o "$tmp/hidden.so" "$tmp/planted.c" ||
    fail "cannot build the planted library"
bad=$(foreign_exports "$tmp/hidden.so") && fail "-fvisibility=hidden still exports:" $bad
nm -D --defined-only "$tmp/hidden.so" | grep -q ' tn_planted$' || fail "TN_API does not export"

echo "$LIB exports only its $(wc -l < "$tmp/exported") TN_API functions;" \
     "$BRIDGE shows only its $(wc -l < "$tmp/bridge_api"); the checks fail on planted faults"
