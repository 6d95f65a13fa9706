#include <gtest/gtest.h>

#include "atomese/sexp.h"
#include "test_util.h"

namespace atomplan {
namespace {

using atomspace::Handle;
using atomspace::TruthValue;
using testing::Kb;
namespace types = atomspace::types;

TEST(Reader, LongAndShortNamesBuildTheSameAtoms) {
  Kb kb;
  Handle a = kb.atom(R"((EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "SnapRing1") (ConceptNode "SnapRing2"))))");
  Handle b = kb.atom(R"((Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "SnapRing2"))))");
  EXPECT_EQ(a, b);
  EXPECT_EQ(kb.space.type(a), types::kEvaluationLink);
  EXPECT_EQ(kb.space.size(), 5u);
}

TEST(Reader, StringsEscapesCommentsAndTruthValues) {
  Kb kb;
  kb.load(R"(
; a line comment
#| a block
   comment (Concept "hidden") |#
#;(Concept "datum comment")
(Concept "say \"hi\"\\ \n" (stv 0.5 0.25))
)");
  EXPECT_EQ(kb.space.size(), 1u);
  Handle h = kb.space.find_node(types::kConceptNode, "say \"hi\"\\ \n");
  ASSERT_TRUE(h.valid());
  EXPECT_EQ(kb.space.tv(h), (TruthValue{0.5, 0.25}));
  Handle l = kb.atom(R"((Inheritance (stv 1 1) (Concept "a") (Concept "b")))");
  EXPECT_EQ(kb.space.tv(l), TruthValue::true_tv());
}

TEST(Reader, DefinesFunctionsLetAndQuotedTypes) {
  Kb kb;
  kb.load(R"(
(use-modules (opencog) (opencog exec))
(define x (Concept "x"))
(define (make-pair a b) (List a b))
(define (zero) (make-pair x (Concept "y")))
(define typed (TypedVariable (Variable "$v") (Type 'ConceptNode)))
(define via-let (let ((p (Predicate "p")) (q (Predicate "q"))) (List p q)))
(define n (Number 3))
(define n2 (NumberNode "3.0"))
)");
  EXPECT_EQ(kb.str(kb.eval.lookup_atom("x")), R"((ConceptNode "x"))");
  EXPECT_EQ(kb.str(kb.atom("(zero)")), R"((ListLink (ConceptNode "x") (ConceptNode "y")))");
  EXPECT_EQ(kb.str(kb.eval.lookup_atom("typed")), R"((TypedVariableLink (VariableNode "$v") (TypeNode "ConceptNode")))");
  EXPECT_EQ(kb.str(kb.eval.lookup_atom("via-let")), R"((ListLink (PredicateNode "p") (PredicateNode "q")))");
  EXPECT_EQ(kb.eval.lookup_atom("n"), kb.eval.lookup_atom("n2"));
  EXPECT_EQ(kb.space.name(kb.eval.lookup_atom("n")), "3");
}

TEST(Reader, CogExecuteRunsTheMatcher) {
  Kb kb;
  std::vector<std::string> printed;
  kb.eval.set_result_sink([&](const atomspace::Value& v) { printed.push_back(atomese::write_value(kb.space, v)); });
  kb.load(R"(
(Inheritance (Concept "Ben") (Concept "human"))
(cog-execute! (Get (Inheritance (Variable "$H") (Concept "human"))))
)");
  ASSERT_EQ(printed.size(), 1u);
  EXPECT_EQ(printed[0], "(SetLink\n  (ConceptNode \"Ben\"))");
}

struct BadInput {
  const char* text;
  int line;
  int column;
  const char* message_part;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << "'" << b.message_part << "'"; }

class ReaderErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(ReaderErrors, NameFileLineColumnAndCause) {
  Kb kb;
  Error e = kb.load_error(GetParam().text);
  EXPECT_EQ(e.file, "test.scm");
  EXPECT_EQ(e.line, GetParam().line) << e.to_string();
  EXPECT_EQ(e.column, GetParam().column) << e.to_string();
  EXPECT_NE(e.message.find(GetParam().message_part), std::string::npos) << e.to_string();
}

INSTANTIATE_TEST_SUITE_P(
    Atomese, ReaderErrors,
    ::testing::Values(BadInput{"(Concept \"a\")\n  (Concpet \"b\")", 2, 4, "did you mean 'ConceptNode'"},
                      BadInput{"(List (Concept \"a\")", 1, 1, "never closed"},
                      BadInput{"(Concept \"a\"))", 1, 14, "unexpected ')'"},
                      BadInput{"(Concept \"abc", 1, 10, "unterminated string"},
                      BadInput{"#| open", 1, 1, "unterminated block comment"},
                      BadInput{"(cog-prt-atomspace)", 1, 2, "unsupported Scheme form 'cog-prt-atomspace'"},
                      BadInput{"(List undefined-name)", 1, 7, "unbound name 'undefined-name'"},
                      BadInput{"(Concept \"a\" \"b\")", 1, 14, "takes one name"},
                      BadInput{"(Concept)", 1, 1, "needs a name"},
                      BadInput{"(Number \"seven\")", 1, 9, "needs a number"},
                      BadInput{"(List \"text\")", 1, 7, "expected an atom"},
                      BadInput{"(Type \"Concpt\")", 1, 7, "unknown atom type 'Concpt'"},
                      BadInput{"(stv 2 1)", 1, 1, "between 0 and 1"},
                      BadInput{"(Define (DefinedSchema \"a\") (Concept \"1\"))\n(Define (DefinedSchema \"a\") (Concept \"2\"))", 2,
                               1, "already defined"},
                      BadInput{"(define (f a) (List a))\n(f)", 2, 1, "takes 1 argument"},
                      BadInput{"(Link (Concept \"a\"))", 1, 1, "abstract"}));

TEST(Reader, ErrorsKeepWhatWasReadBefore) {
  Kb kb;
  Error e = kb.load_error("(Concept \"kept\")\n(Bogus)");
  EXPECT_EQ(e.line, 2);
  EXPECT_TRUE(kb.space.find_node(types::kConceptNode, "kept").valid());
}

TEST(Reader, DeepNestingIsAnErrorNotACrash) {
  Kb kb;
  std::string deep;
  for (int i = 0; i < 5000; ++i) deep += "(List ";
  deep += "(Concept \"x\")";
  for (int i = 0; i < 5000; ++i) deep += ")";
  Error e = kb.load_error(deep);
  EXPECT_NE(e.message.find("nested deeper"), std::string::npos);
}

TEST(Writer, OpenCogIndentedFormat) {
  Kb kb;
  Handle h = kb.atom(R"((Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "SnapRing2"))))");
  EXPECT_EQ(atomese::write_atom(kb.space, h, &kb.space),
            "(EvaluationLink\n"
            "  (PredicateNode \"on\")\n"
            "  (ListLink\n"
            "    (ConceptNode \"SnapRing1\")\n"
            "    (ConceptNode \"SnapRing2\")))");
}

TEST(Writer, RoundTripGivesTheSameAtoms) {
  Kb kb;
  kb.load(R"(
(Inheritance (stv 0.25 0.5) (Concept "a \"quoted\" name") (Concept "b"))
(Evaluation (Predicate "on") (List (Concept "x") (Number 2.5)))
(Set (Concept "c") (Concept "b") (Concept "a"))
(BindLink (VariableList (TypedVariable (Variable "$x") (Type "ConceptNode")))
  (And (Present (Inheritance (Variable "$x") (Concept "b"))) (Absent (Evaluation (Predicate "p") (Variable "$x"))))
  (Inheritance (Variable "$x") (Concept "c")))
)");
  std::string written = atomese::write_space(kb.space);
  Kb again;
  again.load(written);
  EXPECT_EQ(again.space.size(), kb.space.size());
  EXPECT_EQ(atomese::write_space(again.space), written);
  Handle inh = again.atom(R"((Inheritance (Concept "a \"quoted\" name") (Concept "b")))");
  EXPECT_EQ(again.space.tv(inh), (TruthValue{0.25, 0.5}));
}

}  // namespace
}  // namespace atomplan
