# The two commands README.md gives: `make demo` and `make test`. Each installs
# what it needs (scripts/install-deps.sh, idempotent), configures and builds.
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
CLANG_BUILD ?= build-clang
CORE_BUILD ?= build-core
FUZZ_SECONDS ?= 30
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps build demo test test-slow test-sanitize test-clang test-core fuzz bench bench-suite install clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

# Builds only: the dependencies are installed by `make deps` (or by demo and test).
build: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# The demo builds the program and the modules it loads, nothing else (no
# tests, benchmarks or ROS nodes: `make test` builds those).
demo: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target atomplan
	@echo "== The knowledge base: facts and queries (examples/facts-and-queries.scm)"
	$(BUILD)/atomplan run examples/facts-and-queries.scm
	@echo
	@echo "== The paper's 5-object assembly task (examples/paper-assembly/problem.scm)"
	$(BUILD)/atomplan plan domains/manipulation.scm examples/paper-assembly/problem.scm --plan-file $(BUILD)/paper-assembly.plan
	$(BUILD)/atomplan validate domains/manipulation.scm examples/paper-assembly/problem.scm $(BUILD)/paper-assembly.plan
	@echo
	@echo "== The same task told in English (examples/paper-assembly/facts.txt and goal.txt, the paper's sentences)"
	$(BUILD)/atomplan parse "$$(cat examples/paper-assembly/goal.txt)"
	$(BUILD)/atomplan plan domains/manipulation.scm --facts examples/paper-assembly/facts.txt --goal examples/paper-assembly/goal.txt --plan-file $(BUILD)/paper-english.plan
	$(BUILD)/atomplan validate domains/manipulation.scm examples/paper-assembly/problem.scm $(BUILD)/paper-english.plan
	@echo
	@echo "== Sense, plan, act: camera, the operator's two sentences, plan, execution with monitoring"
	$(BUILD)/atomplan demo --out $(BUILD)/demo
	@echo
	@echo "== The same with faults: failed grasps and drops are seen, and the robot replans"
	$(BUILD)/atomplan demo --out $(BUILD)/demo-faults --fault-rate 0.3 --seed 3

test: deps
	$(MAKE) build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE slow

# The same tests built with Clang (Debian's clang), warnings as errors; CI runs them.
test-clang: deps
	cmake -S . -B $(CLANG_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
	  -DATOMPLAN_BENCH=OFF -DATOMPLAN_WERROR=ON
	cmake --build $(CLANG_BUILD) -j $(JOBS)
	ctest --test-dir $(CLANG_BUILD) --output-on-failure -j $(JOBS) -LE slow

# The core alone (no Link Grammar, apriltag, cairo, SQLite or libpq): it builds and its tests
# pass with a compiler, CMake and the small libraries, and, as in a clone
# without ../shared, what only ../shared has is skipped; CI runs it.
test-core: deps
	cmake -S . -B $(CORE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DATOMPLAN_WITH_LANGUAGE=OFF \
	  -DATOMPLAN_WITH_PERCEPTION=OFF -DATOMPLAN_WITH_PERSIST=OFF -DATOMPLAN_BENCH=OFF \
	  -DATOMPLAN_SHARED_DIR=$(CURDIR)/tests/no-shared
	cmake --build $(CORE_BUILD) -j $(JOBS)
	ctest --test-dir $(CORE_BUILD) --output-on-failure -j $(JOBS) -LE slow

# Installs the program, the library and headers, the CMake package, the
# domains and examples, and the man page under PREFIX.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The paper's tree search on the paper's task (about 75 s); CI runs it.
test-slow: build
	ctest --test-dir $(BUILD) --output-on-failure -L slow

$(ASAN_BUILD)/build.ninja: | deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DATOMPLAN_SANITIZE=ON -DATOMPLAN_BENCH=OFF

test-sanitize: deps $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -LE slow

# The libFuzzer targets of fuzz/ (clang, AddressSanitizer and UBSan), each run
# FUZZ_SECONDS from seed corpora of the project's own files; CI runs it.
$(FUZZ_BUILD)/build.ninja: | deps
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DATOMPLAN_FUZZ=ON -DATOMPLAN_BENCH=OFF

fuzz: deps $(FUZZ_BUILD)/build.ninja
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_targets
	./fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	$(BUILD)/bench/atomspace_bench ../shared/benchmarks/atomspace
	$(BUILD)/bench/persist_bench ../shared/benchmarks/atomspace
	./bench/kb_sentences.sh $(BUILD)/atomplan
	$(BUILD)/bench/search_bench
	$(BUILD)/bench/language_bench
	./bench/planner_bench.sh $(BUILD)/atomplan
	./bench/versus_reference.sh $(BUILD)/atomplan fast

# The whole benchmark suite (about 15 minutes): bench/suite.sh.
bench-suite: build
	./bench/suite.sh $(BUILD)/atomplan 60

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(CLANG_BUILD) $(CORE_BUILD)
