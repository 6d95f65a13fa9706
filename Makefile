# The two commands README.md gives: `make demo` and `make test`. Each installs
# what it needs (scripts/install-deps.sh, idempotent), configures and builds.
BUILD ?= build
ASAN_BUILD ?= build-asan
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps build demo test test-slow test-sanitize bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@echo "== The knowledge base: facts and queries (examples/facts-and-queries.scm)"
	./$(BUILD)/atomplan run examples/facts-and-queries.scm
	@echo
	@echo "== The paper's 5-object assembly task (examples/paper-assembly/problem.scm)"
	./$(BUILD)/atomplan plan domains/manipulation.scm examples/paper-assembly/problem.scm --plan-file $(BUILD)/paper-assembly.plan
	./$(BUILD)/atomplan validate domains/manipulation.scm examples/paper-assembly/problem.scm $(BUILD)/paper-assembly.plan

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE slow

# The paper's tree search on the paper's task (about 75 s); CI runs it.
test-slow: build
	ctest --test-dir $(BUILD) --output-on-failure -L slow

$(ASAN_BUILD)/build.ninja: | deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DATOMPLAN_SANITIZE=ON -DATOMPLAN_BENCH=OFF

test-sanitize: deps $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -LE slow

bench: build
	./$(BUILD)/bench/atomspace_bench ../shared/benchmarks/atomspace
	./bench/planner_bench.sh $(BUILD)/atomplan

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
