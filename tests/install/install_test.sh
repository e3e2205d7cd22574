#!/usr/bin/env bash
# Installing (issue 30): `cmake --install BUILD --prefix P` into a fresh folder, then, from the root folder
# and with no variable pointing anywhere, the installed binaries find their data beside themselves
# (P/share/hdcg), render the bundled corpus, train, answer and validate; the prefix can be moved; no binary
# holds a path of the source tree; the desktop entry validates; the man pages are there.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
source "$(dirname "$0")/setup.sh"

P="$work/prefix"
cmake --install "$build" --prefix "$P" >/dev/null
for f in bin/hdcg bin/hdcg-workbench share/hdcg/schemas/navigation.json share/hdcg/schemas/h2sl.json \
         share/hdcg/corpus/navigation/worlds/fig2.json share/hdcg/corpus/handwritten \
         share/doc/hdcg/README.md share/doc/hdcg/annotation-guide.md share/doc/hdcg/copyright \
         share/applications/hdcg-workbench.desktop share/icons/hicolor/scalable/apps/hdcg-workbench.svg \
         share/man/man1/hdcg.1.gz share/man/man1/hdcg-workbench.1.gz; do
  [ -e "$P/$f" ] || fail "cmake --install did not install $f"
done

cd /
# --version: the version, the revision, and the data folder beside the executable.
v=$("$P/bin/hdcg" --version)
echo "$v"
echo "$v" | head -1 | grep -Eq '^hdcg [0-9]+\.[0-9]+\.[0-9]+ \(revision [0-9a-f]{7,}(-dirty)?|unknown\)$' || fail "hdcg --version: '$v'"
[ "$(echo "$v" | sed -n 's/^data: //p')" = "$P/share/hdcg" ] || fail "hdcg does not read its data beside itself: '$v'"
w=$("$P/bin/hdcg-workbench" --version)
[ "$(echo "$w" | sed -n 's/^data: //p')" = "$P/share/hdcg" ] || fail "hdcg-workbench does not read its data beside itself: '$w'"
if git -C "$src" rev-parse HEAD >/dev/null 2>&1; then  # a commit of this checkout (the one built, perhaps not HEAD)
  rev=$(echo "$v" | head -1 | sed -n 's/.*(revision \([0-9a-f]*\).*/\1/p')
  [ -n "$rev" ] && git -C "$src" cat-file -e "$rev^{commit}" 2>/dev/null || fail "hdcg --version names no commit of the checkout: '$v'"
fi

# The workbench renders the installed corpus offscreen, from the root folder.
"$P/bin/hdcg-workbench" --screenshot all --out "$work/a.png"
[ "$(head -c 8 "$work/a.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "the screenshot is not a PNG"
"$P/bin/hdcg-workbench" --screenshot guide --out "$work/guide.png" >/dev/null

# The CLI: validate the installed corpus, train on it, answer over its world.
"$P/bin/hdcg" validate "$P/share/hdcg/corpus/navigation" 2>&1 | tail -1
"$P/bin/hdcg" train "$P/share/hdcg/corpus/navigation" --out "$work/m.json" >/dev/null
grep -q '"written_by"' "$work/m.json" || fail "the model does not record the build that wrote it"
out=$("$P/bin/hdcg" infer --model "$work/m.json" --world "$P/share/hdcg/corpus/navigation/worlds/fig2.json" "go to the office")
echo "$out" | tail -2
echo "$out" | grep -q 'goal(r4)' || fail "infer over the installed world: '$out'"

# A prefix moved elsewhere still works (nothing absolute is compiled in).
mv "$P" "$work/moved"
[ "$("$work/moved/bin/hdcg" --version | sed -n 's/^data: //p')" = "$work/moved/share/hdcg" ] || fail "a moved prefix does not find its data"
"$work/moved/bin/hdcg" validate "$work/moved/share/hdcg/corpus/handwritten" 2>/dev/null
P="$work/moved"

# No binary holds a path of the build machine's source tree.
for b in "$P/bin/hdcg" "$P/bin/hdcg-workbench"; do
  if strings "$b" | grep -F "$src" >/dev/null; then
    strings "$b" | grep -F "$src" | head -3
    fail "$b holds the source path $src"
  fi
done

# The desktop entry validates; the man pages are gzipped roff with their name.
desktop-file-validate "$P/share/applications/hdcg-workbench.desktop" || fail "the desktop entry does not validate"
grep -q '^Exec=hdcg-workbench' "$P/share/applications/hdcg-workbench.desktop" || fail "the desktop entry's Exec"
zcat "$P/share/man/man1/hdcg.1.gz" | grep -q '^\.TH HDCG "1"' || fail "hdcg.1 has no .TH"
zcat "$P/share/man/man1/hdcg.1.gz" | grep -q '^\.SS infer' || fail "hdcg.1 lacks the infer command's help"
zcat "$P/share/man/man1/hdcg-workbench.1.gz" | grep -q -- '--screenshot' || fail "hdcg-workbench.1 lacks --screenshot"
echo "install test passed: $P"
