#!/usr/bin/env bash
# The man page renders without a warning (groff -w all), holds no raw control
# characters, and names every subcommand that `atomplan --help` lists.
#   man_test.sh ATOMPLAN SOURCE_DIR
set -u
bin=$1; src=$2
page="$src/docs/atomplan.1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/check.sh"
if command -v groff >/dev/null; then
  check man-renders 0 groff -man -z -w all "$page"
  [ -s "$tmp/err" ] && { echo "FAIL man-renders: groff warns:"; sed 's/^/  /' "$tmp/err"; fails=$((fails+1)); }
  groff -man -Tutf8 -P-cbu "$page" 2>/dev/null | sed "s/\xe2\x80\x90/-/g" >"$tmp/text"
  for cmd in $("$bin" --help | awk '/^Subcommands:/ {on = 1; next} on && NF { print $1 }'); do
    contains "man-lists-$cmd" "$tmp/text" "$cmd"
  done
else
  skip "groff is not installed"
fi
if LC_ALL=C grep -q $'[\x01-\x08\x0b\x0c\x0e-\x1f]' "$page"; then
  echo "FAIL man-control-characters: $page holds raw control characters (write \\f, not a form feed)"
  fails=$((fails+1))
else
  passes=$((passes+1))
fi
finish
