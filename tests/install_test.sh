#!/usr/bin/env bash
# `cmake --install` into a fresh prefix, then, from a directory outside the
# source tree: the embedding example (examples/embed) built against the
# installed copy with find_package(atomplan) plans the installed example and
# a task built in code; the installed tree holds exactly the public headers and
# no path of the source or build tree; the installed atomplan runs its
# defaults (demo, shell) and --version; the man page is there.
#   install_test.sh BUILD_DIR SOURCE_DIR [CXX_COMPILER] [CXX_FLAGS]
set -uo pipefail
build=$1 src=$2 cxx=${3:-c++} cxxflags=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 passes=0 skipped=0
ok() { passes=$((passes+1)); }
bad() { echo "FAIL $1"; fails=$((fails+1)); }
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 && ok || { bad install; cat "$work/install.log"; }
for f in bin/atomplan share/atomplan/domains/manipulation.scm share/atomplan/examples/paper-assembly/problem.scm \
         include/atomplan/planner.h share/man/man1/atomplan.1; do
  [ -e "$prefix/$f" ] && ok || bad "installed $f"
done
ls "$prefix"/lib*/cmake/atomplan/atomplanConfig.cmake >/dev/null 2>&1 && ok || bad "the CMake package"
# The public interface is exactly atomplan/planner.h and the headers it includes.
headers=$(cd "$prefix/include" && find . -type f | sort | tr '\n' ' ')
[ "$headers" = "./atomplan/handle.h ./atomplan/planner.h ./atomplan/result.h ./atomplan/stop.h " ] && ok ||
  bad "installed headers: $headers"
# No installed file names the source or the build tree (but a sanitizer
# build's instrumentation names every source file in its diagnostics: there
# the check is skipped, and said so).
if [[ "$cxxflags" == *-fsanitize* ]]; then
  echo "SKIP the installed tree's paths: a sanitizer build names its source files"
  skipped=1
elif grep -rlF -e "$src" -e "$(cd "$build" && pwd)" "$prefix" >"$work/paths" 2>/dev/null; then
  bad "installed files name the source or build tree: $(tr '\n' ' ' <"$work/paths")"
else
  ok
fi
# The embedding example, configured and built against the installed copy only
# (no C++ standard set by hand: the package carries C++20).
cmake -S "$src/examples/embed" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$cxxflags" \
  >"$work/consumer.log" 2>&1 && cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 && ok ||
  { bad "consumer build"; cat "$work/consumer.log"; }
cd "$work"
share="$prefix/share/atomplan"
if "$work/consumer/embed" "$share/domains/manipulation.scm" "$share/examples/paper-assembly/problem.scm" \
    >"$work/out" 2>"$work/err"; then
  [ "$(grep -vc '^;' "$work/out")" -eq 10 ] && ok || { bad "embedded plan length"; cat "$work/out"; }
else
  bad "embedded run"; cat "$work/err"
fi
# A task built in code: swapping two stacked cubes takes four steps.
if "$work/consumer/embed" --built-in "$share/domains/manipulation.scm" >"$work/out" 2>"$work/err"; then
  [ "$(grep -vc '^;' "$work/out")" -eq 4 ] && grep -q '^(unstack (ConceptNode "Cube1")' "$work/out" && ok ||
    { bad "built-in plan"; cat "$work/out"; }
else
  bad "built-in run"; cat "$work/err"
fi
"$prefix/bin/atomplan" --version >"$work/out" 2>&1 && grep -q "^atomplan [0-9]" "$work/out" && ok || bad "--version"
"$prefix/bin/atomplan" plan "$share/domains/manipulation.scm" "$share/examples/paper-assembly/problem.scm" -q \
  >"$work/out" 2>&1 && ok || { bad "installed plan"; cat "$work/out"; }
# The defaults find the installed domain and example from any directory.
if [ -e "$prefix/lib/atomplan/atomplan-perception.so" ] || ls "$prefix"/lib*/atomplan/atomplan-perception.so >/dev/null 2>&1; then
  "$prefix/bin/atomplan" demo --out "$work/demo" >"$work/out" 2>&1 && ok || { bad "installed demo"; tail -5 "$work/out"; }
  [ -s "$work/demo/storyboard.png" ] && ok || bad "demo storyboard"
fi
if ls "$prefix"/lib*/atomplan/atomplan-language.so >/dev/null 2>&1; then
  printf 'SnapRing1 is on the workbench.\nshow\n' | "$prefix/bin/atomplan" shell >"$work/out" 2>&1 && ok ||
    { bad "installed shell"; tail -5 "$work/out"; }
  grep -q "SnapRing1" "$work/out" && ok || { bad "shell answer"; cat "$work/out"; }
fi
echo "$passes passed, $fails failed, $skipped parts skipped"
[ "$fails" -eq 0 ] || exit 1
[ "$skipped" -eq 0 ] || exit 77  # ctest: SKIP (SKIP_RETURN_CODE)
