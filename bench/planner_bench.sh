#!/usr/bin/env bash
# Planner benchmark: the paper task and small IPC-2000 blocks instances
# (converted to Atomese by blocks_to_atomese.py), for each search and engine.
# Prints a Markdown table: whole-process wall time (median of RUNS), search
# time, expansions, plan length, peak memory. Asserts nothing about time.
#
#   bench/planner_bench.sh [ATOMPLAN] [RUNS] [PAPER_TIME_LIMIT]
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
bin=${1:-$src/build/atomplan}
runs=${2:-5}
paper_limit=${3:-60}
shared=${SHARED:-$src/../shared}
dom=$src/domains/manipulation.scm
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

instances=("paper-assembly:$src/examples/paper-assembly/problem.scm")
for n in 4-0 5-0 6-0 7-0 8-0; do
  python3 "$here/blocks_to_atomese.py" "$shared/benchmarks/ipc2000-blocks/track1/probBLOCKS-$n.pddl" >"$tmp/$n.scm"
  instances+=("probBLOCKS-$n:$tmp/$n.scm")
done
# Larger instances, read as PDDL (heuristic searches only).
bw=$shared/benchmarks/ipc2000-blocks
for p in track1/probBLOCKS-10-0 track1/probBLOCKS-12-0 track1/probBLOCKS-15-0 track2/probblocks-25-0; do
  instances+=("$(basename "$p"):$bw/$p.pddl")
done

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

echo "| instance | search | engine | solved | length | expanded | search time | whole process (median of $runs) | peak RSS |"
echo "|---|---|---|---|---|---|---|---|---|"
for entry in "${instances[@]}"; do
  name=${entry%%:*}; prob=${entry#*:}
  for config in "bfs grounded" "bfs lifted" "paper lifted" "astar(hmax()) grounded" "astar(lmcut()) grounded" \
      "astar(lmcut()) lifted" "gbfs(hff()) grounded" "gbfs(hff()) lifted" "ehc(hff()) grounded" "ehc(hff()) lifted"; do
    set -- $config; search=$1; engine=$2
    # The tree search is exponential in the plan length: run it where it can end.
    case "$search:$name" in paper:probBLOCKS-7-0|paper:probBLOCKS-8-0|paper:probBLOCKS-1*|paper:probblocks*) continue ;; esac
    # Blind searches do not end on the larger instances.
    case "$search:$name" in bfs:probBLOCKS-1*|bfs:probblocks*|astar*:probblocks*) continue ;; esac
    limit=60; n=$runs
    if [ "$search" = paper ]; then limit=$paper_limit; n=1; fi
    : >"$tmp/times"
    for _ in $(seq "$n"); do
      d=$dom; case "$prob" in *.pddl) d=$bw/domain.pddl ;; esac
      /usr/bin/time -f "%e %M" -o "$tmp/time" "$bin" plan "$d" "$prob" --search "$search" --engine "$engine" \
        --time-limit "$limit" --json -q >"$tmp/out" 2>/dev/null
      tail -n 1 "$tmp/time" | awk '{print $1}' >>"$tmp/times"
      grep -q '"solved":true' "$tmp/out" || break  # a run that hit its limit is not repeated
    done
    wall=$(median <"$tmp/times")
    rss=$(tail -n 1 "$tmp/time" | awk '{printf "%.1f MB", $2/1024}')
    json=$(cat "$tmp/out")
    solved=$(echo "$json" | grep -o '"solved":[a-z]*' | cut -d: -f2)
    length=$(echo "$json" | grep -o '"length":[0-9]*' | cut -d: -f2)
    expanded=$(echo "$json" | grep -o '"expanded":[0-9]*' | cut -d: -f2)
    secs=$(echo "$json" | grep -o '"seconds":[0-9.e-]*' | cut -d: -f2)
    [ "$solved" = true ] || length="-"
    printf "| %s | %s | %s | %s | %s | %s | %.4f s | %.3f s | %s |\n" "$name" "$search" "$engine" "$solved" \
      "$length" "$expanded" "$secs" "$wall" "$rss"
  done
done
