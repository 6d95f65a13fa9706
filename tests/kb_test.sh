#!/usr/bin/env bash
# The persistent knowledge base end to end: usage: kb_test.sh ATOMPLAN SOURCE_DIR
# SQLite files in a temporary folder; a real PostgreSQL server started here
# on loopback (tests/postgres.sh) and stopped at the end.
set -u
bin=$1; src=$2
tmp=$(mktemp -d)
cleanup() {
  "$src/tests/postgres.sh" stop "$tmp/pg" >/dev/null 2>&1
  jobs -p | xargs -r kill -9 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
. "$src/tests/check.sh"

if "$bin" lessons --kb "sqlite://$tmp/probe.db" 2>&1 | grep -q "leaves out"; then
  skip "this build has no persistent knowledge base"
  finish
fi
have() {  # have COMMAND...: the command's component is there
  "$bin" "$@" >"$tmp/probe" 2>&1
  ! grep -q "component, which is not available" "$tmp/probe"
}
have_language=1; have parse "x" || have_language=0
have_perception=1; have render /dev/null -o /dev/null || have_perception=0
dom="$src/domains/manipulation.scm"
paper="$src/examples/paper-assembly/problem.scm"
kb="sqlite://$tmp/kb.db"

# OpenCog's storage verbs in `run`: one run stores, the next loads and queries.
cat >"$tmp/store.scm" <<EOS
(use-modules (opencog) (opencog persist))
(Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "SnapRing2")))
(Evaluation (Predicate "on") (List (Concept "SnapRing2") (Concept "RedBin")))
(cog-set-value! (Concept "SnapRing1") (Predicate "weight") (FloatValue 0.25))
; OpenCog's (RocksStorageNode "rocks://...") with the node's type changed
(define storage (SQLiteStorageNode "rocks://$tmp/verbs.db"))
(cog-open storage)
(store-atomspace)
(cog-close storage)
EOS
cat >"$tmp/load.scm" <<EOS
(cog-open (SQLiteStorageNode "sqlite://$tmp/verbs.db"))
(load-atomspace)
(cog-execute! (Get (Evaluation (Predicate "on") (List (Variable "\$x") (Concept "SnapRing2")))))
EOS
check run-store 0 "$bin" run "$tmp/store.scm"
check run-load 0 "$bin" run "$tmp/load.scm"
contains run-load "$tmp/out" '(ConceptNode "SnapRing1")'
printf '(cog-open (SQLiteStorageNode "sqlite:///no/such/dir/kb.db"))\n' >"$tmp/bad-open.scm"
check run-bad-open 2 "$bin" run "$tmp/bad-open.scm"
contains run-bad-open "$tmp/err" "bad-open.scm:1:1"
contains run-bad-open "$tmp/err" "cannot open the knowledge base"

# plan --kb: the first call plans and remembers, the next ones (another
# agent, the same task under other names) answer from memory after a replay.
check plan-kb-first 0 "$bin" plan "$dom" "$paper" --kb "$kb" --agent robot1 --json
lacks plan-kb-first "$tmp/out" "from_memory"
check plan-kb-again 0 "$bin" plan "$dom" "$paper" --kb "$kb" --agent robot2 --json
contains plan-kb-again "$tmp/out" '"learnt_by":"robot1"'
sed -e 's/SnapRing/Ring/g; s/BearingSleeve/Sleeve/g' "$paper" >"$tmp/renamed.scm"
check plan-kb-renamed 0 "$bin" plan "$dom" "$tmp/renamed.scm" --kb "$kb" --agent robot3
contains plan-kb-renamed "$tmp/err" "from memory: a plan learnt"
contains plan-kb-renamed "$tmp/out" '(ConceptNode "Ring1")'
"$bin" plan "$dom" "$tmp/renamed.scm" --kb "$kb" -q >"$tmp/plan.txt" 2>/dev/null
check plan-kb-valid 0 "$bin" validate "$dom" "$tmp/renamed.scm" "$tmp/plan.txt"
check lessons 0 "$bin" lessons --kb "$kb"
contains lessons "$tmp/out" "1 task solved"
contains lessons "$tmp/out" "by robot1, reused 3 times"
check lessons-json 0 "$bin" lessons --kb "$kb" --json
contains lessons-json "$tmp/out" '"learnt_by":"robot1"'

# Bad stores are refused, with the reason, and nothing is read.
printf 'just some text, not a database at all, but long enough to look like one...' >"$tmp/text.db"
check kb-not-a-database 2 "$bin" plan "$dom" "$paper" --kb "sqlite://$tmp/text.db"
contains kb-not-a-database "$tmp/err" "not a database"
check kb-bad-url 2 "$bin" lessons --kb "mysql://somewhere/kb"
contains kb-bad-url "$tmp/err" "sqlite:///path/kb.db or postgresql://"
cp "$tmp/kb.db" "$tmp/old.db"
rm -f "$tmp/old.db-wal" "$tmp/old.db-shm"
if command -v sqlite3 >/dev/null; then
  sqlite3 "$tmp/old.db" "UPDATE atomplan_meta SET value = '0' WHERE key = 'version'"
  check kb-old-version 2 "$bin" lessons --kb "sqlite://$tmp/old.db"
  contains kb-old-version "$tmp/err" "written by another version of atomplan (store version 0)"
fi

if [ "$have_language" = 1 ]; then
  # What one shell was told is there for the next; undo takes back one's own change.
  printf 'Gear7 and Shaft2 are objects.\nThe workbench is a fixed object.\nShaft2 is on the workbench.\nGear7 is on Shaft2.\nGear7 is on the workbench.\nPut Shaft2 on Gear7.\n' >"$tmp/one.txt"
  check shell-kb-one 0 "$bin" shell "$dom" --kb "$kb" <"$tmp/one.txt"
  contains shell-kb-one "$tmp/out" "Noted: on(Gear7, Shaft2)."
  contains shell-kb-one "$tmp/out" "That contradicts what I know"
  printf 'Where is Gear7?\ngoal\nplan\nplan\nGear7 is on the workbench.\n' >"$tmp/two.txt"
  check shell-kb-two 0 "$bin" shell "$dom" --kb "$kb" <"$tmp/two.txt"
  contains shell-kb-two "$tmp/out" "Gear7 is on Shaft2."
  contains shell-kb-two "$tmp/out" "on(Shaft2, Gear7)"
  contains shell-kb-two "$tmp/out" '(stack (ConceptNode "Shaft2") (ConceptNode "Gear7"))'
  contains shell-kb-two "$tmp/out" "From memory: a plan learnt"
  contains shell-kb-two "$tmp/out" "That contradicts what I know: Gear7 is already on Shaft2"
  printf 'Gear7 is not on Shaft2.\nundo\nundo\nWhere is Gear7?\n' >"$tmp/three.txt"
  check shell-kb-undo 0 "$bin" shell "$dom" --kb "$kb" <"$tmp/three.txt"
  contains shell-kb-undo "$tmp/out" "Undone: on(Gear7, Shaft2) is back."
  contains shell-kb-undo "$tmp/out" "Nothing to undo."
  contains shell-kb-undo "$tmp/out" "Gear7 is on Shaft2."

  # Two operators at once cannot store a contradiction between them: a shell
  # that read the store before another one wrote checks against the newest.
  rm -f "$tmp/race.db"*
  printf 'Gear7 and Shaft2 are objects.\nThe workbench is a fixed object.\n' | "$bin" shell "$dom" --kb "sqlite://$tmp/race.db" >/dev/null 2>&1
  mkfifo "$tmp/race.fifo"
  "$bin" shell "$dom" --kb "sqlite://$tmp/race.db" <"$tmp/race.fifo" >"$tmp/race.out" 2>&1 &
  racer=$!
  exec 8>"$tmp/race.fifo"
  echo "Where is Gear7?" >&8
  for _ in $(seq 1 300); do grep -q "Gear7" "$tmp/race.out" && break; sleep 0.01; done
  echo "Gear7 is on Shaft2." | "$bin" shell "$dom" --kb "sqlite://$tmp/race.db" >/dev/null 2>&1
  echo "Gear7 is on the workbench." >&8
  exec 8>&-
  wait "$racer"
  contains race-refused "$tmp/race.out" "That contradicts what I know: Gear7 is already on Shaft2"
  echo "Where is Gear7?" | "$bin" shell "$dom" --kb "sqlite://$tmp/race.db" >"$tmp/race2.out" 2>&1
  contains race-store-unchanged "$tmp/race2.out" "Gear7 is on Shaft2."

  # SIGKILL in the middle of a stream of writes: every acknowledged sentence
  # is in the store, and the store reads back whole.
  for round in 1 2 3; do
    rm -f "$tmp/kill.db"*
    mkfifo "$tmp/fifo.$round"
    "$bin" shell "$dom" --kb "sqlite://$tmp/kill.db" <"$tmp/fifo.$round" >"$tmp/acks.$round" 2>&1 &
    pid=$!
    exec 7>"$tmp/fifo.$round"
    for i in $(seq 1 400); do echo "Part$i is on the workbench." >&7; done
    want=$((20 + RANDOM % 150))
    for _ in $(seq 1 500); do
      [ "$(grep -c '^Noted' "$tmp/acks.$round")" -ge "$want" ] && break
      sleep 0.01
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    exec 7>&-
    acked=$(grep '^Noted' "$tmp/acks.$round" | sed 's/Noted: on(\(Part[0-9]*\), workbench)./\1/')
    echo show | "$bin" shell "$dom" --kb "sqlite://$tmp/kill.db" >"$tmp/after.$round" 2>&1
    missing=0
    for p in $acked; do grep -q "\"$p\"" "$tmp/after.$round" || missing=$((missing+1)); done
    n=$(echo "$acked" | wc -w)
    if [ "$n" -ge 20 ] && [ "$missing" -eq 0 ] && ! grep -q "bad content" "$tmp/after.$round"; then
      passes=$((passes+1))
    else
      echo "FAIL kill-round-$round: $n acknowledged, $missing of them missing after SIGKILL"; fails=$((fails+1))
    fi
  done

  # Two processes writing one SQLite file at once wait for each other.
  rm -f "$tmp/two.db"*
  for w in A B; do
    for i in $(seq 1 60); do echo "Part$w$i is on the workbench."; done >"$tmp/w$w.txt"
    "$bin" shell "$dom" --kb "sqlite://$tmp/two.db" <"$tmp/w$w.txt" >"$tmp/w$w.out" 2>&1 &
  done
  wait
  echo show | "$bin" shell "$dom" --kb "sqlite://$tmp/two.db" >"$tmp/two.out" 2>&1
  n=$(grep -c '(ConceptNode "Part[AB]' "$tmp/two.out")
  if [ "$n" -eq 120 ] && ! grep -q "could not keep" "$tmp/wA.out" "$tmp/wB.out"; then
    passes=$((passes+1))
  else
    echo "FAIL two-writers: $n of 120 facts kept"; grep -h "could not" "$tmp/wA.out" "$tmp/wB.out" | head -3
    fails=$((fails+1))
  fi
fi

# A fleet: four robot processes on one real PostgreSQL database.
pg=$("$src/tests/postgres.sh" start "$tmp/pg")
rc=$?
if [ "$rc" -ne 0 ] || [ -z "$pg" ]; then
  echo "FAIL postgres: tests/postgres.sh could not start a server (exit $rc)"; fails=$((fails+1))
else
  if [ "$have_language" = 1 ]; then
    for r in 1 2 3 4; do
      { echo "Part${r}a and Part${r}b are objects."
        for i in $(seq 1 15); do echo "Thing$r-$i is on the workbench."; done
        echo "Part${r}a is on the workbench."; echo "Part${r}b is on Part${r}a."; } >"$tmp/robot$r.txt"
      "$bin" shell "$dom" --kb "$pg" --agent "robot$r" <"$tmp/robot$r.txt" >"$tmp/robot$r.out" 2>&1 &
    done
    wait
    # Each sees every other's facts.
    for r in 1 2 3 4; do
      printf 'Where is Part1b?\nWhere is Part4b?\nshow\n' | "$bin" shell "$dom" --kb "$pg" --agent "robot$r" >"$tmp/see$r.out" 2>&1
      contains "fleet-sees-$r" "$tmp/see$r.out" "Part1b is on Part1a."
      contains "fleet-sees-$r" "$tmp/see$r.out" "Part4b is on Part4a."
    done
    n=$(grep -c '(ConceptNode "Thing' "$tmp/see1.out")
    if [ "$n" -eq 60 ]; then passes=$((passes+1)); else echo "FAIL fleet-no-write-lost: $n of 60"; fails=$((fails+1)); fi
  fi
  # Plans: each robot solves a task of its own, all at once; then each is
  # given another robot's task under other object names, and reuses that
  # robot's plan.
  blocks="$src/tests/data/benchmarks/ipc2000-blocks"
  probs=(x probBLOCKS-5-0 probBLOCKS-5-1 probBLOCKS-5-2 probBLOCKS-6-0)
  for r in 1 2 3 4; do
    "$bin" plan "$blocks/domain.pddl" "$blocks/track1/${probs[$r]}.pddl" --kb "$pg" --agent "robot$r" --json \
      >"$tmp/own$r.json" 2>"$tmp/own$r.err" &
  done
  wait
  for r in 1 2 3 4; do lacks "fleet-solves-$r" "$tmp/own$r.json" "from_memory"; contains "fleet-solves-$r" "$tmp/own$r.json" '"solved":true'; done
  for r in 1 2 3 4; do
    o=$(( r % 4 + 1 ))
    # Every block renamed: A becomes AA, B becomes BB, ...
    sed -E ':a; s/([ (])([A-F])([ )])/\1\2\2\3/; ta' "$blocks/track1/${probs[$o]}.pddl" >"$tmp/theirs$r.pddl"
    "$bin" plan "$blocks/domain.pddl" "$tmp/theirs$r.pddl" --kb "$pg" --agent "robot$r" --json \
      >"$tmp/theirs$r.json" 2>"$tmp/theirs$r.err" &
  done
  wait
  for r in 1 2 3 4; do
    o=$(( r % 4 + 1 ))
    contains "fleet-reuses-$r" "$tmp/theirs$r.json" "\"learnt_by\":\"robot$o\""
    contains "fleet-reuses-$r" "$tmp/theirs$r.json" '"action":"stack"'
  done
  check fleet-lessons 0 "$bin" lessons --kb "$pg" --json
  contains fleet-lessons "$tmp/out" '"uses":1'
  n=$(grep -o '"task":' "$tmp/out" | wc -l)
  if [ "$n" -eq 4 ]; then passes=$((passes+1)); else echo "FAIL fleet-four-tasks: $n tasks"; fails=$((fails+1)); fi
fi

if [ "$have_perception" = 1 ]; then
  # The robot's loop: plans recalled, outcomes recorded, troublesome objects reported.
  for seed in 1 2 3; do
    "$bin" demo --kb "sqlite://$tmp/demo.db" --out "$tmp/demo" --fault-rate 0.3 --seed "$seed" --agent "arm$seed" \
      >"$tmp/demo$seed.out" 2>&1
  done
  contains demo-kb-recalls "$tmp/demo3.out" "I remember a plan for this"
  check demo-lessons 0 "$bin" lessons --kb "sqlite://$tmp/demo.db"
  contains demo-lessons "$tmp/out" "failed grasps"
  contains demo-lessons "$tmp/out" "Troublesome:"
fi

finish
