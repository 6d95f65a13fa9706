#!/usr/bin/env bash
# Writes src/cli/hot-symbols.txt: the functions that typical planning runs
# execute, in the order first executed, for lld to lay out together when it
# links the static `atomplan` (CMakeLists.txt). Run it after changes that
# rename or add much code on the planning path; a stale list costs only
# start-up time (names no longer in the program are ignored), never
# correctness. Needs valgrind (Debian package valgrind) and a built program.
#
#   scripts/hot-symbols.sh [ATOMPLAN]      (default: build/atomplan)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/atomplan}
shared=${SHARED:-../shared}/benchmarks
command -v valgrind >/dev/null || { echo "hot-symbols: needs valgrind (apt-get install valgrind)" >&2; exit 2; }
[ -x "$bin" ] || { echo "hot-symbols: no program at $bin (make build first)" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

runs=(
  "plan domains/manipulation.scm examples/paper-assembly/problem.scm --plan-file $tmp/paper.plan"
  "validate domains/manipulation.scm examples/paper-assembly/problem.scm $tmp/paper.plan"
  "plan domains/manipulation.scm examples/paper-assembly/problem.scm --json"
  "plan $shared/paper-assembly/domain.pddl $shared/paper-assembly/problem.pddl"
  "plan $shared/ipc2000-blocks/domain.pddl $shared/ipc2000-blocks/track1/probBLOCKS-8-0.pddl --alias fast"
  "plan $shared/ipc2000-blocks/domain.pddl $shared/ipc2000-blocks/track1/probBLOCKS-6-0.pddl --alias optimal"
  "plan $shared/ipc2000-blocks/domain.pddl $shared/ipc2000-blocks/track1/probBLOCKS-6-0.pddl --search gbfs(hff(),lmcount())"
)
i=0
for r in "${runs[@]}"; do
  i=$((i + 1))
  # shellcheck disable=SC2086  # the runs are word lists
  valgrind --tool=callgrind --demangle=no --compress-strings=no --dump-line=no \
    --callgrind-out-file="$tmp/run.$i" "$bin" $r >/dev/null 2>&1 || true
done
# Each function once, in the order of first appearance; not the pseudo-entries.
for f in $(seq 1 "$i"); do grep '^fn=' "$tmp/run.$f" | sed 's/^fn=//'; done |
  grep -v -e '^(below main)' -e '^0x' -e "'" | awk '!seen[$0]++' >"$tmp/hot"
# What valgrind does not show as run natively: the C library's start-up and
# its ifunc resolvers, and the AVX-512 variants of the string functions that
# it picks on such a processor (valgrind's own CPU has AVX2 at most).
# These first, then the first run's functions (the paper task's breadth-first
# search), then what the other runs add.
{
  printf '%s\n' _start __libc_start_main_impl __libc_start_call_main frame_dummy _dl_new_object \
    __libc_setup_tls _dl_relocate_static_pie _dl_setup_hash _init _fini
  nm "$bin" | awk '$3 ~ /_ifunc$/ { print $3 }'
  sed -n 's/^\(__[a-z0-9]*\)_avx2\?\(_.*\)\?$/\1_evex\2\n\1_avx512\2\n\1_evex512\2/p' "$tmp/hot"
  cat "$tmp/hot"
} | awk '!seen[$0]++' >src/cli/hot-symbols.txt
echo "hot-symbols: $(wc -l <src/cli/hot-symbols.txt) functions in src/cli/hot-symbols.txt" >&2
