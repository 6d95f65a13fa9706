#!/usr/bin/env bash
# Optimal search against Fast Downward's A* with LM-cut: `--alias optimal` on
# the instances of ../shared/benchmarks/ipc/REFERENCE.tsv that give Fast
# Downward's figure (its lmcut columns), with a time limit. Every plan is
# checked by `atomplan validate`, and its cost against Fast Downward's where
# both solved (an optimal cost must be the same). Prints a Markdown table
# (domain, problem, solved or the exit code, cost, seconds, FD's) and the
# coverage of both. Asserts nothing about time; exits 1 if a plan is invalid
# or a cost differs from FD's.
#
#   bench/ipc_optimal.sh [ATOMPLAN] [TIME_LIMIT]   (defaults: build/atomplan, 30)
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
bin=${1:-$src/build/atomplan}
limit=${2:-30}
ipc=${SHARED:-$src/../shared}/benchmarks/ipc
ref=$ipc/REFERENCE.tsv
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
[ -f "$ref" ] || { echo "no REFERENCE.tsv at $ref"; exit 2; }

domain_of() {
  local dir=$1 base=${2%.pddl}
  for d in "$dir/$base-domain.pddl" "$dir/domain_$base.pddl" "$dir/domain-$base.pddl" "$dir/domain.pddl"; do
    [ -f "$d" ] && { echo "$d"; return; }
  done
}

echo "| domain | problem | solved | cost | seconds | FD solved | FD cost |"
echo "|---|---|---|---|---|---|---|"
ours=0; theirs=0; rows=0; bad=0
# (Tabs become '|' first: read would take a run of tabs, an empty field between, as one.)
while IFS='|' read -r dom prob _ _ _ _ _ _ _ fd_solved _ fd_cost; do
  [ -n "$fd_solved" ] || continue
  rows=$((rows + 1))
  dir=$ipc/$dom
  d=$(domain_of "$dir" "$prob")
  start=$EPOCHREALTIME
  timeout $((limit + 30)) "$bin" plan "$d" "$dir/$prob" --alias optimal --time-limit "$limit" --json -q \
    --plan-file "$tmp/plan" >"$tmp/out" 2>/dev/null
  rc=$?
  secs=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')
  cost=$(grep -o '"cost":[0-9.e+-]*' "$tmp/out" | cut -d: -f2)
  if [ "$rc" = 0 ]; then
    if "$bin" validate "$d" "$dir/$prob" "$tmp/plan" >/dev/null 2>&1; then
      solved=yes; ours=$((ours + 1))
      if [ "$fd_solved" = 1 ] && [ "$cost" != "$fd_cost" ]; then solved="yes (FD's cost differs)"; bad=1; fi
    else
      solved=INVALID; bad=1
    fi
  else
    solved="no($rc)"; cost="-"
  fi
  [ "$fd_solved" = 1 ] && theirs=$((theirs + 1))
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$dom" "$prob" "$solved" "$cost" "$secs" \
    "$([ "$fd_solved" = 1 ] && echo yes || echo no)" "${fd_cost:--}"
done < <(grep -v '^#' "$ref" | tail -n +2 | tr '\t' '|')
echo
echo "Solved: atomplan $ours, Fast Downward's A* with LM-cut $theirs, of $rows (limit $limit s)."
exit $bad
