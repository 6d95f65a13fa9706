#!/usr/bin/env bash
# Runs every fuzz target for SECONDS from a seed corpus of the project's own
# files (and ../shared's, when it is there), and prints a table: target,
# seconds, runs, coverage, corpus size, result. A crash, a leak, undefined
# behaviour, a timeout (10 s an input) or an out-of-memory (2 GB) stops the
# target, keeps the input in BUILD/fuzz-artifacts/ and makes the script fail.
# usage: fuzz/run.sh BUILD SECONDS
set -u
build=$1; secs=$2
src=$(cd "$(dirname "$0")/.." && pwd); shared="$src/../shared"
work="$build/fuzz-work"; artifacts="$build/fuzz-artifacts"
rm -rf "$work"; mkdir -p "$work" "$artifacts"

seed() {  # seed TARGET FILE...: copies the files into TARGET's corpus
  local t=$1; shift; mkdir -p "$work/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$work/$t/$(echo "$f" | md5sum | cut -c1-16)"; done
}
pair() {  # pair TARGET DOMAIN PROBLEM: one PDDL seed, the two files joined by a NUL
  mkdir -p "$work/$1"; { cat "$2"; printf '\0'; cat "$3"; } >"$work/$1/$(echo "$2$3" | md5sum | cut -c1-16)"
}

seed atomese_fuzz "$src"/domains/*.scm "$src"/examples/*.scm "$src"/examples/*/*.scm "$src"/tests/data/*.scm \
  "$shared"/regressions/opencog/*.scm "$shared"/opencog-corpus/tq__*.scm "$shared"/opencog-differential/case-0[0-4]*.scm "$shared"/opencog-differential/shapes/case-0*.scm
seed english_fuzz "$src"/examples/paper-assembly/*.txt
mkdir -p "$work/english_fuzz"
i=0
for s in "SnapRing1 is on SnapRing2." "Where is SnapRing2?" "Put the Shaft on the workbench." "The gripper is empty." \
         "Base, Gear, Cap, Spacer and Nut are objects." "shaft is on base." "Müller is on the workbench." \
         "Move SnapRing1 from the RedBin to the BlueBin." "SnapRing1 is not on SnapRing2." "Is A on B?"; do
  printf '%s' "$s" >"$work/english_fuzz/sentence-$i"; i=$((i+1))
done
seed scene_fuzz "$src"/examples/paper-assembly/scene.scm "$shared"/regressions/inputs/*scene*.scm
mkdir -p "$work/plan_fuzz"
printf '(unstack (ConceptNode "SnapRing1") (ConceptNode "SnapRing2"))\n(place (ConceptNode "SnapRing1") (ConceptNode "workbench"))\n' \
  >"$work/plan_fuzz/paper-steps"
seed png_fuzz "$shared"/regressions/inputs/*.png
pair pddl_fuzz "$src/tests/data/pddl/rooms-domain.pddl" "$src/tests/data/pddl/rooms-problem.pddl"
for p in "$src"/tests/data/edge/goal-*.pddl; do pair pddl_fuzz "$src/tests/data/edge/domain.pddl" "$p"; done
if [ -d "$shared/benchmarks/ipc2000-blocks" ]; then
  pair pddl_fuzz "$shared/benchmarks/ipc2000-blocks/domain.pddl" "$shared/benchmarks/ipc2000-blocks/track1/probBLOCKS-4-0.pddl"
fi
mkdir -p "$work/planner_fuzz"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$src/tests/lsan.supp
printf '%-14s %8s %10s %8s %8s  %s\n' target seconds runs cov corpus result
failed=0
for t in atomese_fuzz pddl_fuzz english_fuzz scene_fuzz plan_fuzz png_fuzz planner_fuzz; do
  log="$work/$t.log"
  "$build/fuzz/$t" "$work/$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -artifact_prefix="$artifacts/$t-" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  corpus=$(find "$work/$t" -type f | wc -l)
  if [ "$rc" -eq 0 ]; then result=ok; else result="FAILED (exit $rc; input in $artifacts)"; failed=1; fi
  printf '%-14s %8s %10s %8s %8s  %s\n' "$t" "$secs" "${runs:-?}" "${cov:-?}" "$corpus" "$result"
  if [ "$rc" -ne 0 ]; then grep -m1 -A25 -E 'ERROR|runtime error|deadly signal|Timeout|out-of-memory' "$log"; fi
done
exit $failed
