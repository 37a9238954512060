#!/bin/sh
# The README's embedding example: installed into a temporary prefix with `make install`, compiled
# through pkg-config against the installed library, and run on the paper's scenario.
set -u
B=${B:-build}
# the README shows this very file
awk '/^<!-- examples\/embed.c -->$/{f=1; next} f && /^```c$/{g=1; next} g && /^```$/{exit} g' README.md \
    | cmp -s - examples/embed.c || { echo "README's embedding example differs from examples/embed.c"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
san=""
[ "${SAN:-}" = 1 ] && san="SAN=1"
make --no-print-directory -s install $san PREFIX=/usr DESTDIR="$tmp/root" >"$tmp/install.log" 2>&1 \
    || { cat "$tmp/install.log"; echo "make install failed"; exit 1; }
for f in usr/include/tentou.h usr/include/tentou/dynamics.h usr/lib/libtentou.a \
         usr/lib/libtentou.so usr/lib/pkgconfig/tentou.pc usr/bin/tentou; do
    [ -e "$tmp/root/$f" ] || { echo "not installed: $f"; exit 1; }
done
# the .pc file speaks of the final prefix; point pkg-config at the staged tree
export PKG_CONFIG_SYSROOT_DIR="$tmp/root" PKG_CONFIG_PATH="$tmp/root/usr/lib/pkgconfig"
flags=$(pkg-config --cflags --libs tentou) || { echo "pkg-config does not know tentou"; exit 1; }
sanflags=""
[ "${SAN:-}" = 1 ] && sanflags="-fsanitize=address,undefined"
cc -std=c99 -Wall -Wextra -pedantic -Werror $sanflags -o "$tmp/embed" examples/embed.c $flags \
    -Wl,-rpath,"$tmp/root/usr/lib" || { echo "the example does not compile"; exit 1; }
out=$("$tmp/embed" models/scenarios/paper-push.yaml) || { echo "the example failed"; exit 1; }
echo "$out"
echo "$out" | grep -q "damage D = " || { echo "unexpected output"; exit 1; }
# the soname is versioned
readelf -d "$tmp/root/usr/lib/libtentou.so" | grep -q 'SONAME.*libtentou.so.0' \
    || { echo "libtentou.so has no versioned soname"; exit 1; }
exit 0
