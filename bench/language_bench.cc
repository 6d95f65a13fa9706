// English benchmark (Google Benchmark): loading Link Grammar's English
// dictionary, and interpreting the paper's sentences (parse + rules), as
// sentences per second. Asserts nothing about time; it checks only that
// every sentence is understood.
#include <benchmark/benchmark.h>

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

}  // namespace

BENCHMARK_MAIN();
