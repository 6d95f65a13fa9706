#!/usr/bin/env bash
# End-to-end tests of the atomplan binary: usage: cli_test.sh ATOMPLAN SOURCE_DIR SHARED_DIR
set -u
bin=$1; src=$2; shared=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME EXPECTED_EXIT CMD... ; stdout in $tmp/out, stderr in $tmp/err
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  stderr: /' "$tmp/err" | head -5; fails=$((fails+1)); return 1
  fi
  passes=$((passes+1)); return 0
}
contains() {  # contains NAME FILE TEXT
  if ! grep -qF -- "$3" "$2"; then echo "FAIL $1: '$3' not in output"; sed 's/^/  /' "$2" | head -10; fails=$((fails+1)); else passes=$((passes+1)); fi
}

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

check corpus-getlink 0 "$bin" run "$shared/opencog-corpus/ex-atomspace__bindlink.scm"

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
