#!/usr/bin/env bash
# The whole benchmark suite of ../shared/benchmarks, once per instance, with
# a time limit: the paper task, the 35 + 67 IPC-2000 blocks instances and the
# generated 20-100 block instances, for a satisficing and an optimal
# configuration. Prints a Markdown table (instance, configuration, solved,
# plan length, expansions, whole-process wall time, peak RSS) and, where
# REFERENCE.md has them, FF's and lama-first's figures. Every plan is checked
# with `atomplan validate`. Asserts nothing about time. Needs GNU time.
#
#   bench/suite.sh [ATOMPLAN] [TIME_LIMIT] [SATISFICING] [OPTIMAL]
#   (defaults: build/atomplan, 60, fast, optimal; "-" skips a configuration)
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
bin=${1:-$src/build/atomplan}
limit=${2:-60}
sat=${3:-fast}
opt=${4:-optimal}
shared=${SHARED:-$src/../shared}/benchmarks
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# REFERENCE.md's rows: instance|FF|lama-first|A* LM-cut|A* blind.
awk -F'|' '/^\| (paper|prob|bw4)/ { for (i = 2; i <= 6; i++) gsub(/^ +| +$/, "", $i); print $2 "|" $3 "|" $4 "|" $5 "|" $6 }' \
  "$shared/REFERENCE.md" >"$tmp/ref"
ref() { awk -F'|' -v n="$1" -v c="$2" '$1 == n { print $c }' "$tmp/ref"; }

instances=("paper-assembly:$shared/paper-assembly/domain.pddl:$shared/paper-assembly/problem.pddl")
for p in $(ls "$shared/ipc2000-blocks/track1/" | sort -V); do
  instances+=("${p%.pddl}:$shared/ipc2000-blocks/domain.pddl:$shared/ipc2000-blocks/track1/$p")
done
for p in $(ls "$shared/ipc2000-blocks/track2/" | grep pddl | sort -V); do
  instances+=("${p%.pddl}:$shared/ipc2000-blocks/domain.pddl:$shared/ipc2000-blocks/track2/$p")
done
for p in $(ls "$shared/generated-bw4ops/" | grep -v domain | grep pddl | sort -V); do
  instances+=("${p%.pddl}:$shared/generated-bw4ops/domain.pddl:$shared/generated-bw4ops/$p")
done

echo "References (REFERENCE.md, wall / length): for $sat, FF and FD lama-first; for $opt, FD A* LM-cut and FD A* blind."
echo
echo "| instance | configuration | solved | length | expanded | wall | peak RSS | reference 1 | reference 2 |"
echo "|---|---|---|---|---|---|---|---|---|"
solved_sat=0; solved_opt=0; total_sat=0; total_opt=0
for entry in "${instances[@]}"; do
  IFS=: read -r name dom prob <<<"$entry"
  for alias in "$sat" "$opt"; do
    [ "$alias" = "-" ] && continue
    # The optimal configuration runs on the paper task and track 1 only.
    if [ "$alias" = "$opt" ]; then
      case "$prob" in */track1/*|*/paper-assembly/*) total_opt=$((total_opt+1)) ;; *) continue ;; esac
    else
      total_sat=$((total_sat+1))
    fi
    /usr/bin/time -f "%e %M" -o "$tmp/time" "$bin" plan "$dom" "$prob" --alias "$alias" --time-limit "$limit" \
      --json -q --plan-file "$tmp/plan" >"$tmp/out" 2>/dev/null
    read -r wall rss < <(tail -n 1 "$tmp/time") 2>/dev/null || { wall=0; rss=0; }  # GNU time may add a line first
    json=$(tail -n 1 "$tmp/out")
    solved=$(echo "$json" | grep -o '"solved":[a-z]*' | cut -d: -f2)
    length=$(echo "$json" | grep -o '"length":[0-9]*' | cut -d: -f2)
    expanded=$(echo "$json" | grep -o '"expanded":[0-9]*' | cut -d: -f2)
    if [ "$solved" = true ]; then
      if "$bin" validate "$dom" "$prob" "$tmp/plan" >/dev/null 2>&1; then
        [ "$alias" = "$opt" ] && solved_opt=$((solved_opt+1)) || solved_sat=$((solved_sat+1))
      else
        solved="INVALID"
      fi
    else
      solved="no"; length="-"
    fi
    if [ "$alias" = "$sat" ]; then r=$(ref "$name" 2); l=$(ref "$name" 3); else r=$(ref "$name" 4); l=$(ref "$name" 5); fi
    printf "| %s | %s | %s | %s | %s | %s s | %.1f MB | %s | %s |\n" "$name" "$alias" "$solved" "$length" \
      "${expanded:--}" "$wall" "$(echo "$rss" | awk '{print $1/1024}')" "$r" "$l"
  done
done
echo
echo "Solved: $sat $solved_sat of $total_sat; $opt $solved_opt of $total_opt (limit $limit s)."
