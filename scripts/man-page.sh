#!/usr/bin/env bash
# Writes a man page for a binary from its own --help (help2man), with each command's --help in a
# COMMANDS section when the binary has commands (hdcg). The build runs it (CMakeLists.txt, target man).
# usage: man-page.sh BINARY NAME VERSION "one-line description" OUT.1
set -euo pipefail
bin="$1" name="$2" version="$3" what="$4" out="$5"
include="$(mktemp)"
trap 'rm -f "$include" "$out.tmp"' EXIT
# roff: a backslash is \e; a line beginning with . or ' would be a request.
escape() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }
commands="$("$bin" --help | awk '/^Subcommands:/ { on = 1; next } on && NF { print $1 }')"
if [ -n "$commands" ]; then
  {
    echo "[COMMANDS]"
    echo "Each command's options; \\fB$name COMMAND --help\\fR prints the same."
    for c in $commands; do
      echo ".SS $c"
      echo ".nf"
      "$bin" "$c" --help | sed -e "s|^Usage: [^ ]*$name |Usage: $name |" | escape
      echo ".fi"
      # A command with commands of its own (hdcg queue new|rank|...): theirs too.
      for sc in $("$bin" "$c" --help | awk '/^Subcommands:/ { on = 1; next } on && NF { print $1 }'); do
        echo ".SS $c $sc"
        echo ".nf"
        "$bin" "$c" "$sc" --help | sed -e "s|^Usage: [^ ]*$name |Usage: $name |" | escape
        echo ".fi"
      done
    done
  } > "$include"
fi
{
  echo "[FILES]"
  echo ".TP"
  echo ".I <prefix>/share/hdcg"
  echo "The schemas and the bundled corpus (or \\fB--data-dir\\fR, \\fBHDCG_DATA_DIR\\fR)."
  echo ".TP"
  echo ".I <prefix>/share/doc/hdcg"
  echo "The documentation: the formats, the engines, the annotation guide, the benchmarks."
  echo "[SEE ALSO]"
  [ "$name" = hdcg ] && echo ".BR hdcg-workbench (1)" || echo ".BR hdcg (1)"
} >> "$include"
help2man --no-info --no-discard-stderr --name="$what" --version-string="$version" --include="$include" \
  --output="$out.tmp" "$bin"
mv "$out.tmp" "$out"
