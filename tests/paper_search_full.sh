#!/usr/bin/env bash
# Slow test (label "slow", about 75 s): the paper's own tree search on the
# paper's own task finds a plan of the same length as breadth-first search,
# and the plan is valid. usage: paper_search_full.sh ATOMPLAN SOURCE_DIR
set -u
bin=$1; src=$2
dom=$src/domains/manipulation.scm; prob=$src/examples/paper-assembly/problem.scm
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" plan "$dom" "$prob" -q --plan-file "$tmp/bfs.plan" >/dev/null || { echo "FAIL bfs"; exit 1; }
"$bin" plan "$dom" "$prob" --search paper --time-limit 600 --plan-file "$tmp/paper.plan" >/dev/null 2>"$tmp/err" \
  || { echo "FAIL paper search"; cat "$tmp/err"; exit 1; }
tail -1 "$tmp/err"
bfs_len=$(wc -l <"$tmp/bfs.plan"); paper_len=$(wc -l <"$tmp/paper.plan")
echo "bfs: $bfs_len steps; paper: $paper_len steps"
[ "$bfs_len" -eq 10 ] && [ "$paper_len" -eq "$bfs_len" ] || { echo "FAIL lengths differ"; exit 1; }
"$bin" validate "$dom" "$prob" "$tmp/paper.plan" || { echo "FAIL paper plan invalid"; exit 1; }
echo "1 passed, 0 failed"
