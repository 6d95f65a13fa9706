#!/usr/bin/env bash
# End-to-end tests of the atomplan binary: usage: cli_test.sh ATOMPLAN SOURCE_DIR SHARED_DIR
set -u
bin=$1; src=$2; shared=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/check.sh"

check help 0 "$bin" --help && contains help "$tmp/out" "run"
check run-help 0 "$bin" run --help && contains run-help "$tmp/out" "cog-execute"
check no-subcommand 2 "$bin"

check example 0 "$bin" run "$src/examples/facts-and-queries.scm"
contains example "$tmp/out" '(ConceptNode "SnapRing1")'

printf '(Concept "a")\n(Concpet "b")\n' >"$tmp/bad.scm"
check bad-type 2 "$bin" run "$tmp/bad.scm"
contains bad-type "$tmp/err" "bad.scm:2:2"
contains bad-type "$tmp/err" "did you mean 'ConceptNode'"

printf '(List (Concept "a")' >"$tmp/open.scm"
check unclosed 2 "$bin" run "$tmp/open.scm"
contains unclosed "$tmp/err" "open.scm:1:1"

check missing-file 2 "$bin" run "$tmp/nope.scm"

# Two files load into one space, in order; results are separated by a blank line.
printf '(Inheritance (Concept "Ben") (Concept "human"))\n' >"$tmp/a.scm"
printf '(cog-execute! (Get (Inheritance (Variable "$x") (Concept "human"))))\n(cog-execute! (Get (Inheritance (Variable "$x") (Concept "cat"))))\n' >"$tmp/b.scm"
check two-files 0 "$bin" run "$tmp/a.scm" "$tmp/b.scm"
printf '(SetLink\n  (ConceptNode "Ben"))\n\n(SetLink)\n' >"$tmp/want"
if diff -u "$tmp/want" "$tmp/out"; then passes=$((passes+1)); else echo "FAIL two-files output"; fails=$((fails+1)); fi

if [ -e "$shared/opencog-corpus/ex-atomspace__bindlink.scm" ]; then
  check corpus-getlink 0 "$bin" run "$shared/opencog-corpus/ex-atomspace__bindlink.scm"
else
  skip "corpus-getlink ($shared/opencog-corpus is absent: ../shared beside the project)"
fi

# Planning.
dom="$src/domains/manipulation.scm"
paper="$src/examples/paper-assembly/problem.scm"
check plan-help 0 "$bin" plan --help && contains plan-help "$tmp/out" "--search"
check plan-paper-task 0 "$bin" plan "$dom" "$paper" --plan-file "$tmp/plan.txt"
contains plan-paper-task "$tmp/out" '(unstack (ConceptNode "SnapRing1") (ConceptNode "SnapRing2"))'
[ "$(wc -l <"$tmp/out")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL plan length"; fails=$((fails+1)); }
cmp -s "$tmp/out" "$tmp/plan.txt" && passes=$((passes+1)) || { echo "FAIL plan-file differs"; fails=$((fails+1)); }
# Why each step is there, from the plan's causal links, in another domain; the plan file keeps the plan alone.
bw="$src/tests/data/benchmarks/ipc2000-blocks"
check plan-explain 0 "$bin" plan "$bw/domain.pddl" "$bw/track1/probBLOCKS-4-0.pddl" --explain -q --plan-file "$tmp/bw.plan"
contains plan-explain "$tmp/out" "; why 1, (pick-up b): It makes (holding b) true, which step 2, (stack b a), needs; step 2 makes (on b a) true, which the goal needs."
[ "$(grep -c '^; why' "$tmp/out")" -eq "$(wc -l <"$tmp/bw.plan")" ] && ! grep -q why "$tmp/bw.plan" && passes=$((passes+1)) || { echo "FAIL plan-explain: a why per step, none in the plan file"; fails=$((fails+1)); }
check plan-explain-json 0 "$bin" plan "$bw/domain.pddl" "$bw/track1/probBLOCKS-4-0.pddl" --explain -q --json
contains plan-explain-json "$tmp/out" '{"action":"stack","args":["b","a"],"why":"It makes (on b a) true, which the goal needs."}'
# The statistics, read from --json (the human line on stderr is for people).
json_number() { grep -o "\"$1\":[0-9]*" "$tmp/out" | head -1 | cut -d: -f2; }
# The default perimeter grows as needed: fewer expansions than plain breadth-first search's 4,039.
check plan-paper-json 0 "$bin" plan "$dom" "$paper" --json -q
expanded=$(json_number expanded)
[ -n "$expanded" ] && [ "$expanded" -lt 4039 ] && passes=$((passes+1)) || { echo "FAIL plan-paper-task expanded '$expanded'"; fails=$((fails+1)); }
[ "$(json_number perimeter)" -gt 0 ] 2>/dev/null && passes=$((passes+1)) || { echo "FAIL plan-paper-json perimeter"; fails=$((fails+1)); }
contains plan-paper-json "$tmp/out" '"engine":"grounded"'
contains plan-paper-json "$tmp/out" '"length":10'
# The operators the grounding dropped: the paper task's 10 stacks of an object on itself (h^2), no dead ends.
contains plan-paper-json "$tmp/out" '"dropped_operators":{"dead_ends":0,"never_applicable":10}'
check plan-paper-stats 0 "$bin" plan "$dom" "$paper"
contains plan-paper-stats "$tmp/err" "100 operators (dropped: 10 never applicable, 0 leading to dead ends)"
# A perimeter of a fixed depth: the goal regressed twice, 9 partial states once mutex pairs are left out.
check plan-perimeter-2 0 "$bin" plan "$dom" "$paper" --perimeter 2
[ "$(wc -l <"$tmp/out")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL plan-perimeter-2 length"; fails=$((fails+1)); }
check plan-perimeter-2-json 0 "$bin" plan "$dom" "$paper" --perimeter 2 --json -q
[ "$(json_number perimeter)" = 2 ] && [ "$(json_number perimeter_states)" = 9 ] && [ "$(json_number expanded)" = 1407 ] &&
  passes=$((passes+1)) || { echo "FAIL plan-perimeter-2: $(cat "$tmp/out")"; fails=$((fails+1)); }
check plan-perimeter-auto 0 "$bin" plan "$dom" "$paper" --perimeter auto -q
check plan-perimeter-word 2 "$bin" plan "$dom" "$paper" --perimeter deep
# The plain breadth-first search (no perimeter): the same 10 steps, the 4,039 expansions of the bench tables.
check plan-no-perimeter 0 "$bin" plan "$dom" "$paper" --perimeter 0
[ "$(wc -l <"$tmp/out")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL plan-no-perimeter length"; fails=$((fails+1)); }
check plan-no-perimeter-json 0 "$bin" plan "$dom" "$paper" --perimeter 0 --json -q
[ "$(json_number expanded)" = 4039 ] && passes=$((passes+1)) || { echo "FAIL plan-no-perimeter expanded"; fails=$((fails+1)); }
check plan-bad-perimeter 2 "$bin" plan "$dom" "$paper" --perimeter 99
contains plan-bad-perimeter "$tmp/err" "--perimeter"
check validate-own-plan 0 "$bin" validate "$dom" "$paper" "$tmp/plan.txt"
contains validate-own-plan "$tmp/out" "reaches the goal in 10 steps"
head -n 3 "$tmp/plan.txt" >"$tmp/short.txt"
check validate-short 5 "$bin" validate "$dom" "$paper" "$tmp/short.txt"
contains validate-short "$tmp/err" "goal does not hold"

check plan-json 0 "$bin" plan "$dom" "$paper" --json -q
contains plan-json "$tmp/out" '"solved":true'
contains plan-json "$tmp/out" '"length":10'
contains plan-json "$tmp/out" '{"action":"unstack","args":["SnapRing1","SnapRing2"]}'

check plan-unsolvable 3 "$bin" plan "$dom" "$src/tests/data/impossible-cycle.scm"
contains plan-unsolvable "$tmp/err" "search space is exhausted"
check plan-unknown-goal 3 "$bin" plan "$dom" "$src/tests/data/unknown-goal.scm"
contains plan-unknown-goal "$tmp/err" 'the goal names (ConceptNode "Ghost")'
check plan-contradiction 2 "$bin" plan "$dom" "$src/tests/data/contradictions.scm"
contains plan-contradiction "$tmp/err" "contradictory"
check plan-limit 4 "$bin" plan "$dom" "$paper" --max-expansions 10
contains plan-limit "$tmp/err" "expansion limit"
check plan-paper-limit 4 "$bin" plan "$dom" "$paper" --search paper --time-limit 0.2 -q
check plan-bad-search 2 "$bin" plan "$dom" "$paper" --search dfs
check plan-bad-domain 2 "$bin" plan "$tmp/bad.scm" "$paper"
contains plan-bad-domain "$tmp/err" "bad.scm:2:2"
# Both engines run the same breadth-first search: the same plan.
check plan-lifted 0 "$bin" plan "$dom" "$paper" --engine lifted -q
mv "$tmp/out" "$tmp/lifted.txt"
check plan-grounded 0 "$bin" plan "$dom" "$paper" --engine grounded --no-symmetry -q
cmp -s "$tmp/out" "$tmp/lifted.txt" && passes=$((passes+1)) || { echo "FAIL lifted and grounded plans differ"; fails=$((fails+1)); }
check plan-grounded-choice 2 "$bin" plan "$src/tests/data/choice-domain.scm" "$src/tests/data/lights-problem.scm" --engine grounded
contains plan-grounded-choice "$tmp/err" "ChoiceLink"
check plan-auto-choice 0 "$bin" plan "$src/tests/data/choice-domain.scm" "$src/tests/data/lights-problem.scm"
contains plan-auto-choice "$tmp/err" "using the lifted engine"
# PDDL in, FF's plan format out.
bw="$src/tests/data/benchmarks/ipc2000-blocks"
check plan-pddl 0 "$bin" plan "$bw/domain.pddl" "$bw/track1/probBLOCKS-4-0.pddl" --plan-file "$tmp/bw.plan"
contains plan-pddl "$tmp/out" "(pick-up b)"
[ "$(wc -l <"$tmp/bw.plan")" -eq 6 ] && passes=$((passes+1)) || { echo "FAIL pddl plan length"; fails=$((fails+1)); }
check validate-pddl 0 "$bin" validate "$bw/domain.pddl" "$bw/track1/probBLOCKS-4-0.pddl" "$tmp/bw.plan"
check plan-pddl-unsupported 2 "$bin" plan "$src/tests/data/pddl/derived-domain.pddl" "$src/tests/data/pddl/tiny-problem.pddl"
contains plan-pddl-unsupported "$tmp/err" "derived-domain.pddl:2:26: unsupported requirement :derived-predicates"
# Heuristic search.
check plan-optimal 0 "$bin" plan "$dom" "$paper" --alias optimal -q
[ "$(wc -l <"$tmp/out")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL astar(lmcut()) length"; fails=$((fails+1)); }
check plan-fast 0 "$bin" plan "$dom" "$paper" --search "gbfs(hff())" --plan-file "$tmp/fast.plan" -q
check validate-fast 0 "$bin" validate "$dom" "$paper" "$tmp/fast.plan"
check plan-bad-heuristic 2 "$bin" plan "$dom" "$paper" --search "astar(hgoodluck())"
contains plan-bad-heuristic "$tmp/err" "unknown heuristic 'hgoodluck'"
# The registry's properties: A* with a heuristic that is not admissible would
# not give the shortest plans it promises; lmcount is gbfs's only.
check plan-astar-inadmissible 2 "$bin" plan "$dom" "$paper" --search "astar(hff())"
contains plan-astar-inadmissible "$tmp/err" "only with an admissible heuristic, and hff() is not one"
check plan-ehc-path-dependent 2 "$bin" plan "$dom" "$paper" --search "ehc(lmcount())"
contains plan-ehc-path-dependent "$tmp/err" "depends on the path"
check plan-bad-search-shape 2 "$bin" plan "$dom" "$paper" --search "astar(hmax("
contains plan-bad-search-shape "$tmp/err" "unknown search"
check plan-heuristic-lifted 0 "$bin" plan "$dom" "$paper" --search "gbfs(hff())" --engine lifted --json
contains plan-heuristic-lifted "$tmp/out" '"engine":"lifted"'
choice=("$src/tests/data/choice-domain.scm" "$src/tests/data/lights-problem.scm")
check plan-goalcount-ungroundable 0 "$bin" plan "${choice[@]}" --search "gbfs(goalcount())" --plan-file "$tmp/lights.plan"
check plan-goalcount-ungroundable-valid 0 "$bin" validate "${choice[@]}" "$tmp/lights.plan"
check plan-hff-ungroundable 7 "$bin" plan "${choice[@]}" --search "gbfs(hff())"
contains plan-hff-ungroundable "$tmp/err" "goalcount()"
check plan-help-registry 0 "$bin" plan --help
for word in "astar(H())" "ehc(H())" "anytime(H())" "lmcut()" "optimal = astar(lmcut())"; do contains plan-help-registry "$tmp/out" "$word"; done
check plan-ehc 0 "$bin" plan "$bw/domain.pddl" "$bw/track1/probBLOCKS-10-0.pddl" --alias fast --plan-file "$tmp/ehc.plan"
check validate-ehc 0 "$bin" validate "$bw/domain.pddl" "$bw/track1/probBLOCKS-10-0.pddl" "$tmp/ehc.plan"
check plan-anytime 0 "$bin" plan "$bw/domain.pddl" "$bw/track1/probBLOCKS-6-0.pddl" --alias anytime --time-limit 5
contains plan-anytime "$tmp/err" "a plan of"
check plan-bad-alias 2 "$bin" plan "$dom" "$paper" --alias slow
check plan-small-paper 0 "$bin" plan "$dom" "$src/tests/data/three-blocks.scm" --search paper

# PDDL out: the exported paper task plans to the same 10 steps.
check export-help 0 "$bin" export-pddl --help && contains export-help "$tmp/out" "outdir"
check export-paper 0 "$bin" export-pddl "$dom" "$paper" "$tmp/pddl"
contains export-paper "$tmp/pddl/domain.pddl" "(define (domain manipulation)"
contains export-paper "$tmp/pddl/problem.pddl" "(define (problem paper-assembly)"
check plan-exported 0 "$bin" plan "$tmp/pddl/domain.pddl" "$tmp/pddl/problem.pddl" -q
[ "$(wc -l <"$tmp/out")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL exported plan length"; fails=$((fails+1)); }
check export-choice 2 "$bin" export-pddl "$src/tests/data/choice-domain.scm" "$src/tests/data/lights-problem.scm" "$tmp/choice"
contains export-choice "$tmp/err" "ChoiceLink"

# The optional components (ATOMPLAN_WITH_LANGUAGE, ATOMPLAN_WITH_PERCEPTION): a build without one says so.
have() {  # have COMMAND...: the command runs, or says its component is not available (exit 2)
  "$bin" "$@" >"$tmp/probe" 2>&1
  if grep -q "component, which is not available" "$tmp/probe"; then return 1; fi
  return 0
}
have_language=1; have parse "x" || have_language=0
have_perception=1; have render /dev/null -o /dev/null || have_perception=0
if [ "$have_language" = 0 ]; then
  check parse-missing 2 "$bin" parse "SnapRing1 is on SnapRing2."
  contains parse-missing "$tmp/err" "needs the English component"
  check plan-english-missing 2 "$bin" plan "$dom" --facts "$src/examples/paper-assembly/facts.txt" --goal "x"
  skip "the English tests (this build has no English component)"
fi
if [ "$have_perception" = 0 ]; then
  check demo-missing 2 "$bin" demo
  contains demo-missing "$tmp/err" "needs the perception component"
  skip "the perception tests (this build has no perception component)"
fi

# English.
if [ "$have_language" = 1 ]; then
check parse-help 0 "$bin" parse --help && contains parse-help "$tmp/out" "--json"
check parse-fact 0 "$bin" parse "SnapRing1 is on SnapRing2."
contains parse-fact "$tmp/out" '(EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "SnapRing1") (ConceptNode "SnapRing2")))'
check parse-json 0 "$bin" parse --json "The workbench is a fixed-object. Where is SnapRing2?"
contains parse-json "$tmp/out" '"facts":[["is-a","workbench","fixed-object"]]'
contains parse-json "$tmp/out" '"kind":"question"'
check parse-unknown 1 "$bin" parse --json "SnapRing1 is on SnapRing2. Flurble the wug."
contains parse-unknown "$tmp/out" '"kind":"unknown"'
echo "Put Gear7 on Shaft2." | "$bin" parse - >"$tmp/out" 2>&1 && passes=$((passes+1)) || { echo "FAIL parse stdin"; fails=$((fails+1)); }
contains parse-stdin "$tmp/out" "goal: Put Gear7 on Shaft2."
ex="$src/examples/paper-assembly"
check plan-english 0 "$bin" plan "$dom" --facts "$ex/facts.txt" --goal "$ex/goal.txt" --plan-file "$tmp/en.plan"
[ "$(wc -l <"$tmp/en.plan")" -eq 10 ] && passes=$((passes+1)) || { echo "FAIL English plan length"; fails=$((fails+1)); }
check validate-english 0 "$bin" validate "$dom" "$paper" "$tmp/en.plan"
check plan-english-goal-text 0 "$bin" plan "$dom" --facts "$ex/facts.txt" --goal "Put SnapRing1 on the workbench." -q
[ "$(wc -l <"$tmp/out")" -eq 2 ] && passes=$((passes+1)) || { echo "FAIL English goal text"; fails=$((fails+1)); }
printf 'SnapRing1 is on SnapRing2.\nSnapRing1 is on the RedBin.\n' >"$tmp/bad-facts.txt"
check plan-english-contradiction 2 "$bin" plan "$dom" --facts "$tmp/bad-facts.txt" --goal "$ex/goal.txt"
contains plan-english-contradiction "$tmp/err" "sentence 2"
contains plan-english-contradiction "$tmp/err" "already on SnapRing2"
printf 'Flurble the wug.\n' >"$tmp/odd-facts.txt"
check plan-english-unknown 2 "$bin" plan "$dom" --facts "$tmp/odd-facts.txt" --goal "$ex/goal.txt"
contains plan-english-unknown "$tmp/err" "did not understand"
check plan-english-half 2 "$bin" plan "$dom" --facts "$ex/facts.txt"
cat >"$tmp/session.txt" <<'EOS'
Gear7 and Shaft2 are objects.
The workbench and the BlueCrate are fixed objects.
Shaft2 is in the BlueCrate.
Gear7 is on Shaft2.
Gear7 is on the workbench.
Where is Gear7?
Put Shaft2 on Gear7.
plan
undo
goal
save SESSION
quit
Gear7 is clear.
EOS
sed -i "s#SESSION#$tmp/saved.scm#" "$tmp/session.txt"
check shell-script 0 "$bin" shell "$dom" <"$tmp/session.txt"
contains shell-script "$tmp/out" "Noted: on(Gear7, Shaft2)."
contains shell-script "$tmp/out" "That contradicts what I know: Gear7 is already on Shaft2"
contains shell-script "$tmp/out" "Gear7 is on Shaft2."
contains shell-script "$tmp/out" '(stack (ConceptNode "Shaft2") (ConceptNode "Gear7"))'
contains shell-script "$tmp/out" '3. Take Shaft2 out of the blue crate.   (pickup (ConceptNode "Shaft2") (ConceptNode "BlueCrate"))'
contains shell-script "$tmp/out" "No goal yet."
contains shell-script "$tmp/saved.scm" '(ConceptNode "Gear7")'
if grep -q "Noted: clear" "$tmp/out"; then echo "FAIL shell went on after quit"; fails=$((fails+1)); else passes=$((passes+1)); fi
# The operator's conversation: a misspelt name offered and confirmed, a
# misspelt new name kept as new, a correction, a multi-sentence input taken
# whole or not at all, and its undo said in words.
printf '%s\n' "SnapRing1 and SnapRing2 are objects." "The workbench is a fixed-object." \
  "SnapRnig1 is on the workbench." "yes" "SnapRing2 is on SnapRing1." "No, SnapRing2 is on the workbench." \
  "Put SnapRing1 on SnapRing2. Then put SnapRing2 near SnapRing1." "goal" \
  "Put SnapRing2 on SnapRing1. The gripper is empty." "undo" "goal" \
  "SnapRimg1 is an object." "no" "show" >"$tmp/talk.txt"
check shell-conversation 0 "$bin" shell "$dom" <"$tmp/talk.txt"
contains shell-conversation "$tmp/out" "SnapRnig1 is new to me. Did you mean SnapRing1? (yes or no)"
contains shell-conversation "$tmp/out" "(SnapRing1) Noted: on(SnapRing1, workbench)."
contains shell-conversation "$tmp/out" "Corrected: on(SnapRing2, workbench) instead of on(SnapRing2, SnapRing1)."
contains shell-conversation "$tmp/out" "Sentence 2 of 2: I did not understand"
contains shell-conversation "$tmp/out" "'near' is not a relation I plan with"
contains shell-conversation "$tmp/out" "No goal yet."
contains shell-conversation "$tmp/out" "Undone: the goal on(SnapRing2, SnapRing1); hand-free()."
contains shell-conversation "$tmp/out" "(SnapRimg1 is a new object) Noted: is-a(SnapRimg1, object)."
lacks shell-conversation "$tmp/out" '(ConceptNode "SnapRnig1")'
# Why and why not: the plan's causal links, and what blocked a refusal.
{ cat "$ex/facts.txt"; echo "Why?"; echo "goal $(tr '\n' ' ' <"$ex/goal.txt")"; echo plan
  echo "Why did you unstack SnapRing1?"; echo "Why take RecirculatingBallSleeve out of the green bin?"
  echo "SnapRing1 is on SnapRing1."; echo "Why not?"; } >"$tmp/why.txt"
check shell-why 0 "$bin" shell "$dom" <"$tmp/why.txt"
contains shell-why "$tmp/out" "I have no plan to explain yet"
contains shell-why "$tmp/out" "Step 1, Take SnapRing1 off SnapRing2. To clear SnapRing2, which must go on BearingSleeve2."
contains shell-why "$tmp/out" "Step 5, Take RecirculatingBallSleeve out of the green bin. To put RecirculatingBallSleeve on BearingSleeve1, as the goal says."
contains shell-why "$tmp/out" "Because SnapRing1 cannot be on itself."
# A domain of other actions: its steps explained from the plan's causal links.
printf '%s\n' "Cube1, Cube2, Cube3 and Cube4 are objects." "The table is a fixed-object." "Cube1 is on Cube2." \
  "Cube2 is on the table." "Cube3 is on the table." "Cube4 is on the table." "Put Cube2 on Cube3." plan "Why?" \
  "Why did you move Cube2?" >"$tmp/why-move.txt"
check shell-why-other-domain 0 "$bin" shell "$src/tests/data/move-domain.scm" <"$tmp/why-move.txt"
contains shell-why-other-domain "$tmp/out" "Step 1, move(Cube1, Cube2, Cube4): It makes (clear Cube2) true, which step 2, (move Cube2 table Cube3), needs; step 2 makes (on Cube2 Cube3) true, which the goal needs."
contains shell-why-other-domain "$tmp/out" "Step 2, move(Cube2, table, Cube3): It makes (on Cube2 Cube3) true, which the goal needs."
# A goal in order: each part planned from where the one before ends, the
# steps numbered on; the move the first part needs is undone by the second.
printf '%s\n' "Cube1, Cube2 and Cube3 are objects." "The table is a fixed-object." \
  "Cube1 is on the table. Cube2 is on the table. Cube3 is on the table." \
  "Put Cube1 on Cube3. Then put Cube1 on Cube2. Then put Cube2 on Cube3." plan "Why did you stack Cube2?" >"$tmp/order.txt"
check shell-ordered 0 "$bin" shell "$dom" <"$tmp/order.txt"
contains shell-ordered "$tmp/out" "Goal, after what comes before it: on(Cube1, Cube2)."
contains shell-ordered "$tmp/out" "Part 1 of 3 of the goal: on(Cube1, Cube3)."
contains shell-ordered "$tmp/out" "2. Stack Cube1 on Cube3."
contains shell-ordered "$tmp/out" "Part 3 of 3 of the goal: on(Cube1, Cube2), on(Cube2, Cube3)."
contains shell-ordered "$tmp/out" "10. Stack Cube1 on Cube2."
lacks shell-ordered "$tmp/out" "No plan"
# Changing the goal, a new goal, clearing it, reset and undo in the shell.
printf '%s\n' "SnapRing1 and SnapRing2 are objects." "The workbench is a fixed-object." \
  "SnapRing1 is on the workbench." "SnapRing2 is on the workbench." "Put SnapRing1 on SnapRing2." \
  "Put SnapRing1 on the workbench." "goal Put SnapRing2 on SnapRing1." "goal Flurble the wug." "goal" \
  "goal clear" "goal" "Put SnapRing2 on SnapRing1." "plan" "reset" "show" "undo" "goal" >"$tmp/goals.txt"
check shell-goals 0 "$bin" shell "$dom" <"$tmp/goals.txt"
contains shell-goals "$tmp/out" "Goal changed: on(SnapRing1, workbench) instead of on(SnapRing1, SnapRing2)."
contains shell-goals "$tmp/out" "New goal: on(SnapRing2, SnapRing1)."
contains shell-goals "$tmp/out" "Not a new goal: I did not understand"
contains shell-goals "$tmp/out" "No goal now."
contains shell-goals "$tmp/out" '(stack (ConceptNode "SnapRing2") (ConceptNode "SnapRing1"))'
contains shell-goals "$tmp/out" "Everything forgotten: no facts, no goal."
lacks shell-goals-reset "$tmp/out" "InheritanceLink"  # the one show comes after reset
[ "$(tail -n 1 "$tmp/out")" = "on(SnapRing2, SnapRing1)" ] && passes=$((passes+1)) || { echo "FAIL shell-goals: undo after reset"; fails=$((fails+1)); }
printf 'load %s\nWhere is Gear7?\n' "$tmp/saved.scm" | "$bin" shell "$dom" >"$tmp/out" 2>&1
contains shell-load "$tmp/out" "Gear7 is on Shaft2."
# What save wrote is a problem file: it holds the closed world's facts too.
printf 'load %s\nPut Gear7 on the workbench.\nsave %s\n' "$tmp/saved.scm" "$tmp/saved2.scm" | "$bin" shell "$dom" >/dev/null 2>&1
check shell-saved-plans 0 "$bin" plan "$dom" "$tmp/saved2.scm"
contains shell-saved-plans "$tmp/out" '(unstack (ConceptNode "Gear7") (ConceptNode "Shaft2"))'
printf 'load %s\nShaft2 is on Gear7.\nshow\n' "$tmp/saved.scm" | "$bin" shell "$dom" >"$tmp/out" 2>&1
contains shell-load-keeps-told "$tmp/out" "contradicts"
lacks shell-load-not-clear "$tmp/out" '"clear"'
fi

# Perception, pictures and the whole loop.
if [ "$have_perception" = 1 ]; then
scene="$src/examples/paper-assembly/scene.scm"
check render-camera 0 "$bin" render "$paper" --camera "$scene" -o "$tmp/camera.png" --noise 4 --rotation 10 --seed 5
check perceive 0 "$bin" perceive "$tmp/camera.png" --scene "$scene"
contains perceive "$tmp/out" "I see SnapRing1 in RedBin, on top of 1 object I cannot see."
contains perceive "$tmp/out" "I do not see BearingSleeve2."
contains perceive "$tmp/out" '(EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "RecirculatingBallSleeve") (ConceptNode "GreenBin")))'
check perceive-not-png 2 "$bin" perceive "$scene" --scene "$scene"
contains perceive-not-png "$tmp/err" "as PNG"
check render-side 0 "$bin" render "$paper" -o "$tmp/side.png"
[ -s "$tmp/side.png" ] && passes=$((passes+1)) || { echo "FAIL side view not written"; fails=$((fails+1)); }
printf '(Evaluation (Predicate "on") (List (Concept "a") (Concept "b")))\n(Evaluation (Predicate "on") (List (Concept "b") (Concept "a")))\n' >"$tmp/cycle.scm"
check render-not-stacks 2 "$bin" render "$tmp/cycle.scm" -o "$tmp/x.png"
(cd "$src" && "$bin" demo --out "$tmp/demo" >"$tmp/out" 2>"$tmp/err"); rc=$?
[ "$rc" -eq 0 ] && passes=$((passes+1)) || { echo "FAIL demo exit $rc"; sed 's/^/  /' "$tmp/err" | head -5; fails=$((fails+1)); }
contains demo "$tmp/out" "robot: Where is SnapRing2?"
contains demo "$tmp/out" "operator: SnapRing1 is on SnapRing2."
contains demo "$tmp/out" "The goal was reached"
for f in camera.png storyboard.png report.md; do [ -s "$tmp/demo/$f" ] && passes=$((passes+1)) || { echo "FAIL demo did not write $f"; fails=$((fails+1)); }; done
contains demo-report "$tmp/demo/report.md" "![storyboard](storyboard.png)"
(cd "$src" && "$bin" demo --out "$tmp/demo-faults" --fault-rate 0.3 --seed 3 >"$tmp/out" 2>"$tmp/err"); rc=$?
[ "$rc" -eq 0 ] && passes=$((passes+1)) || { echo "FAIL demo with faults exit $rc"; fails=$((fails+1)); }
contains demo-faults "$tmp/out" "plan anew"
check demo-bad-rate 2 "$bin" demo --fault-rate 2
fi

# Action costs: the optimal alias finds a cheapest plan, and export-pddl writes
# the costs back (the exported task has the same optimum).
if [ -e "$shared/benchmarks/ipc/elevators-sat08-strips/p01.pddl" ]; then
  el="$shared/benchmarks/ipc/elevators-sat08-strips"
  check costs-optimal 0 "$bin" plan "$el/domain.pddl" "$el/p01.pddl" --alias optimal && contains costs-optimal "$tmp/out" "; cost = 52 (general cost)"
  check costs-fast 0 "$bin" plan "$el/domain.pddl" "$el/p01.pddl" --alias fast && contains costs-fast "$tmp/err" "counts steps, not costs"
  check costs-export 0 "$bin" export-pddl "$el/domain.pddl" "$el/p01.pddl" "$tmp/elevators"
  contains costs-export-domain "$tmp/elevators/domain.pddl" "(increase (total-cost) (travel-slow"
  check costs-reexported 0 "$bin" plan "$tmp/elevators/domain.pddl" "$tmp/elevators/problem.pddl" --alias optimal && contains costs-reexported "$tmp/out" "; cost = 52 (general cost)"
else
  skip "costs ($shared/benchmarks/ipc is absent: ../shared beside the project)"
fi

finish
