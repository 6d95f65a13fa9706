#!/usr/bin/env bash
# Right or refused: the defects of ../shared/regressions (each must stay fixed)
# and the tasks whose answer is known without search, run through every search,
# engine and alias. usage: regressions_test.sh ATOMPLAN SOURCE_DIR SHARED_DIR
set -u
bin=$1; src=$2; shared=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/check.sh"  # contains, lacks, skip, finish; check is this file's own (with a timeout)
check() {  # check NAME EXPECTED_EXIT CMD... ; stdout in $tmp/out, stderr in $tmp/err
  local name=$1 want=$2; shift 2
  timeout 120 "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  stderr: /' "$tmp/err" | head -5; fails=$((fails+1)); return 1
  fi
  passes=$((passes+1)); return 0
}
contains() {  # contains NAME FILE TEXT
  if ! grep -qF -- "$3" "$2"; then echo "FAIL $1: '$3' not in output"; sed 's/^/  /' "$2" | head -10; fails=$((fails+1)); else passes=$((passes+1)); fi
}

# ---- Tasks whose answer is known, through every search, engine and alias.
edge="$src/tests/data/edge"
searches=("--search bfs" "--search bfs --engine lifted" "--search bfs --perimeter 0" "--search paper"
          "--search astar(blind())" "--search astar(hmax())" "--search astar(lmcut())" "--search gbfs(hff())"
          "--search ehc(hff())" "--search anytime(hff())" "--alias fast" "--alias optimal" "--alias anytime")
for s in "${searches[@]}"; do
  # shellcheck disable=SC2086
  check "goal-true $s" 0 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-true.pddl" &&
    { [ ! -s "$tmp/out" ] && passes=$((passes+1)) || { echo "FAIL goal-true $s: a non-empty plan"; fails=$((fails+1)); }; }
  check "goal-static-true $s" 0 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-static-true.pddl" &&
    contains "goal-static-true $s" "$tmp/out" "(make-q o1)"
  check "goal-unreachable $s" 3 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-unreachable.pddl"
  check "goal-contradictory $s" 3 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-contradictory.pddl"
  check "goal-static-false $s" 3 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-static-false.pddl" &&
    contains "goal-static-false $s" "$tmp/err" "is false, and no action can change it"
  check "goal-unknown-object $s" 2 "$bin" plan -q $s "$edge/domain.pddl" "$edge/goal-unknown-object.pddl" &&
    contains "goal-unknown-object $s" "$tmp/err" "goal-unknown-object.pddl:2:"
  check "goal-unknown-atomese $s" 3 "$bin" plan -q $s "$src/domains/manipulation.scm" "$src/tests/data/unknown-goal.scm" &&
    contains "goal-unknown-atomese $s" "$tmp/err" "which no fact or action mentions"
done

# ---- What the fuzz targets found (fuzz/, bench/README.md "Fuzzing"), each kept in tests/data/fuzz.
fz="$src/tests/data/fuzz"
check fuzz-pddl-bracket 2 "$bin" plan -q "$fz/pddl-stray-bracket-domain.pddl" "$fz/pddl-stray-bracket-problem.pddl" &&
  contains fuzz-pddl-bracket "$tmp/err" "pddl-stray-bracket-domain.pddl:2:11: unexpected ']' with no matching opening bracket"
check fuzz-plan-bracket 2 "$bin" validate "$src/domains/manipulation.scm" "$src/examples/paper-assembly/problem.scm" \
  "$fz/plan-stray-bracket.plan" && contains fuzz-plan-bracket "$tmp/err" "plan-stray-bracket.plan:2:38:"
# (The English finds need the English component; a build without it says so.)
"$bin" parse "x" >"$tmp/probe" 2>&1
if grep -q "component, which is not available" "$tmp/probe"; then have_components=0; else have_components=1; fi
if [ "$have_components" = 1 ]; then
check fuzz-english-nul 1 "$bin" parse - <"$fz/english-nul-bytes.txt" && contains fuzz-english-nul "$tmp/out" "control character"
"$bin" parse - <"$fz/english-and-in-name.txt" >"$tmp/out" 2>&1
if grep -q "andSnapRing\|andBearing\|andRecirc" "$tmp/out"; then echo "FAIL fuzz-english-and: a name made of 'and'"; fails=$((fails+1)); else passes=$((passes+1)); fi
"$bin" parse - <"$fz/english-name-out-of-order.txt" >"$tmp/out" 2>&1
if grep -qi "Sesnapring1" "$tmp/out"; then echo "FAIL fuzz-english-order: a name out of the written order"; fails=$((fails+1)); else passes=$((passes+1)); fi
"$bin" parse - <"$fz/english-list-in-rest.txt" >"$tmp/out" 2>&1
if grep -q "Geaacerar\|Nutar" "$tmp/out"; then echo "FAIL fuzz-english-list-rest: a name made across a list"; fails=$((fails+1)); else passes=$((passes+1)); fi
fi
printf ']\n' >"$tmp/bracket.scm"
check fuzz-atomese-bracket 2 "$bin" run "$tmp/bracket.scm" && contains fuzz-atomese-bracket "$tmp/err" "bracket.scm:1:1: unexpected ']'"

# ---- The defects of ../shared/regressions/inputs (README there).
reg="$shared/regressions/inputs"
[ "$have_components" = 0 ] && { skip "$reg (it needs every component; this build lacks one)"; reg=/nonexistent; }
if [ ! -d "$reg" ]; then
  skip "$reg is absent (../shared beside the project)"
else
  cd "$reg" || exit 1
  dom="$src/domains/manipulation.scm"
  # D1: a goal no state can reach is unsolvable, not an empty plan.
  for s in "${searches[@]}"; do
    # shellcheck disable=SC2086
    check "D1 $s" 3 "$bin" plan -q $s "$dom" unreachable-goal.scm
    # shellcheck disable=SC2086
    check "D1-pddl $s" 3 "$bin" plan -q $s unreachable-goal-domain.pddl unreachable-goal-problem.pddl
    # shellcheck disable=SC2086
    check "D2 $s" 3 "$bin" plan -q $s false-equal-goal-domain.pddl false-equal-goal-problem.pddl
  done
  # D3: the paper's search on a PDDL task.
  check D3 0 "$bin" plan -q --search paper "$src/tests/data/benchmarks/ipc2000-blocks/domain.pddl" \
    "$src/tests/data/benchmarks/ipc2000-blocks/track1/probBLOCKS-4-0.pddl" --plan-file "$tmp/d3.plan"
  [ "$(wc -l <"$tmp/d3.plan")" -eq 6 ] && passes=$((passes+1)) || { echo "FAIL D3: not 6 steps"; fails=$((fails+1)); }
  check D3-valid 0 "$bin" validate "$src/tests/data/benchmarks/ipc2000-blocks/domain.pddl" \
    "$src/tests/data/benchmarks/ipc2000-blocks/track1/probBLOCKS-4-0.pddl" "$tmp/d3.plan"
  # D4: definition cycles.
  check D4-cycle 2 "$bin" run atomese-define-cycle.scm && contains D4-cycle "$tmp/err" "atomese-define-cycle.scm:2:1: definition cycle"
  check D4-self 2 "$bin" run atomese-define-self-predicate.scm && contains D4-self "$tmp/err" "define-self-predicate.scm:1:1: definition cycle"
  check D4-goal 2 "$bin" plan "$dom" goal-defined-cycle.scm && contains D4-goal "$tmp/err" "goal-defined-cycle.scm:4:1: definition cycle"
  # D5: deep inputs end at a bounded depth.
  check D5-comments 2 "$bin" run atomese-datum-comment-deep.scm && contains D5-comments "$tmp/err" "datum-comment-deep.scm:1:1:"
  check D5-body 2 "$bin" run atomese-recursion-deep-body.scm && contains D5-body "$tmp/err" "nested deeper than 1000 levels"
  printf '(define (f x) (f x))\n(f 1)\n' >"$tmp/loop.scm"
  check D5-recursion 2 "$bin" run "$tmp/loop.scm" && contains D5-recursion "$tmp/err" "nested deeper than"
  # D6: (lambda).
  check D6 2 "$bin" run atomese-lambda-empty.scm && contains D6 "$tmp/err" "atomese-lambda-empty.scm:1:1:"
  # D16: NaN truth values.
  check D16 2 "$bin" run atomese-stv-nan.scm && contains D16 "$tmp/err" "atomese-stv-nan.scm:1:"
  check D16-general 2 "$bin" run atomese-stv-nan-general.scm
  printf '(ConceptNode "a" (stv 0.5 +nan.0))\n' >"$tmp/nan.scm"
  check D16-scheme-nan 2 "$bin" run "$tmp/nan.scm"
  # D7: a 32,768-character word is refused before Link Grammar sees it.
  check D7 1 "$bin" parse "$(cat english-long-word.txt)" && contains D7 "$tmp/out" "I did not understand it: the sentence is longer than 2000 bytes"
  check D7-word 1 "$bin" parse "Put $(printf "B%.0s" $(seq 1 200)) on the table." && contains D7-word "$tmp/out" "a word is longer than 100 bytes"
  # D8: names in UTF-8 stay whole; invalid UTF-8 is refused, and --json stays valid.
  check D8 0 "$bin" parse "Müller is on the workbench." && contains D8 "$tmp/out" '(ConceptNode "Müller") (ConceptNode "workbench")'
  check D8-json 0 "$bin" parse --json - <english-utf8-name.txt && contains D8-json "$tmp/out" '"Café"'
  printf 'A is on \xff.\n' >"$tmp/bad-utf8.txt"
  check D8-invalid 1 "$bin" parse --json - <"$tmp/bad-utf8.txt" && contains D8-invalid "$tmp/out" "not valid UTF-8"
  # D9: twelve "and"s: each part parsed once, within seconds.
  check D9 1 "$bin" parse "$(cat english-and-blowup.txt)" && contains D9 "$tmp/out" "I did not understand"
  # D10: images too small for the detector, or too large to decode, are refused from their header.
  scene="$src/examples/paper-assembly/scene.scm"
  check D10-1x1 2 "$bin" perceive perceive-1x1.png --scene "$scene" && contains D10-1x1 "$tmp/err" "image too small (1x1"
  printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x00\x00\x00' >"$tmp/big.png"
  check D10-big 2 "$bin" perceive "$tmp/big.png" --scene "$scene" && contains D10-big "$tmp/err" "image too large (20000x20000"
  check D10-camera 0 "$bin" perceive camera.png --scene "$scene" && contains D10-camera "$tmp/out" "I see"
  # D11, D12: scene fields are checked and named.
  check D12 2 "$bin" perceive camera.png --scene perceive-scene-cube-size-0.scm && contains D12 "$tmp/err" "cube-size needs a positive number"
  for f in render-scene-size--1x480.scm render-scene-size-40000x40000.scm render-scene-size-50000x50000.scm; do
    check "D11 $f" 2 "$bin" render render-state.scm -o "$tmp/x.png" --camera "$f" && contains "D11 $f" "$tmp/err" "image-size needs"
  done
  check D11-tag 2 "$bin" render render-state.scm -o "$tmp/x.png" --camera render-scene-tag-100000.scm &&
    contains D11-tag "$tmp/err" "tag needs a tag id from 0 to 586"
  # D14: limits hold in every phase (with ample slack: these test that a limit ends the call, not speed),
  # and values that are not limits are refused.
  blocks="$src/tests/data/benchmarks/ipc2000-blocks"
  within() {  # within NAME SECONDS EXPECTED_EXIT CMD...: the call ends by itself well within SECONDS
    local name=$1 secs=$2 want=$3; shift 3
    local t0 t1; t0=$(date +%s%N)
    check "$name" "$want" "$@" || return 1
    t1=$(date +%s%N)
    if [ $(((t1 - t0) / 1000000)) -gt $((secs * 1000)) ]; then
      echo "FAIL $name: took $(((t1 - t0) / 1000000)) ms, over ${secs} s"; fails=$((fails+1)); return 1
    fi
    passes=$((passes+1))
  }
  within D14-perimeter 8 4 "$bin" plan -q "$blocks/domain.pddl" "$blocks/track2/probblocks-50-0.pddl" --search bfs --time-limit 1
  # The landmarks of ehc's goal agenda count against the limit too (satellite p36 with
  # --alias fast --time-limit 30 must end by 35 s); the IPC file is in ../shared only.
  sat="$shared/benchmarks/ipc/satellite"
  if [ -e "$sat/p36-HC-pfile16.pddl" ]; then
    within D18-landmarks 6 4 "$bin" plan -q "$sat/domain.pddl" "$sat/p36-HC-pfile16.pddl" --alias fast --time-limit 2
  fi
  within D14-grounding 8 4 "$bin" plan -q grounding-blowup-domain.pddl grounding-blowup-problem.pddl --time-limit 1 --memory-limit 100 &&
    contains D14-grounding "$tmp/err" "ended the grounding"
  awk 'BEGIN { printf "(define (problem big) (:domain t) (:objects"; for (i = 0; i < 20000; i++) printf " o%d", i;
               printf ") (:init"; for (i = 0; i < 20000; i++) printf " (p o%d)", i; print ") (:goal (q o1)))" }' >"$tmp/many.pddl"
  # 20,000 interchangeable objects: symmetry detection and a state of 20,000 successors within the limit.
  within D14-many-objects 8 4 "$bin" plan -q many-objects-domain.pddl "$tmp/many.pddl" --time-limit 1 --search bfs
  # The lifted engine's state store grows in chunks: what it holds stays within 10 % of the memory limit.
  check D14-lifted-memory 4 "$bin" plan "$blocks/domain.pddl" "$blocks/track2/probblocks-50-0.pddl" --search bfs \
    --engine lifted --memory-limit 100 &&
    { peak=$(sed -n 's/.*peak \([0-9]*\) KB.*/\1/p' "$tmp/err" | head -1)
      slack=110; [ -n "${ASAN_OPTIONS:-}" ] && slack=150  # a sanitizer's shadow memory is in the resident set
      [ -n "$peak" ] && [ "$peak" -le $((slack * 1024)) ] && passes=$((passes+1)) ||
        { echo "FAIL D14-lifted-memory: peak '$peak' KB over 110 MB"; fails=$((fails+1)); }; }
  for bad in nan 1e30 -1 inf 0; do
    check "D14-time-limit $bad" 2 "$bin" plan -q "$blocks/domain.pddl" "$blocks/track1/probBLOCKS-4-0.pddl" --time-limit "$bad"
  done
  for bad in nan 1e30 -1 0; do
    check "D14-memory-limit $bad" 2 "$bin" plan -q "$blocks/domain.pddl" "$blocks/track1/probBLOCKS-4-0.pddl" --memory-limit "$bad"
  done
  check D14-fault-rate 2 "$bin" demo --out "$tmp/demo" --fault-rate nan
  # D15: SIGINT and SIGTERM stop the search; the best plan is printed and written, exit 4.
  for sig in INT TERM; do
    "$bin" plan "$blocks/domain.pddl" "$blocks/track2/probblocks-50-0.pddl" --alias anytime --time-limit 60 \
      --plan-file "$tmp/d15.plan" >"$tmp/d15.out" 2>"$tmp/d15.err" &
    pid=$!
    # The first plan comes in well under a second; a loaded machine under the sanitizers may take much longer.
    for _ in $(seq 1 500); do grep -q "a plan of" "$tmp/d15.err" && break; sleep 0.1; done
    kill -s "$sig" "$pid"; wait "$pid"; rc=$?
    if [ "$rc" -eq 4 ] && [ -s "$tmp/d15.plan" ] && cmp -s "$tmp/d15.out" "$tmp/d15.plan"; then passes=$((passes+1)); else
      echo "FAIL D15 SIG$sig: exit $rc, plan file $(wc -l <"$tmp/d15.plan" 2>/dev/null) lines"; fails=$((fails+1)); fi
    check "D15 SIG$sig valid" 0 "$bin" validate "$blocks/domain.pddl" "$blocks/track2/probblocks-50-0.pddl" "$tmp/d15.plan"
    contains "D15 SIG$sig" "$tmp/d15.err" "interrupted: the best plan found so far"
    rm -f "$tmp/d15.plan"
  done
  # D13: the shell's load gets the checks sentences get; a goal it cannot hold is refused, not dropped.
  check D13 0 "$bin" shell "$dom" <shell-load-contradiction.in &&
    contains D13 "$tmp/out" "Cannot load shell-load-contradiction.scm: it contradicts itself" &&
    contains D13 "$tmp/out" "The robot is holding nothing."
  printf '(Evaluation (Predicate "clear") (Concept "A"))\n(DefineLink (DefinedPredicate "goal") (And (Evaluation (Predicate "on") (List (Variable "$x") (Concept "Bin")))))\n' >"$tmp/vargoal.scm"
  printf 'load %s\ngoal\n' "$tmp/vargoal.scm" >"$tmp/vargoal.in"
  check D13-goal 0 "$bin" shell "$dom" <"$tmp/vargoal.in" && contains D13-goal "$tmp/out" "which is not an operator's fact" &&
    contains D13-goal "$tmp/out" "No goal yet."
  printf 'load shell-load-define-cycle.scm\n' >"$tmp/cycle.in"
  check D13-cycle 0 "$bin" shell "$dom" <"$tmp/cycle.in" && contains D13-cycle "$tmp/out" "definition cycle"
  # Lists of any length, and names in any case; no name the operator did not write.
  check list-5 0 "$bin" parse "Base, Gear, Cap, Spacer and Nut are objects." &&
    { contains list-5 "$tmp/out" '(InheritanceLink (ConceptNode "Base") (ConceptNode "object"))';
      contains list-5 "$tmp/out" '(InheritanceLink (ConceptNode "Nut") (ConceptNode "object"))';
      ! grep -q "base-gear" "$tmp/out" && passes=$((passes+1)) || { echo "FAIL list-5: a merged name"; fails=$((fails+1)); }; }
  check list-oxford 0 "$bin" parse "A, B, and C are clear." && contains list-oxford "$tmp/out" '(PredicateNode "clear") (ConceptNode "C")'
  check lower-case 0 "$bin" parse "shaft is on base." &&
    contains lower-case "$tmp/out" '(ListLink (ConceptNode "shaft") (ConceptNode "base"))'
  check lower-case-command 0 "$bin" parse "put shaft on base."
  # D17: a duplicate PDDL action names file:line:column.
  check D17 2 "$bin" plan pddl-dup-action-domain.pddl pddl-dup-action-problem.pddl &&
    contains D17 "$tmp/err" "pddl-dup-action-domain.pddl:1:165: action a is already defined"

  # ---- The second attack (attack-2/, rows D18-D38 of the README there).
  a2="$reg/attack-2"
  # D23: the paper's search steps as every other search does (deletes before adds, conditions read before the step).
  cd "$a2/06-paper-search-false-unsolvable" || exit 1
  check D23-adddel 0 "$bin" plan -q --search paper domain.pddl problem.pddl && contains D23-adddel "$tmp/out" "(move o o)"
  for p in problem-r problem-q-not-r; do
    "$bin" plan -q seqwhen-domain.pddl "$p.pddl" >"$tmp/bfs.plan" 2>/dev/null
    check "D23-$p" 0 "$bin" plan -q --search paper seqwhen-domain.pddl "$p.pddl" &&
      { cmp -s "$tmp/out" "$tmp/bfs.plan" && passes=$((passes+1)) || { echo "FAIL D23-$p: not bfs's plan"; fails=$((fails+1)); }; }
  done
  # D32: each quantifier's variable is its own.
  cd "$a2/15-exists-forall-variable-capture" || exit 1
  for s in "${searches[@]}"; do
    # shellcheck disable=SC2086
    check "D32 $s" 0 "$bin" plan -q $s domain.pddl problem.pddl && contains "D32 $s" "$tmp/out" "(drop l1)"
  done
  check D32-validate 0 "$bin" validate domain.pddl problem.pddl drop.plan
  check D32-when-not 0 "$bin" plan -q domain2.pddl problem2.pddl && { [ "$(wc -l <"$tmp/out")" -eq 2 ] && passes=$((passes+1)) || { echo "FAIL D32-when-not: not 2 steps"; fails=$((fails+1)); }; }
  # D25: the lifted engine's limits hold inside one state's expansion (24 M groundings); D26: and while
  # PDDL's quantifiers expand or a forall effect over 20,000 objects grounds. Slack for loaded machines.
  cd "$a2/08-lifted-engine-limits-ignored" || exit 1
  within D25-memory 8 4 "$bin" plan -q domain.pddl problem.pddl --engine lifted --time-limit 1 --memory-limit 100
  within D25-time 8 4 "$bin" plan -q domain.pddl problem.pddl --engine lifted --time-limit 1 --memory-limit 100000 &&
    contains D25-time "$tmp/err" "time limit"
  cd "$a2/09-pddl-translation-limits" || exit 1
  within D26-deep-forall 6 4 "$bin" plan -q deep-forall-500-domain.pddl deep-forall-500-problem.pddl --time-limit 0.5 &&
    contains D26-deep-forall "$tmp/err" "the time limit ended the expansion of the quantifiers"
  /usr/bin/python3 -c 'print("(define (problem bp) (:domain be20000) (:objects %s - t) (:init %s) (:goal (q o5)))" % (" ".join("o%d" % i for i in range(20000)), " ".join("(p o%d)" % i for i in range(20000))))' >"$tmp/big-forall-problem.pddl"
  within D26-big-forall 6 4 "$bin" plan -q big-forall-eff-20000-domain.pddl "$tmp/big-forall-problem.pddl" --time-limit 0.5
  # D35: an alias runs a search that can on a valid task its heuristic cannot serve; a search named
  # outright says it cannot (exit 7), never "bad input".
  cd "$a2/18-aliases-refuse-valid-adl/t05012" || exit 1
  for a in fast optimal anytime; do
    check "D35 $a" 0 "$bin" plan --alias "$a" --plan-file "$tmp/d35.plan" domain.pddl problem.pddl &&
      contains "D35 $a" "$tmp/err" "cannot run this task" &&
      check "D35 $a valid" 0 "$bin" validate domain.pddl problem.pddl "$tmp/d35.plan"
  done
  for s in "gbfs(hff())" "astar(hmax())" "astar(lmcut())"; do
    check "D35 $s" 7 "$bin" plan -q --search "$s" domain.pddl problem.pddl && contains "D35 $s" "$tmp/err" "use blind()"
  done
  # D36: a quantifier over an undeclared type is refused at the type's word.
  cd "$a2/19-pddl-undefined-type-accepted" || exit 1
  check D36-pre 2 "$bin" plan -q pre-undef-type-domain.pddl pre-undef-type-problem.pddl &&
    contains D36-pre "$tmp/err" "pre-undef-type-domain.pddl:2:62: unknown type nosuchtype"
  check D36-eff 2 "$bin" plan -q eff-forall-undef-type-domain.pddl eff-forall-undef-type-problem.pddl &&
    contains D36-eff "$tmp/err" "unknown type nope"
  # D37: the shell's load gets the checks a sentence gets.
  cd "$a2/20-load-accepts-on-itself" || exit 1
  printf 'load self-on.scm\nshow\n' >"$tmp/d37.in"
  check D37 0 "$bin" shell "$dom" <"$tmp/d37.in" && contains D37 "$tmp/out" "A cannot be on itself. Nothing changed." &&
    lacks D37 "$tmp/out" '(ConceptNode "A")'
  # D24: a remembered plan answers only a request whose promise it keeps.
  cd "$a2/07-kb-memory-ignores-optimality" || exit 1
  kb="sqlite://$tmp/d24.db"
  check D24-bfs 0 "$bin" plan -q --search bfs --kb "$kb" domain.pddl problem.pddl && contains D24-bfs "$tmp/out" "(fly home away)"
  check D24-optimal 0 "$bin" plan --alias optimal --kb "$kb" domain.pddl problem.pddl &&
    contains D24-optimal "$tmp/out" "; cost = 2" && contains D24-optimal "$tmp/err" "the remembered plan promises the fewest steps"
  check D24-optimal-recalled 0 "$bin" plan --alias optimal --kb "$kb" domain.pddl problem.pddl &&
    contains D24-optimal-recalled "$tmp/out" "; cost = 2" && contains D24-optimal-recalled "$tmp/err" "from memory"
  check D24-fast-recalls 0 "$bin" plan --alias fast --kb "$kb" domain.pddl problem.pddl &&
    contains D24-fast-recalls "$tmp/err" "from memory"
  check D24-bfs-shortest 0 "$bin" plan -q --search bfs --kb "$kb" domain.pddl problem.pddl &&
    contains D24-bfs-shortest "$tmp/out" "(fly home away)"
  # D31: a remembered step's malformed argument is bad content, read within bounds.
  /usr/bin/python3 - "$tmp/d24.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
db.execute("""UPDATE lesson_plans SET plan='[{"action": "pickup", "args": [["ConceptNode"]]}]'""")
db.commit()
PY
  check D31 2 "$bin" lessons --kb "$kb" && contains D31 "$tmp/err" "bad content"
  # D27: a belief_version that is not a count is bad content (exit 2), for every kind of bad text.
  printf 'A is an object.\n' | "$bin" shell --kb "sqlite://$tmp/d27.db" >/dev/null 2>&1
  for v in abc "" 99999999999999999999999 -5; do
    /usr/bin/python3 -c 'import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.execute("UPDATE atomplan_meta SET value = ? WHERE key = '"'"'belief_version'"'"'", (sys.argv[2],)); db.commit()' "$tmp/d27.db" "$v"
    printf 'show\n' >"$tmp/d27.in"
    check "D27 '$v'" 2 "$bin" shell --kb "sqlite://$tmp/d27.db" <"$tmp/d27.in" && contains "D27 '$v'" "$tmp/err" "is not a count; nothing was read"
  done
fi

finish
