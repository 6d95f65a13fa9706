#!/usr/bin/env bash
# The IPC collection (../shared/benchmarks/ipc/): every instance of every
# domain, or only REFERENCE.tsv's sample, with one configuration and a time
# limit. Every plan is checked by `atomplan validate` (costs included).
# Prints a Markdown table per domain (solved, cost, length, time, memory,
# beside lama-first's and FF's figures where REFERENCE.tsv has them) and a
# summary: coverage per domain against lama-first's and FF's on the same
# instances, and the IPC quality score (for each instance, the best known
# cost -- lama-first's or ours -- divided by ours; 0 when unsolved), ours and
# lama-first's on the same best known costs.
# Asserts nothing about time. Needs GNU time.
#
#   bench/ipc_suite.sh [ATOMPLAN] [TIME_LIMIT] [ALIAS] [sample|all] [DOMAIN...]
#   (defaults: build/atomplan, 60, fast, sample, every domain)
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
bin=${1:-$src/build/atomplan}
limit=${2:-60}
alias=${3:-fast}
which=${4:-sample}
shift $(($# < 4 ? $# : 4))
ipc=${SHARED:-$src/../shared}/benchmarks/ipc
ref=$ipc/REFERENCE.tsv
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
[ -d "$ipc" ] || { echo "no IPC collection at $ipc"; exit 2; }

domains=("$@")
[ ${#domains[@]} -gt 0 ] || mapfile -t domains < <(ls "$ipc" | while read -r d; do [ -d "$ipc/$d" ] && echo "$d"; done)

# REFERENCE.tsv: domain problem lama_solved lama_seconds lama_length lama_cost ff_solved ff_seconds ff_length ...
field() { awk -F'\t' -v d="$1" -v p="$2" -v c="$3" '$1 == d && $2 == p { print $c }' "$ref"; }

# The domain file of an instance: domain.pddl, or PROBLEM-domain.pddl / domain_PROBLEM.pddl beside it.
domain_of() {
  local dir=$1 prob=$2 base=${2%.pddl}
  for d in "$dir/$base-domain.pddl" "$dir/domain_$base.pddl" "$dir/domain-$base.pddl" "$dir/domain.pddl"; do
    [ -f "$d" ] && { echo "$d"; return; }
  done
}

summary="$tmp/summary"
: >"$summary"
times="$tmp/times"  # per instance: our seconds (the limit when unsolved), lama-first's, and whether it solved
: >"$times"
for dom in "${domains[@]}"; do
  dir=$ipc/$dom
  if [ "$which" = sample ]; then
    mapfile -t probs < <(awk -F'\t' -v d="$dom" '$1 == d { print $2 }' "$ref")
  else
    mapfile -t probs < <(ls "$dir" | grep -v domain | grep '\.pddl$' | sort -V)
  fi
  [ ${#probs[@]} -gt 0 ] || continue
  echo "### $dom ($alias, $limit s)"
  echo
  echo "| problem | solved | cost | length | seconds | peak RSS | lama-first cost | FF length |"
  echo "|---|---|---|---|---|---|---|---|"
  solved=0; lama=0; ff=0; score=0; lscore=0
  for p in "${probs[@]}"; do
    d=$(domain_of "$dir" "$p")
    /usr/bin/time -f "%e %M" -o "$tmp/time" timeout $((limit + 30)) "$bin" plan "$d" "$dir/$p" --alias "$alias" \
      --time-limit "$limit" --json -q --plan-file "$tmp/plan" >"$tmp/out" 2>"$tmp/err"
    read -r wall rss < <(tail -n 1 "$tmp/time") 2>/dev/null || { wall=0; rss=0; }
    json=$(tail -n 1 "$tmp/out")
    ok=$(echo "$json" | grep -o '"solved":[a-z]*' | cut -d: -f2)
    length=$(echo "$json" | grep -o '"length":[0-9]*' | cut -d: -f2)
    cost=$(echo "$json" | grep -o '"cost":[0-9.e+-]*' | cut -d: -f2)
    if [ "$ok" = true ]; then
      if "$bin" validate "$d" "$dir/$p" "$tmp/plan" >"$tmp/valid" 2>&1; then
        solved=$((solved + 1))
      else
        ok=INVALID
      fi
    else
      why=$(head -c 60 "$tmp/err" | tr '\n|' '  ')
      ok="no${why:+ ($why)}"; length="-"; cost="-"
    fi
    lc=$(field "$dom" "$p" 6); ls_=$(field "$dom" "$p" 3); fl=$(field "$dom" "$p" 9); fs=$(field "$dom" "$p" 7)
    [ "$ls_" = 1 ] && lama=$((lama + 1))
    if [ -n "$ls_" ]; then
      ours=$wall; [ "$ok" = true ] || ours=$limit
      echo "$ours $(field "$dom" "$p" 4) $ls_" >>"$times"
    fi
    [ "$fs" = 1 ] && ff=$((ff + 1))
    if [ "$ok" = true ]; then
      best=$cost
      [ -n "$lc" ] && best=$(awk -v a="$lc" -v b="$cost" 'BEGIN { print (a < b ? a : b) }')
      score=$(awk -v s="$score" -v b="$best" -v c="$cost" 'BEGIN { printf "%.3f", s + (c > 0 ? b / c : 1) }')
    fi
    if [ "$ls_" = 1 ] && [ -n "$lc" ]; then
      best=$lc
      [ "$ok" = true ] && best=$(awk -v a="$lc" -v b="$cost" 'BEGIN { print (a < b ? a : b) }')
      lscore=$(awk -v s="$lscore" -v b="$best" -v c="$lc" 'BEGIN { printf "%.3f", s + (c > 0 ? b / c : 1) }')
    fi
    printf "| %s | %s | %s | %s | %s | %.1f MB | %s | %s |\n" "$p" "$ok" "$cost" "$length" "$wall" \
      "$(echo "${rss:-0}" | awk '{print $1/1024}')" "${lc:--}" "${fl:--}"
  done
  echo
  echo "$dom|${#probs[@]}|$solved|$lama|$ff|$score|$lscore" >>"$summary"
done
echo "### Summary ($alias, $limit s, $which)"
echo
echo "| domain | instances | solved | lama-first solved | FF solved | IPC score | lama-first's |"
echo "|---|---|---|---|---|---|---|"
awk -F'|' '{ printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7; n += $2; s += $3; l += $4; f += $5; q += $6; r += $7 }
  END { printf "| all | %d | %d | %d | %d | %.3f | %.3f |\n", n, s, l, f, q, r }' "$summary"
# Time to the first plan against lama-first's, on the instances lama-first
# solved (ours counted at the limit where we did not): the medians, and how
# often ours came first (REFERENCE's times include Fast Downward's ~0.6 s translator).
if [ -s "$times" ]; then
  echo
  awk '$3 == 1 { n++; o[n] = $1; l[n] = $2; if ($1 <= $2) first++ }
    function median(a, n,   i, j, t) {
      for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    END { if (n) printf "Time to the first plan on the %d instances lama-first solved: median %.2f s (lama-first %.2f s); ours as fast or faster on %d.\n", n, median(o, n), median(l, n), first }' "$times"
fi
