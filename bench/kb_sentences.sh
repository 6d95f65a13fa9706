#!/usr/bin/env bash
# What a knowledge base costs the shell per acknowledged sentence: N sentences
# (each a new fact, committed before its answer) through `atomplan shell`,
# with --kb (SQLite) and without, process start included and then taken out
# (a run with no sentences). Prints a Markdown table of medians; asserts nothing.
#   bench/kb_sentences.sh ATOMPLAN [N] [RUNS]
set -eu
bin=$1; n=${2:-300}; runs=${3:-5}
src=$(cd "$(dirname "$0")/.." && pwd)
dom="$src/domains/manipulation.scm"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for i in $(seq 1 "$n"); do echo "Part$i is on the workbench."; done >"$tmp/in.txt"
: >"$tmp/empty.txt"
seconds() {  # seconds CMD...: wall time of one run
  local t0 t1
  t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }'
}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
for mode in memory kb; do
  : >"$tmp/$mode.full"; : >"$tmp/$mode.start"
  for r in $(seq 1 "$runs"); do
    rm -f "$tmp/kb.db"*
    kb=(); [ "$mode" = kb ] && kb=(--kb "sqlite://$tmp/kb.db")
    seconds "$bin" shell "$dom" "${kb[@]}" <"$tmp/empty.txt" >>"$tmp/$mode.start"
    rm -f "$tmp/kb.db"*
    seconds "$bin" shell "$dom" "${kb[@]}" <"$tmp/in.txt" >>"$tmp/$mode.full"
  done
done
m_full=$(median <"$tmp/memory.full"); m_start=$(median <"$tmp/memory.start")
k_full=$(median <"$tmp/kb.full"); k_start=$(median <"$tmp/kb.start")
per() { awk -v f="$1" -v s="$2" -v n="$n" 'BEGIN { printf "%.2f", (f - s) * 1000 / n }'; }
echo "| $n sentences, median of $runs runs | per sentence |"
echo "|---|---|"
echo "| shell, no knowledge base | $(per "$m_full" "$m_start") ms |"
echo "| shell --kb sqlite (committed before each answer) | $(per "$k_full" "$k_start") ms |"
