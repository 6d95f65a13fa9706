// The persistent knowledge base: storing the 28,861-atom knowledge base of
// ../shared/benchmarks/atomspace into SQLite (a fresh file each run) and
// loading it back into an empty space; then one stored fact (a transaction
// of its own, as the shell commits an acknowledged sentence) on a store that
// holds it all. Prints a Markdown table of medians; asserts nothing.
//
//   persist_bench [DIR] [RUNS] [postgresql://URL]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "persist/lessons.h"
#include "persist/store.h"
#include "planner/task/task.h"
#include "query/executor.h"

using namespace atomplan;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Row {
  std::string step;
  double seconds;
};

// Store, load and one fact on `url` (cleared before each run by `clear`).
template <typename Clear>
std::vector<Row> measure(const std::string& url, const atomspace::AtomSpace& kb, int runs, Clear clear,
                         const std::string& label) {
  std::vector<double> store_s, load_s, fact_s;
  for (int r = 0; r < runs; ++r) {
    clear();
    auto store = persist::Store::open(url);
    if (!store) {
      std::fprintf(stderr, "persist_bench: %s\n", store.error().message.c_str());
      std::exit(2);
    }
    auto t = Clock::now();
    auto n = store.value()->store_atomspace(kb);
    store_s.push_back(since(t));
    if (!n) {
      std::fprintf(stderr, "persist_bench: %s\n", n.error().message.c_str());
      std::exit(2);
    }
    atomspace::AtomSpace back;
    t = Clock::now();
    auto m = store.value()->load_atomspace(back);
    load_s.push_back(since(t));
    if (!m || back.size() != kb.size()) {
      std::fprintf(stderr, "persist_bench: loaded %zu of %zu atoms\n", back.size(), kb.size());
      std::exit(2);
    }
    // Ten facts, each its own transaction.
    std::vector<double> each;
    for (int i = 0; i < 10; ++i) {
      namespace types = atomspace::types;
      atomspace::Handle on = back.add_node(types::kPredicateNode, "on");
      atomspace::Handle a = back.add_node(types::kConceptNode, "bench-" + std::to_string(r) + "-" + std::to_string(i));
      atomspace::Handle b = back.add_node(types::kConceptNode, "table");
      atomspace::Handle list = back.add_link(types::kListLink, {a, b});
      atomspace::Handle fact = back.add_link(types::kEvaluationLink, {on, list});
      t = Clock::now();
      if (Status s = store.value()->store_atom(back, fact); !s) std::exit(2);
      each.push_back(since(t));
    }
    fact_s.push_back(median(each));
  }
  return {{"store " + std::to_string(kb.size()) + " atoms (" + label + ")", median(store_s)},
          {"load them into an empty space (" + label + ")", median(load_s)},
          {"store one fact, committed (" + label + ")", median(fact_s)}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = argc > 1 ? argv[1] : "../shared/benchmarks/atomspace";
  int runs = argc > 2 ? std::stoi(argv[2]) : 8;
  std::string pg = argc > 3 ? argv[3] : "";
  atomspace::AtomSpace kb;
  atomese::Evaluator eval(kb, query::cog_execute());
  if (Status s = eval.load_file(dir + "/data-10000.scm"); !s) {
    std::fprintf(stderr, "persist_bench: %s\n", s.error().to_string().c_str());
    return 2;
  }
  std::string tmp = std::filesystem::temp_directory_path() / ("atomplan-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(tmp);
  const std::string file = tmp + "/kb.db";
  std::vector<Row> rows = measure(
      "sqlite://" + file, kb, runs,
      [&] {
        for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file + suffix);
      },
      "SQLite");
  if (!pg.empty()) {
    auto more = measure(
        pg, kb, runs,
        [&] {
          auto s = persist::Store::open(pg);
          if (s) (void)s.value()->database().exec("DROP SCHEMA public CASCADE; CREATE SCHEMA public");
        },
        "PostgreSQL");
    rows.insert(rows.end(), more.begin(), more.end());
  }
  // A remembered task: the paper's assembly, recalled (canonical form, the
  // store's lookup, the replay) against planning it.
  {
    const std::string src = ATOMPLAN_SOURCE_DIR;
    auto task = planner::load_task({src + "/domains/manipulation.scm", src + "/examples/paper-assembly/problem.scm"});
    if (!task) {
      std::fprintf(stderr, "persist_bench: %s\n", task.error().to_string().c_str());
      return 2;
    }
    auto store = persist::Store::open("sqlite://" + tmp + "/lessons.db");
    persist::Lessons lessons(*store.value(), "bench");
    auto t = Clock::now();
    planner::PlanResult planned = persist::plan_with_lessons(lessons, *task.value(), {});
    const double plan_s = since(t);
    std::vector<double> form_s, recall_s;
    for (int r = 0; r < 50; ++r) {
      t = Clock::now();
      auto form = persist::canonical_form(*task.value());
      form_s.push_back(since(t));
      t = Clock::now();
      auto back = lessons.recall(*task.value());
      recall_s.push_back(since(t));
      if (!back || !back.value() || !planned.solved()) {
        std::fprintf(stderr, "persist_bench: the paper's task was not recalled\n");
        return 2;
      }
    }
    rows.push_back({"the paper's task planned (bfs), then remembered", plan_s});
    rows.push_back({"its canonical form (objects renamed by their roles)", median(form_s)});
    rows.push_back({"recalled: canonical form, lookup, replay through the matcher", median(recall_s)});
  }
  std::filesystem::remove_all(tmp);
  std::printf("| step | median of %d runs |\n|---|---|\n", runs);
  for (const Row& r : rows) std::printf("| %s | %.2f ms |\n", r.step.c_str(), r.seconds * 1e3);
  return 0;
}
