// Knowledge-base benchmark over ../shared/benchmarks/atomspace: load, BindLink,
// GetLink, peak memory and bytes per atom. Prints a Markdown table (medians of
// several runs); it asserts nothing about time.
//
//   atomspace_bench [DIR] [RUNS]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "query/executor.h"

using namespace atomplan;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

long rss_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

long peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

atomese::Evaluator::CogExecute exec() { return query::cog_execute(); }

}  // namespace

int main(int argc, char** argv) {
  std::string dir = argc > 1 ? argv[1] : "../shared/benchmarks/atomspace";
  int runs = argc > 2 ? std::stoi(argv[2]) : 8;
  auto data = atomese::read_file(dir + "/data-10000.scm");
  auto queries = atomese::read_file(dir + "/query-join.scm");
  if (!data || !queries) {
    std::fprintf(stderr, "atomspace_bench: %s\n", (!data ? data.error() : queries.error()).to_string().c_str());
    return 2;
  }
  // The query file ends with two cog-execute! forms; define the queries only.
  std::string defs = queries.value().substr(0, queries.value().find("(cog-execute!"));

  std::vector<double> load_s, bind_s, get_s, search_s;
  std::size_t atoms = 0, bind_n = 0, get_n = 0, table_bytes = 0;
  long rss_before = rss_kb(), rss_growth = 0;
  for (int r = 0; r < runs; ++r) {
    atomspace::AtomSpace space;
    atomese::Evaluator ev(space, exec());
    auto t0 = Clock::now();
    Status st = ev.load_string(data.value(), "data-10000.scm");
    auto t1 = Clock::now();
    if (!st) {
      std::fprintf(stderr, "%s\n", st.error().to_string().c_str());
      return 2;
    }
    atoms = space.size();
    if (r == 0) {
      rss_growth = rss_kb() - rss_before;
      table_bytes = space.table().bytes_used();
    }
    (void)ev.load_string(defs, "query-join.scm");
    auto t2 = Clock::now();
    auto bind = ev.eval_string("(cog-execute! can-unstack)");
    auto t3 = Clock::now();
    auto get = ev.eval_string("(cog-execute! which-clear)");
    auto t4 = Clock::now();
    if (!bind || !get) return 2;
    // The join alone: the matcher's groundings, no result atoms built.
    atomspace::Handle q = ev.lookup_atom("which-clear");
    auto parts = query::split_query(space, q);
    auto pat = query::Pattern::compile(space, parts->vardecl, parts->body);
    auto t5 = Clock::now();
    std::size_t n = query::find_groundings(space, pat.value()).size();
    auto t6 = Clock::now();
    if (n != 3096) return 1;
    search_s.push_back(std::chrono::duration<double>(t6 - t5).count());
    bind_n = space.outgoing(bind.value().atom).size();
    get_n = space.outgoing(get.value().atom).size();
    load_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    bind_s.push_back(std::chrono::duration<double>(t3 - t2).count());
    get_s.push_back(std::chrono::duration<double>(t4 - t3).count());
  }
  double bytes_per_atom = static_cast<double>(table_bytes) / static_cast<double>(atoms);
  std::printf("| step | atomplan | OpenCog (README) | ratio |\n|---|---|---|---|\n");
  std::printf("| load 10,000 links (%zu atoms) | %.2f ms | 400 ms | %.0fx |\n", atoms, median(load_s) * 1e3,
              0.400 / median(load_s));
  std::printf("| BindLink, %zu rewrites | %.3f ms | 66 ms | %.0fx |\n", bind_n, median(bind_s) * 1e3,
              0.066 / median(bind_s));
  std::printf("| GetLink, %zu groundings | %.3f ms | 40 ms | %.0fx |\n", get_n, median(get_s) * 1e3,
              0.040 / median(get_s));
  const double peak_mb = static_cast<double>(peak_kb()) / 1024.0;
  std::printf("| the join alone (matcher groundings, no result atoms) | %.3f ms | | |\n", median(search_s) * 1e3);
  std::printf("| peak memory of the whole run | %.1f MB | 53 MB | %.0fx |\n", peak_mb, 53.0 / peak_mb);
  std::printf("| bytes per atom (table) | %.0f B | 500-1500 B | %.0fx-%.0fx |\n", bytes_per_atom,
              500 / bytes_per_atom, 1500 / bytes_per_atom);
  std::printf("| RSS growth per atom (first load) | %.0f B | ~800 B | |\n", static_cast<double>(rss_growth) * 1024.0 / static_cast<double>(atoms));
  std::printf("\n%d runs, medians; expected %d groundings: %s\n", runs, 3096,
              (bind_n == 3096 && get_n == 3096) ? "yes" : "NO");
  return (bind_n == 3096 && get_n == 3096) ? 0 : 1;
}
