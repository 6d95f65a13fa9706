// English benchmark (Google Benchmark): loading Link Grammar's English
// dictionary, and interpreting the paper's sentences (parse + rules), as
// sentences per second. Asserts nothing about time; it checks only that
// every sentence is understood.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "language/english.h"
#include "language/link_parser.h"

using namespace atomplan::language;

namespace {

const std::vector<std::string> kSentences = {
    "SnapRing1 is on SnapRing2.",
    "The workbench is a fixed-object.",
    "BearingSleeve1 is on BearingSleeve2.",
    "RecirculatingBallSleeve is in the GreenBin.",
    "SnapRing1 is on the workbench.",
    "Put SnapRing2 on BearingSleeve2.",
    "Where is SnapRing2?",
    "The robot is holding BearingSleeve1.",
};

void BM_LoadDictionary(benchmark::State& state) {
  for (auto _ : state) {
    auto p = LinkParser::open();
    if (!p) return state.SkipWithError("no English dictionary");
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_LoadDictionary)->Unit(benchmark::kMillisecond);

void BM_InterpretSentence(benchmark::State& state) {
  auto p = LinkParser::open();
  if (!p) return state.SkipWithError("no English dictionary");
  Interpreter in(*p.value());
  std::size_t i = 0;
  for (auto _ : state) {
    Interpretation r = in.interpret(kSentences[i++ % kSentences.size()]);
    if (r.kind == SentenceKind::kUnknown) return state.SkipWithError(("not understood: " + r.sentence).c_str());
  }
  state.SetItemsProcessed(static_cast<long long>(state.iterations()));  // items/s = sentences per second
}
BENCHMARK(BM_InterpretSentence)->Unit(benchmark::kMicrosecond);

void BM_ParseOnly(benchmark::State& state) {
  auto p = LinkParser::open();
  if (!p) return state.SkipWithError("no English dictionary");
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.value()->parse(kSentences[i++ % kSentences.size()]));
  state.SetItemsProcessed(static_cast<long long>(state.iterations()));
}
BENCHMARK(BM_ParseOnly)->Unit(benchmark::kMicrosecond);

// Every sentence of the operator table (tests/data/english/operator_sentences.tsv,
// read from the working folder: run from the project root), each timed on its
// own, refusals included: the median and the slowest, in microseconds.
void BM_OperatorTable(benchmark::State& state) {
  auto p = LinkParser::open();
  if (!p) return state.SkipWithError("no English dictionary");
  std::ifstream file("tests/data/english/operator_sentences.tsv");
  std::vector<std::string> sentences;
  for (std::string line; std::getline(file, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find('\t'), b = line.find('\t', a + 1);
    if (a != std::string::npos && b != std::string::npos) sentences.push_back(line.substr(a + 1, b - a - 1));
  }
  if (sentences.empty()) return state.SkipWithError("no table: run from the project root");
  Interpreter in(*p.value());
  in.set_known_names({"object", "fixed-object", "robot", "workbench", "table", "SnapRing1", "SnapRing2", "Gear1",
                      "Gear2", "Cup1", "Cup2", "BlueBin", "RedBin"});
  std::vector<double> us;
  for (auto _ : state) {
    for (const std::string& s : sentences) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(in.interpret(s));
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["max_us"] = us.back();
  state.counters["sentences"] = static_cast<double>(sentences.size());
}
BENCHMARK(BM_OperatorTable)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
