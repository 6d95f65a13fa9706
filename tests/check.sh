# Helpers of the end-to-end test scripts (sourced): $tmp must be set.
#   check NAME EXPECTED_EXIT CMD...   runs CMD (stdout in $tmp/out, stderr in $tmp/err)
#   contains NAME FILE TEXT           FILE holds TEXT
#   lacks NAME FILE TEXT              FILE does not hold TEXT
#   skip WHAT                         a part not run (WHAT says why)
#   finish                            the summary; exits 1 on a failure, else 77 (ctest's SKIP_RETURN_CODE)
#                                     when a part was skipped, else 0
fails=0; passes=0; skips=0
skip() { echo "skipped: $*"; skips=$((skips+1)); }
finish() {
  echo "$passes passed, $fails failed, $skips parts skipped"
  [ "$fails" -eq 0 ] || exit 1
  [ "$skips" -eq 0 ] || exit 77
  exit 0
}
check() {
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  stderr: /' "$tmp/err" | head -5; fails=$((fails+1)); return 1
  fi
  passes=$((passes+1)); return 0
}
contains() {
  if ! grep -qF -- "$3" "$2"; then echo "FAIL $1: '$3' not in output"; sed 's/^/  /' "$2" | head -10; fails=$((fails+1)); else passes=$((passes+1)); fi
}
lacks() {
  if grep -qF -- "$3" "$2"; then echo "FAIL $1: '$3' in output"; sed 's/^/  /' "$2" | head -10; fails=$((fails+1)); else passes=$((passes+1)); fi
}
