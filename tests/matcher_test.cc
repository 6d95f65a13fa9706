#include <gtest/gtest.h>

#include "query/alpha.h"
#include "query/matcher.h"
#include "test_util.h"

namespace atomplan {
namespace {

using atomspace::Handle;
using testing::Kb;
namespace types = atomspace::types;

constexpr const char* kBlocks = R"(
(Evaluation (Predicate "on") (List (Concept "A") (Concept "B")))
(Evaluation (Predicate "on") (List (Concept "B") (Concept "table")))
(Evaluation (Predicate "on") (List (Concept "C") (Concept "table")))
(Evaluation (Predicate "clear") (List (Concept "A")))
(Evaluation (Predicate "clear") (List (Concept "C")))
(Inheritance (Concept "A") (Concept "object"))
(Inheritance (Concept "B") (Concept "object"))
(Inheritance (Concept "C") (Concept "object"))
)";

TEST(Matcher, JoinOfTwoClauses) {
  Kb kb;
  kb.load(kBlocks);
  Handle r = kb.atom(R"((cog-execute! (Get (VariableList (TypedVariable (Variable "$x") (Type "ConceptNode"))
                                                         (TypedVariable (Variable "$y") (Type "ConceptNode")))
     (And (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))
          (Evaluation (Predicate "clear") (List (Variable "$x")))))))");
  Handle expected = kb.atom(R"((Set (List (Concept "A") (Concept "B")) (List (Concept "C") (Concept "table"))))");
  EXPECT_EQ(r, expected) << atomese::write_atom(kb.space, r);
}

TEST(Matcher, BindLinkRewritesAndAddsResults) {
  Kb kb;
  kb.load(kBlocks);
  Handle r = kb.atom(R"((cog-execute! (Bind (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (Evaluation (Predicate "clear") (List (Variable "$x")))
      (Evaluation (Predicate "graspable") (List (Variable "$x"))))))");
  EXPECT_EQ(kb.arity(r), 2u);
  EXPECT_TRUE(kb.space.find_link(types::kEvaluationLink,
                                 {kb.space.find_node(types::kPredicateNode, "graspable"),
                                  kb.space.find_link(types::kListLink, {kb.space.find_node(types::kConceptNode, "C")})})
                  .valid());
}

TEST(Matcher, DeleteLinkInRewriteRemovesTheGroundedAtom) {
  Kb kb;
  kb.load(kBlocks);
  kb.value(R"((cog-execute! (Bind (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (Evaluation (Predicate "clear") (List (Variable "$x")))
      (Delete (Evaluation (Predicate "clear") (List (Variable "$x")))))))");
  Handle left = kb.atom(R"((cog-execute! (Get (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (Evaluation (Predicate "clear") (List (Variable "$x"))))))");
  EXPECT_EQ(kb.arity(left), 0u);
  EXPECT_TRUE(kb.space.find_node(types::kConceptNode, "A").valid());
}

// OpenCog's canonical order of undeclared variables (query/opencog_order.h):
// the order of the values in each result.
TEST(Matcher, UndeclaredVariablesComeInOpenCogsOrder) {
  Kb kb;
  kb.load(kBlocks);
  // By type: an EvaluationLink sorts before an InheritanceLink under the
  // AndLink, so $y (met first there) comes first, whatever the written order.
  Handle by_type = kb.atom(R"((cog-execute! (Get (And (Inheritance (Variable "$x") (Concept "object"))
      (Evaluation (Predicate "on") (List (Variable "$y") (Variable "$x")))))))");
  EXPECT_EQ(by_type, kb.atom(R"((Set (List (Concept "A") (Concept "B"))))"))
      << atomese::write_atom(kb.space, by_type);
  // Links of one type by their members, constant nodes in the order they were
  // made: "on" was made before "clear", so the "on" clause (and $b) comes first.
  Handle by_constant = kb.atom(R"((cog-execute! (Get (And (Evaluation (Predicate "clear") (List (Variable "$a")))
      (Evaluation (Predicate "on") (List (Variable "$b") (Concept "table")))))))");
  EXPECT_EQ(by_constant, kb.atom(R"((Set (List (Concept "B") (Concept "A")) (List (Concept "B") (Concept "C"))
                                       (List (Concept "C") (Concept "A")) (List (Concept "C") (Concept "C"))))"))
      << atomese::write_atom(kb.space, by_constant);
  // A declared VariableList keeps its written order.
  Handle declared = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$x") (Variable "$y"))
      (And (Inheritance (Variable "$x") (Concept "object"))
           (Evaluation (Predicate "on") (List (Variable "$y") (Variable "$x")))))))");
  EXPECT_EQ(declared, kb.atom(R"((Set (List (Concept "B") (Concept "A"))))"))
      << atomese::write_atom(kb.space, declared);
}

TEST(Matcher, AlphaEquivalentQueriesAreOneAtom) {
  Kb kb;
  kb.load(kBlocks);
  Handle first = kb.atom(R"((Get (VariableList (Variable "$x") (Variable "$y"))
      (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))))");
  Handle renamed = kb.atom(R"((Get (VariableList (Variable "$a") (Variable "$b"))
      (Evaluation (Predicate "on") (List (Variable "$a") (Variable "$b")))))");
  EXPECT_EQ(renamed, first);
  // The variables in the other order, or of another type, make another query.
  Handle swapped = kb.atom(R"((Get (VariableList (Variable "$b") (Variable "$a"))
      (Evaluation (Predicate "on") (List (Variable "$a") (Variable "$b")))))");
  Handle typed = kb.atom(R"((Get (VariableList (TypedVariable (Variable "$a") (Type "ConceptNode")) (Variable "$b"))
      (Evaluation (Predicate "on") (List (Variable "$a") (Variable "$b")))))");
  EXPECT_NE(swapped, first);
  EXPECT_NE(typed, first);
  EXPECT_NE(typed, swapped);
  // Undeclared variables: equivalent up to renaming, whatever the names' order.
  Handle undeclared = kb.atom(R"((Get (And (Inheritance (Variable "$p") (Concept "object"))
      (Evaluation (Predicate "clear") (List (Variable "$q"))))))");
  Handle undeclared_renamed = kb.atom(R"((Get (And (Evaluation (Predicate "clear") (List (Variable "$m")))
      (Inheritance (Variable "$n") (Concept "object")))))");
  EXPECT_EQ(undeclared_renamed, undeclared);
  EXPECT_FALSE(query::alpha_key(kb.space, kb.atom(R"((Concept "A"))")).has_value());
}

TEST(Matcher, AbsentRejectsGroundingsWhoseAtomExists) {
  Kb kb;
  kb.load(kBlocks);
  // Objects with nothing on them ($y only occurs in the AbsentLink: "there is no $y").
  Handle r = kb.atom(R"((cog-execute! (Bind (VariableList (TypedVariable (Variable "$x") (Type "ConceptNode")) (Variable "$y"))
     (And (Inheritance (Variable "$x") (Concept "object"))
          (Absent (Evaluation (Predicate "on") (List (Variable "$y") (Variable "$x")))))
     (Variable "$x"))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "A") (Concept "C")))")) << atomese::write_atom(kb.space, r);
}

TEST(Matcher, UndeclaredVariableIsAConstant) {
  Kb kb;
  kb.load(R"((Inheritance (Variable "$c") (Concept "thing")) (Inheritance (Concept "x") (Concept "thing")))");
  Handle r = kb.atom(R"((cog-execute! (Get (Variable "$d") (Inheritance (Variable "$c") (Variable "$d")))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "thing")))"));
}

TEST(Matcher, TypedVariablesMatchExactlyTheNamedType) {
  Kb kb;
  kb.load(R"((List (Concept "a")) (List (Predicate "p")) (List (Number 1)))");
  Handle r = kb.atom(R"((cog-execute! (Get (TypedVariable (Variable "$x") (TypeChoice (Type "ConceptNode") (Type "NumberNode")))
     (List (Variable "$x")))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "a") (Number 1)))"));
  Handle none = kb.atom(R"((cog-execute! (Get (TypedVariable (Variable "$x") (Type "Node")) (List (Variable "$x")))))");
  EXPECT_EQ(kb.arity(none), 0u);  // no atom is exactly of the abstract type Node
}

TEST(Matcher, UnorderedLinksMatchInEveryOrder) {
  Kb kb;
  kb.load(R"((Set (Concept "a") (Concept "b")))");
  Handle r = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$x") (Variable "$y")) (Present (Set (Variable "$x") (Variable "$y"))))))");
  EXPECT_EQ(kb.arity(r), 2u);  // (a b) and (b a)
}

TEST(Matcher, EqualityAndGreaterThanAreEvaluated) {
  Kb kb;
  kb.load(R"(
(Evaluation (Predicate "age") (List (Concept "ann") (Number 30)))
(Evaluation (Predicate "age") (List (Concept "bob") (Number 20)))
)");
  Handle older = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$p") (Variable "$q") (TypedVariable (Variable "$a") (Type "NumberNode")) (TypedVariable (Variable "$b") (Type "NumberNode")))
     (And (Evaluation (Predicate "age") (List (Variable "$p") (Variable "$a")))
          (Evaluation (Predicate "age") (List (Variable "$q") (Variable "$b")))
          (GreaterThan (Variable "$a") (Variable "$b"))))))");
  EXPECT_EQ(kb.arity(older), 1u);
  Handle distinct = kb.atom(R"((cog-execute! (Get (VariableList (TypedVariable (Variable "$p") (Type "ConceptNode")) (TypedVariable (Variable "$q") (Type "ConceptNode")) (Variable "$a") (Variable "$b"))
     (And (Evaluation (Predicate "age") (List (Variable "$p") (Variable "$a")))
          (Evaluation (Predicate "age") (List (Variable "$q") (Variable "$b")))
          (Not (Equal (Variable "$p") (Variable "$q")))))))");
  EXPECT_EQ(kb.arity(distinct), 2u);
}

TEST(Matcher, WithParametersBindsVariablesInAdvance) {
  Kb kb;
  kb.load(kBlocks);
  Handle body = kb.atom(R"((And (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))
                               (Evaluation (Predicate "clear") (List (Variable "$x")))))");
  Handle decl = kb.atom(R"((VariableList (TypedVariable (Variable "$x") (Type "ConceptNode")) (TypedVariable (Variable "$y") (Type "ConceptNode"))))");
  auto p = query::Pattern::compile(kb.space, decl, body);
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto all = query::find_groundings(kb.space, p.value());
  EXPECT_EQ(all.size(), 2u);
  std::vector<Handle> pre = {kb.space.find_node(types::kConceptNode, "C"), Handle()};
  auto some = query::find_groundings(kb.space, p.value(), pre);
  ASSERT_EQ(some.size(), 1u);
  EXPECT_EQ(kb.space.name(some[0].values[1]), "table");
  std::vector<Handle> wrong = {kb.space.find_node(types::kConceptNode, "B"), Handle()};
  EXPECT_TRUE(query::find_groundings(kb.space, p.value(), wrong).empty());
}

// OpenCog's surprise, kept: reading a query adds its constant clauses to the
// space, so in the query's own space they always hold.
TEST(Matcher, ConstantClauseIsSatisfiedByTheQueryItself) {
  Kb kb;
  kb.load(kBlocks);
  Handle r = kb.atom(R"((cog-execute! (Get (Variable "$x") (And (Evaluation (Predicate "clear") (List (Concept "B")))
                                                                  (Evaluation (Predicate "clear") (List (Variable "$x")))))))");
  EXPECT_EQ(kb.arity(r), 3u);  // A, C, and B, whose clear(B) the query itself brought in
}

// On a view that does not hold them, constant clauses must be present.
TEST(Matcher, ConstantClauseMustBePresentInTheView) {
  auto root = std::make_shared<atomspace::AtomSpace>();
  atomese::Evaluator ev(*root, testing::executor());
  ASSERT_TRUE(ev.load_string(kBlocks).ok());
  Handle body = ev.eval_string(R"((And (Evaluation (Predicate "clear") (List (Concept "B")))
                                       (Evaluation (Predicate "clear") (List (Variable "$x")))))").value().atom;
  Handle clear_b = root->outgoing(body)[0];
  if (root->type(root->outgoing(clear_b)[1]) != types::kListLink ||
      root->name(root->outgoing(root->outgoing(clear_b)[1])[0]) != "B") {
    clear_b = root->outgoing(body)[1];
  }
  auto frame = atomspace::AtomSpace::make_frame(root);
  ASSERT_TRUE(frame->remove(clear_b, true));  // takes the query's AndLink out of the frame too
  auto p = query::Pattern::compile(*root, Handle(), body);
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(query::find_groundings(*frame, p.value()).empty());
  EXPECT_EQ(query::find_groundings(*root, p.value()).size(), 3u);
}

TEST(Matcher, ResultsAreDeterministic) {
  Kb a, b;
  a.load(kBlocks);
  b.load(kBlocks);
  const char* q = R"((Bind (VariableList (Variable "$x") (Variable "$y")) (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y"))) (List (Variable "$y") (Variable "$x"))))";
  EXPECT_EQ(atomese::write_atom(a.space, a.atom(std::string("(cog-execute! ") + q + ")")),
            atomese::write_atom(b.space, b.atom(std::string("(cog-execute! ") + q + ")")));
}

TEST(Matcher, GlobsMatchSequences) {
  Kb kb;
  kb.load(R"((List (Concept "start") (Concept "a") (Concept "b") (Concept "end")))");
  Handle r = kb.atom(R"((cog-execute! (Get (Glob "$g") (List (Concept "start") (Glob "$g") (Concept "end")))))");
  EXPECT_EQ(r, kb.atom(R"((Set (List (Concept "a") (Concept "b"))))"));
}

TEST(Matcher, PutLinkSubstitutes) {
  Kb kb;
  Handle r = kb.atom(R"((cog-execute! (Put (Inheritance (Variable "$x") (Concept "robot")) (Set (Concept "r1") (Concept "r2")))))");
  EXPECT_EQ(kb.arity(r), 2u);
  EXPECT_TRUE(kb.space.find_link(types::kInheritanceLink, {kb.space.find_node(types::kConceptNode, "r1"),
                                                           kb.space.find_node(types::kConceptNode, "robot")})
                  .valid());
  kb.value(R"((cog-execute! (Put (Delete (Inheritance (Variable "$x") (Concept "robot"))) (Concept "r1"))))");
  EXPECT_FALSE(kb.space.find_link(types::kInheritanceLink, {kb.space.find_node(types::kConceptNode, "r1"),
                                                            kb.space.find_node(types::kConceptNode, "robot")})
                   .valid());
}

TEST(Matcher, UnsupportedGroundedPredicateIsAClearError) {
  Kb kb;
  Result<atomspace::Value> r = kb.eval.eval_string(
      R"((cog-execute! (Get (Variable "$x") (And (List (Variable "$x")) (Evaluation (GroundedPredicate "scm:foo") (List (Variable "$x")))))))",
      "q.scm");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("GroundedPredicateNode"), std::string::npos);
  EXPECT_EQ(r.error().line, 1);
}

TEST(Matcher, SearchOnAFrameSeesOnlyTheFrame) {
  auto root = std::make_shared<atomspace::AtomSpace>();
  atomese::Evaluator ev(*root, testing::executor());
  ASSERT_TRUE(ev.load_string(kBlocks).ok());
  Handle clear_a = root->find_link(types::kEvaluationLink, {root->find_node(types::kPredicateNode, "clear"),
                                                            root->find_link(types::kListLink, {root->find_node(types::kConceptNode, "A")})});
  ASSERT_TRUE(clear_a.valid());
  auto frame = atomspace::AtomSpace::make_frame(root);
  frame->remove(clear_a);
  Handle body = ev.eval_string(R"((Evaluation (Predicate "clear") (List (Variable "$x"))))").value().atom;
  Handle decl = ev.eval_string(R"((TypedVariable (Variable "$x") (Type "ConceptNode")))").value().atom;
  auto p = query::Pattern::compile(*frame, decl, body);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(query::find_groundings(*frame, p.value()).size(), 1u);
  EXPECT_EQ(query::find_groundings(*root, p.value()).size(), 2u);
}

}  // namespace
}  // namespace atomplan
