#!/usr/bin/env bash
# The list of hot functions that the static program is laid out by
# (src/cli/hot-symbols.txt, CMakeLists.txt) still names the program's
# functions: most of its names are in the program. A list gone stale does
# no harm but loses the layout; scripts/hot-symbols.sh writes a new one.
#
#   hot_symbols_test.sh ATOMPLAN LIST
set -euo pipefail
bin=$1
list=$2
if ! command -v nm >/dev/null; then
  echo "SKIP: no nm"
  exit 77
fi
total=$(sort -u "$list" | wc -l)
found=$(nm "$bin" | awk '{ print $NF }' | sort -u | comm -12 - <(sort -u "$list") | wc -l)
echo "hot-symbols: $found of $total names are in $bin"
if [ "$total" -lt 200 ]; then
  echo "FAIL: the list has only $total names" >&2
  exit 1
fi
if [ $((found * 100)) -lt $((total * 80)) ]; then
  echo "FAIL: fewer than 80% of the names are in the program: run scripts/hot-symbols.sh" >&2
  exit 1
fi
