// The knowledge base against the real OpenCog AtomSpace: every scenario of
// ../shared/opencog-differential (read from there, never copied) is run and
// each (cog-execute! ...) result compared with what OpenCog 2023 printed.
//
// The comparison is the one the corpus README gives: type names in short form
// (ConceptNode == Concept), members of unordered links and of a QueueValue as
// multisets, truth values ignored; everything else, the value types and the
// order of the variables in each result ListLink included, must be the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "atomese/sexp.h"
#include "atomese/writer.h"
#include "test_util.h"

namespace atomplan {
namespace {

namespace fs = std::filesystem;
using atomese::Sexp;

fs::path corpus_dir() { return fs::path(ATOMPLAN_SHARED_DIR) / "opencog-differential"; }

// Where atomplan does not answer as OpenCog 2023 (docs/matcher.md, "Differences from
// OpenCog"): by choice, where OpenCog's answer contradicts its own semantics,
// or as a difference not yet resolved, named by the mechanism it turns on.
// scenario (its path under ../shared) -> why. These are skipped with the reason named, and a listed case
// that comes to answer as OpenCog fails until the list is brought up to date.
const std::map<std::string, std::string>& known_differences() {
  static const char kAlways[] =
      "OpenCog ignores an AlwaysLink that fails, in a pattern of two disconnected parts (documented choice)";
  static const char kGlobSelf[] =
      "open: a GlobNode pattern meets other queries' bodies (and its own) holding the same GlobNode, "
      "and how OpenCog reports such groundings is not reproduced";
  static const char kDeleteOrder[] =
      "open: a rewrite that deletes during OpenCog's search keeps other groundings than atomplan's order gives";
  static const char kAlwaysParts[] =
      "open: an AlwaysLink over two parts of a pattern, which OpenCog judges per grounding here";
  static const std::map<std::string, std::string> kDifferences = {
      {"regressions/opencog/extra-always-disconnected", kAlways},
      {"regressions/opencog/12-glob-self-min", kGlobSelf},
      {"opencog-differential/shapes/case-0033", kGlobSelf},
      {"opencog-differential/shapes/case-0036", kGlobSelf},
      {"opencog-differential/shapes/case-0066", kGlobSelf},
      {"opencog-differential/shapes/case-0119", kGlobSelf},
      {"opencog-differential/shapes/case-0130", kGlobSelf},
      {"regressions/opencog/13-s24-delete-order", kDeleteOrder},
      {"opencog-differential/shapes/case-0095", kDeleteOrder},
      {"regressions/opencog/15-seed2024-0399", kAlwaysParts},
  };
  return kDifferences;
}

std::string short_type(std::string name) {
  if (name == "QueueValue" || name == "LinkValue") return name;
  for (std::string_view suffix : {"Node", "Link"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) return name.substr(0, name.size() - suffix.size());
  }
  return name;
}

bool unordered(const std::string& head) {
  static const char* const kUnordered[] = {"Set",       "And",    "Or",          "Not",    "Present",   "Absent",
                                           "Equal",     "Identical", "VariableSet", "Choice", "QueueValue"};
  return std::any_of(std::begin(kUnordered), std::end(kUnordered), [&](const char* u) { return head == u; });
}

// A canonical string for one printed value.
std::string canonical(const Sexp& s) {
  switch (s.kind) {
    case Sexp::Kind::kSymbol: return s.text;
    case Sexp::Kind::kString: return atomese::quote_string(s.text);
    case Sexp::Kind::kNumber: return s.text;
    case Sexp::Kind::kQuote: return "'" + (s.children.empty() ? std::string() : canonical(s.children[0]));
    case Sexp::Kind::kList: break;
  }
  if (s.children.empty()) return "()";
  std::string head = s.children[0].kind == Sexp::Kind::kSymbol ? short_type(s.children[0].text) : canonical(s.children[0]);
  std::vector<std::string> members;
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const Sexp& c = s.children[i];
    if (c.kind == Sexp::Kind::kList && (c.head() == "stv" || c.head() == "ctv" || c.head() == "SimpleTruthValue")) {
      continue;  // truth values are not compared
    }
    // A NumberNode's name, printed "1" by OpenCog: compare the number.
    if (head == "Number" && c.kind == Sexp::Kind::kString) {
      members.push_back(atomese::format_number(std::stod(c.text)));
      continue;
    }
    members.push_back(canonical(c));
  }
  if (unordered(head)) std::sort(members.begin(), members.end());
  std::string out = "(" + head;
  for (const std::string& m : members) out += " " + m;
  return out + ")";
}

// The blocks of a printed answer, each canonical; "#f" stays itself.
std::vector<std::string> canonical_blocks(const std::string& text, const std::string& name) {
  std::vector<std::string> out;
  Result<std::vector<Sexp>> forms = atomese::parse_sexps(text, name);
  EXPECT_TRUE(forms.ok()) << forms.error().to_string();
  if (!forms.ok()) return out;
  for (const Sexp& f : forms.value()) out.push_back(canonical(f));
  return out;
}

// A scenario: "opencog-differential/case-0001" (answer in .expected) or
// "regressions/opencog/3-absent" (answer in .opencog-answer).
struct Scenario {
  fs::path scm, answer;
  std::string name;
};

Scenario scenario(const std::string& id) {
  fs::path base = fs::path(ATOMPLAN_SHARED_DIR) / id;
  bool regression = id.starts_with("regressions/");
  return Scenario{base.string() + ".scm", base.string() + (regression ? ".opencog-answer" : ".expected"),
                  fs::path(id).filename().string()};
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (std::string dir : {"opencog-differential", "opencog-differential/shapes", "regressions/opencog"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(ATOMPLAN_SHARED_DIR) / dir, ec)) {
      if (e.path().extension() == ".scm") names.push_back(dir + "/" + e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) names.push_back("opencog-differential/absent");  // one test that says so
  return names;
}

class OpenCogDifferential : public ::testing::TestWithParam<std::string> {};

TEST_P(OpenCogDifferential, AnswersAsOpenCog) {
  const Scenario sc = scenario(GetParam());
  const std::string& name = sc.name;
  const fs::path& scm = sc.scm;
  if (!fs::exists(scm)) GTEST_SKIP() << "the corpus is absent: " << corpus_dir() << " (../shared beside the project)";
  Result<std::string> expected_text = atomese::read_file(sc.answer.string());
  ASSERT_TRUE(expected_text.ok()) << expected_text.error().to_string();

  testing::Kb kb;
  std::string printed;
  kb.eval.set_result_sink([&](const atomspace::Value& v) {
    printed += atomese::write_value(kb.space, v) + "\n\n";
  });
  Status s = kb.eval.load_file(scm.string());
  ASSERT_TRUE(s.ok()) << s.error().to_string();

  std::vector<std::string> want = canonical_blocks(expected_text.value(), name + ".expected");
  std::vector<std::string> got = canonical_blocks(printed, name + " (atomplan)");
  auto known = known_differences().find(GetParam());
  if (known != known_differences().end()) {
    ASSERT_NE(got, want) << name << " is listed as a documented difference (" << known->second
                         << ") but now answers as OpenCog: revisit the choice";
    GTEST_SKIP() << "known difference from OpenCog: " << known->second;
  }
  ASSERT_EQ(got.size(), want.size()) << "results printed:\n" << printed;
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i], want[i]) << "result " << i + 1 << " of " << name << "; atomplan printed:\n" << printed;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, OpenCogDifferential, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.starts_with("regressions/")  ? "regression_"
                                           : p.param.find("/shapes/") != std::string::npos ? "shape_"
                                                                                            : "";
                           n += fs::path(p.param).filename().string();
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace atomplan
