#!/usr/bin/env bash
# The .deb (issue 30): `cpack -G DEB` from the build folder; its Depends name every package
# scripts/packages.txt marks "run" and the shared libraries' packages; it holds the binaries, the data,
# the documentation, the man pages and the desktop entry under /usr; unpacked into a folder, the stripped
# binaries find the data beside themselves and render and validate it. (Installing it with apt-get on a
# fresh Debian 12: scripts/deb-check.sh, which needs the network.)
# Usage: package_test.sh BUILD_DIR SOURCE_DIR
source "$(dirname "$0")/setup.sh"

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >/dev/null)
deb=$(ls "$work"/out/hdcg_*_*.deb)
echo "built $(basename "$deb") ($(stat -c %s "$deb") bytes)"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in $(sed -e 's/#.*//' "$src/scripts/packages.txt" | awk '{ for (i = 2; i <= NF; ++i) if ($i == "run") print $1 }'); do
  echo ", $depends," | grep -q ", $p[ ,(]" || fail "Depends lacks $p (scripts/packages.txt marks it run)"
done
for p in libc6 libstdc++6 libxml2 libglfw3 libstemmer0d; do
  echo ", $depends," | grep -q ", $p[ ,(]" || fail "Depends lacks the shared library package $p (dpkg-shlibdeps)"
done
[ "$(dpkg-deb -f "$deb" Package)" = hdcg ] || fail "the package is not named hdcg"
contents=$(dpkg-deb -c "$deb" | awk '{ print $6 }')
for f in ./usr/bin/hdcg ./usr/bin/hdcg-workbench ./usr/share/hdcg/schemas/navigation.json \
         ./usr/share/hdcg/corpus/navigation/worlds/fig2.json ./usr/share/doc/hdcg/copyright \
         ./usr/share/doc/hdcg/annotation-guide.md ./usr/share/applications/hdcg-workbench.desktop \
         ./usr/share/icons/hicolor/scalable/apps/hdcg-workbench.svg ./usr/share/man/man1/hdcg.1.gz \
         ./usr/share/man/man1/hdcg-workbench.1.gz; do
  echo "$contents" | grep -qx -- "$f" || fail "the package lacks $f"
done
dpkg-deb -x "$deb" "$work/root"
R="$work/root/usr"
cd /
[ "$("$R/bin/hdcg" --version | sed -n 's/^data: //p')" = "$R/share/hdcg" ] || fail "the packaged hdcg does not find its data"
"$R/bin/hdcg" validate "$R/share/hdcg/corpus/navigation" 2>/dev/null
"$R/bin/hdcg-workbench" --screenshot corpus --out "$work/c.png" >/dev/null
for b in "$R/bin/hdcg" "$R/bin/hdcg-workbench"; do
  strings "$b" | grep -F "$src" >/dev/null && fail "$b holds the source path $src"
done
echo "package test passed"
