// Compatibility with the real OpenCog AtomSpace: the Atomese files and the
// query results of ../shared/opencog-corpus (read from there, never copied).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "test_util.h"

namespace atomplan {
namespace {

using atomspace::Handle;
using atomspace::Value;
using testing::Kb;

std::string corpus(const std::string& file) { return std::string(ATOMPLAN_SHARED_DIR) + "/opencog-corpus/" + file; }

// The corpus is read from ../shared (never copied here): without it, each
// test is skipped and says so.
class Corpus : public ::testing::Test {
 protected:
  void SetUp() override {
    std::error_code ec;
    if (!std::filesystem::is_directory(corpus(""), ec)) {
      GTEST_SKIP() << "the OpenCog corpus is absent: " << corpus("") << " (../shared beside the project)";
    }
  }
};
class OpenCogPairs : public Corpus {};
class OpenCogCorpus : public Corpus {};

void load_corpus(Kb& kb, const std::string& file) {
  Status s = kb.eval.load_file(corpus(file));
  ASSERT_TRUE(s.ok()) << s.error().to_string();
}

// Pair 1-4 (GetLinkUTest).
TEST_F(OpenCogPairs, GetLink) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__get-link.scm"));
  EXPECT_EQ(kb.atom("(cog-execute! is-human)"), kb.atom(R"((SetLink (ConceptNode "Ben") (ConceptNode "Linas")))"));
  EXPECT_EQ(kb.atom("(cog-execute! is-something)"),
            kb.atom(R"((SetLink (ListLink (Concept "Ben") (Concept "human")) (ListLink (Concept "Linas") (Concept "human"))
                                (ListLink (Concept "Sparky") (Concept "dog"))))"));
  EXPECT_EQ(kb.atom("(cog-execute! is-nothing)"), kb.atom("(SetLink)"));
  EXPECT_EQ(kb.atom("(cog-execute! is-query)"), kb.atom(R"((SetLink (ConceptNode "human")))"));
}

// Pair 5 (AbsentUTest).
TEST_F(OpenCogPairs, AbsentPets) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__absent-pets.scm"));
  Handle r = kb.atom("(cog-execute! pet-keepers)");
  EXPECT_EQ(r, kb.eval.lookup_atom("expected-result")) << atomese::write_atom(kb.space, r);
  EXPECT_EQ(kb.arity(r), 3u);
}

// Pair 6 (PresentUTest::test_literal).
TEST_F(OpenCogPairs, PresentMatchesGreaterThanLiterally) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__present.scm"));
  EXPECT_EQ(kb.atom("(cog-execute! get5)"), kb.eval.lookup_atom("ans5"));
  EXPECT_EQ(kb.atom("(cog-execute! get5)"), kb.atom("(SetLink (ListLink (NumberNode 3) (NumberNode 2)))"));
}

// Pair 7 (AlwaysUTest).
TEST_F(OpenCogPairs, Always) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__always.scm"));
  EXPECT_EQ(kb.atom("(cog-execute! baskets-with-red-balls-only)"), kb.atom(R"((SetLink (Concept "reds basket")))"));
  EXPECT_EQ(kb.atom("(cog-execute! baskets-with-same-color)"),
            kb.atom(R"((SetLink (Concept "reds basket") (Concept "yellows basket")))"));
}

// Pair 8 (ChoiceLinkUTest::test_basic).
TEST_F(OpenCogPairs, Choice) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__choice-link.scm"));
  EXPECT_EQ(kb.atom("(cog-execute! (basic))"), kb.atom(R"((SetLink (ConceptNode "Tom") (ConceptNode "Joe")))"));
}

// Pair 9 (UnorderedUTest).
TEST_F(OpenCogPairs, UnorderedOdometer) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__unordered-odometer.scm"));
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! odo-dim-one)")), 6u);
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! odo-dim-two)")), 36u);
}

// Pair 10 (DisconnectedUTest).
TEST_F(OpenCogPairs, DiscoDancers) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__disco-dancers.scm"));
  EXPECT_EQ(kb.atom("(cog-execute! (get-dancers))"),
            kb.atom(R"((SetLink (ListLink (Concept "alice") (Concept "bob")) (ListLink (Concept "bob") (Concept "alice"))))"));
}

// Pair 11 (GreaterThanUTest::test_builtin_greater).
TEST_F(OpenCogPairs, GreaterThan) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__greater_than.scm"));
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! (builtin-than-gates))")), 0u);
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! (builtin-than-obama))")), 1u);
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! (builtin-than-george))")), 2u);
  EXPECT_EQ(kb.arity(kb.atom("(cog-execute! (builtin-than-susan))")), 3u);
  EXPECT_EQ(kb.atom("(cog-execute! (builtin-than-obama))"), kb.atom(R"((SetLink (Concept "Bill Gates")))"));
}

// Pair 12 (QueryUTest): a QueryLink gives a LinkValue, not a SetLink.
TEST_F(OpenCogPairs, QueryLinkReturnsALinkValue) {
  Kb kb;
  ASSERT_NO_FATAL_FAILURE(load_corpus(kb, "tq__query.scm"));
  Value v = kb.value("(cog-execute! query)");
  ASSERT_EQ(v.kind, Value::Kind::kQueueValue);
  ASSERT_EQ(v.items.size(), 3u);
  for (const char* thing : {"thing", "story", "joke"}) {
    Handle expected = kb.atom(std::string(R"((ListLink (Anchor "*-query results-*") (Implication (Concept ")") + thing +
                              R"(") (Concept "laughable"))))");
    EXPECT_NE(std::find(v.items.begin(), v.items.end(), expected), v.items.end()) << thing;
  }
}

// Every corpus file either loads, or stops at a form atomplan does not
// support with a located "unsupported" message; none crashes.
TEST_F(OpenCogCorpus, FilesLoadOrNameTheUnsupportedForm) {
  // Files whose forms are all atoms and supported Scheme.
  const std::set<std::string> must_load = {
      "ex-atomspace__knowledge.scm", "ex-atomspace__bindlink.scm", "ex-atomspace__get-put.scm",
      "ex-pm__fsm-basic.scm", "ex-pm__fsm-full.scm", "ex-pm__choice.scm", "ex-pm__glob.scm", "tq__get-link.scm", "tq__absent.scm", "tq__absent-pets.scm",
      "tq__present.scm", "tq__always.scm", "tq__choice-link.scm", "tq__choice-typed.scm",
      "tq__unordered-odometer.scm", "tq__glob-basic.scm", "tq__deep-types.scm", "tq__define.scm",
      "tq__greater_than.scm", "tq__buggy-equal.scm", "tq__quote-var.scm",
      "tq__finite-state-machine.scm", "tq__sudoku-puzzle.scm", "tq__disco-dancers.scm", "tq__query.scm"};
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ATOMPLAN_SHARED_DIR) + "/opencog-corpus")) {
    if (entry.path().extension() != ".scm") continue;
    std::string name = entry.path().filename().string();
    Kb kb;
    Status s = kb.eval.load_file(entry.path().string());
    if (must_load.count(name)) {
      EXPECT_TRUE(s.ok()) << name << ": " << s.error().to_string();
    } else if (!s.ok()) {
      EXPECT_GT(s.error().line, 0) << name << ": " << s.error().to_string();
      EXPECT_EQ(s.error().file, entry.path().string());
    }
    loaded += s.ok();
  }
  EXPECT_GE(loaded, static_cast<int>(must_load.size()));
}

// Files that OpenCog itself rejects, or that need code atomplan does not
// embed, fail with a located message that says why.
TEST_F(OpenCogCorpus, RejectedFilesSayWhy) {
  struct Case {
    const char* file;
    const char* why;
  };
  for (const Case& c : {Case{"tq__substitution.scm", "unknown atom type 'ConceptNodeNode'"},
                        Case{"ex-pm__define.scm", "GroundedPredicateNode"},
                        Case{"ex-pm__always.scm", "SatisfactionLink nested in a query"},
                        Case{"ex-atomspace__frame.scm", "unsupported Scheme form"}}) {
    Kb kb;
    Status s = kb.eval.load_file(corpus(c.file));
    ASSERT_FALSE(s.ok()) << c.file;
    EXPECT_NE(s.error().message.find(c.why), std::string::npos) << s.error().to_string();
    EXPECT_GT(s.error().line, 0);
  }
}

}  // namespace
}  // namespace atomplan
