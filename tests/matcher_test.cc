#include <gtest/gtest.h>

#include "query/alpha.h"
#include "query/matcher.h"
#include "query/opencog_start.h"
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

// OpenCog judges an AlwaysLink per atom its search starts from
// (query/opencog_start.h): the groundings found from one atom are kept only
// if the AlwaysLink held for each of them.
TEST(Matcher, AlwaysHoldsForEveryGroundingOfOneStartingAtom) {
  Kb kb;
  kb.load(R"(
(Set (Concept "Tom") (Concept "Ann") (Concept "box"))
(Evaluation (Predicate "pair") (List (Concept "Tom") (Concept "Ann")))
(Evaluation (Predicate "pair") (List (Concept "Ann") (Concept "Tom")))
(Evaluation (Predicate "left-of") (List (Concept "Tom") (Concept "Ann")))
)");
  // Both orders of the one SetLink come from one starting atom: one of them
  // breaks the AlwaysLink, so neither is kept.
  Handle from_set = kb.atom(R"((cog-execute! (Get
      (VariableList (TypedVariable (Variable "$z") (Type "ConceptNode")) (TypedVariable (Variable "$c") (Type "ConceptNode")))
      (And (Set (Variable "$z") (Variable "$c") (Concept "box"))
           (Always (Evaluation (Predicate "left-of") (List (Variable "$z") (Variable "$c"))))))))");
  EXPECT_EQ(kb.arity(from_set), 0u) << kb.str(from_set);
  // Two EvaluationLinks are two starting atoms: the one the AlwaysLink holds for stays.
  Handle from_pairs = kb.atom(R"((cog-execute! (Get
      (VariableList (TypedVariable (Variable "$z") (Type "ConceptNode")) (TypedVariable (Variable "$c") (Type "ConceptNode")))
      (And (Evaluation (Predicate "pair") (List (Variable "$z") (Variable "$c")))
           (Always (Evaluation (Predicate "left-of") (List (Variable "$z") (Variable "$c"))))))))");
  EXPECT_EQ(from_pairs, kb.atom(R"((Set (List (Concept "Tom") (Concept "Ann"))))")) << kb.str(from_pairs);
}

// Without a constant, every atom of the start clause's type is a starting
// atom: both orders of one SetLink are again judged together.
TEST(Matcher, AlwaysWithoutAConstantIsJudgedPerAtomOfTheStartType) {
  Kb kb;
  kb.load(R"(
(Set (Concept "a") (Concept "b"))
(Inheritance (Concept "a") (Concept "b"))
)");
  Handle r = kb.atom(R"((cog-execute! (Get
      (VariableList (TypedVariable (Variable "$x") (Type "ConceptNode")) (TypedVariable (Variable "$y") (Type "ConceptNode")))
      (And (Set (Variable "$x") (Variable "$y")) (Always (Inheritance (Variable "$x") (Variable "$y")))))))");
  EXPECT_EQ(kb.arity(r), 0u) << kb.str(r);
}

// A ChoiceLink makes each alternative a start of its own; the starting atom
// of a grounding is the one its alternative was found at.
TEST(Matcher, AlwaysWithAChoiceIsJudgedPerAlternativesStartingAtom) {
  Kb kb;
  kb.load(R"(
(Inheritance (Concept "D") (Concept "block"))
(Inheritance (Concept "tray") (Concept "block"))
(Inheritance (Concept "Joe") (Concept "block"))
(Evaluation (Predicate "owns") (List (Concept "D") (Concept "Joe")))
(Evaluation (Predicate "owns") (List (Concept "tray") (Concept "Joe")))
(Evaluation (Predicate "owns") (List (Concept "tray") (Concept "cup")))
)");
  // From (List tray Joe) the search finds b = Joe and b = cup, and cup is no
  // block; from (List D Joe) only b = Joe.
  Handle r = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$b") (Variable "$y"))
      (And (Choice (Set (Variable "$y") (Concept "Joe") (Variable "$b"))
                   (Evaluation (Predicate "owns") (List (Variable "$y") (Concept "Joe"))))
           (Evaluation (Predicate "owns") (List (Variable "$y") (Variable "$b")))
           (Always (Inheritance (Variable "$b") (Concept "block")))))))");
  EXPECT_EQ(r, kb.atom(R"((Set (List (Concept "Joe") (Concept "D"))))")) << kb.str(r);
}

// The start is the constant with the fewest incoming links, in the link that
// holds it directly.
TEST(Matcher, OpenCogsSearchStartsAtTheThinnestConstant) {
  Kb kb;
  kb.load(R"(
(Evaluation (Predicate "on") (List (Concept "A") (Concept "rare")))
(Evaluation (Predicate "on") (List (Concept "A") (Concept "B")))
(Evaluation (Predicate "on") (List (Concept "B") (Concept "C")))
)");
  Handle body = kb.atom(R"((Evaluation (Predicate "on") (List (Variable "$x") (Concept "rare"))))");
  Result<query::Pattern> p = query::Pattern::compile(kb.space, Handle(), body);
  ASSERT_TRUE(p.ok()) << p.error().to_string();
  std::optional<query::SearchStart> start = query::opencog_search_start(kb.space, p.value(), body);
  ASSERT_TRUE(start.has_value());
  ASSERT_EQ(start->choices.size(), 1u);
  EXPECT_EQ(kb.str(start->choices[0].term), R"((ListLink (VariableNode "$x") (ConceptNode "rare")))");
  // Only the links the space holds count: deleted ones leave the incoming set.
  kb.load(R"(
(Member (Concept "a") (Concept "kit"))
(Member (Concept "b") (Concept "kit"))
(Member (Concept "c") (Concept "kit"))
(Member (Concept "d") (Concept "kit"))
(Evaluation (Predicate "pair") (List (Concept "a") (Concept "x")))
(Evaluation (Predicate "pair") (List (Concept "b") (Concept "y")))
(cog-delete! (Member (Concept "b") (Concept "kit")))
(cog-delete! (Member (Concept "c") (Concept "kit")))
(cog-delete! (Member (Concept "d") (Concept "kit")))
)");
  Handle two = kb.atom(R"((And (Evaluation (Predicate "pair") (List (Variable "$v") (Variable "$w")))
                               (Member (Variable "$v") (Concept "kit"))))");
  Result<query::Pattern> tp = query::Pattern::compile(kb.space, Handle(), two);
  ASSERT_TRUE(tp.ok()) << tp.error().to_string();
  std::optional<query::SearchStart> ts = query::opencog_search_start(kb.space, tp.value(), two);
  ASSERT_TRUE(ts.has_value());
  ASSERT_EQ(ts->choices.size(), 1u);
  EXPECT_EQ(kb.str(ts->choices[0].term), R"((MemberLink (VariableNode "$v") (ConceptNode "kit")))");
  // With no constant at all, the start is the clause of the type the space
  // holds fewest of (OpenCog explores every atom of it).
  Handle open = kb.atom(R"((And (Evaluation (Variable "$p") (Variable "$x")) (Member (Variable "$x") (Variable "$k"))))");
  Result<query::Pattern> q = query::Pattern::compile(kb.space, Handle(), open);
  ASSERT_TRUE(q.ok());
  std::optional<query::SearchStart> os = query::opencog_search_start(kb.space, q.value(), open);
  ASSERT_TRUE(os.has_value());
  ASSERT_EQ(os->choices.size(), 1u);
  EXPECT_EQ(kb.str(os->choices[0].term), R"((MemberLink (VariableNode "$x") (VariableNode "$k")))");
}

// OpenCog runs a rewrite as soon as it finds its grounding, and its search
// goes on in the changed space: a grounding it meets later no longer finds
// what an earlier DeleteLink removed, except the atom its search is exploring
// from and the groundings of one-variable clauses it remembers.
constexpr const char* kDeleteRewrite = R"((List (List (Variable "$x") (Variable "$y"))
                                               (Delete (Evaluation (Predicate "pair") (Set (Variable "$x") (Variable "$y"))))))";

TEST(Matcher, DeleteInARewriteKeepsTheAtomTheSearchExploresFrom) {
  Kb kb;
  kb.load(R"(
(Member (Concept "a") (Concept "kit"))
(Member (Concept "b") (Concept "kit"))
(Evaluation (Predicate "pair") (Set (Concept "a") (Concept "b")))
)");
  // "pair" is the thinnest constant: both groundings come from the one pair,
  // which the search holds while the first rewrite deletes it.
  Handle r = kb.atom(std::string(R"((cog-execute! (Bind (VariableList (Variable "$x") (Variable "$y"))
      (And (Member (Variable "$x") (Concept "kit")) (Member (Variable "$y") (Concept "kit"))
           (Evaluation (Predicate "pair") (Set (Variable "$x") (Variable "$y"))))
      )") + kDeleteRewrite + "))");
  EXPECT_EQ(kb.arity(r), 2u) << kb.str(r);
}

TEST(Matcher, DeleteInARewriteHidesTheAtomFromLaterNeighbourhoods) {
  Kb kb;
  kb.load(R"(
(Member (Concept "a") (Concept "kit"))
(Member (Concept "b") (Concept "kit"))
(Evaluation (Predicate "pair") (Set (Concept "a") (Concept "b")))
(Evaluation (Predicate "pair") (Set (Concept "c") (Concept "d")))
(Evaluation (Predicate "pair") (Set (Concept "e") (Concept "f")))
(Evaluation (Predicate "pair") (Set (Concept "g") (Concept "h")))
)");
  // Now "kit" is the thinnest: the search starts at (Member a kit), whose
  // grounding deletes the pair, so the one from (Member b kit) is not found.
  Handle r = kb.atom(std::string(R"((cog-execute! (Bind (VariableList (Variable "$x") (Variable "$y"))
      (And (Member (Variable "$x") (Concept "kit"))
           (Evaluation (Predicate "pair") (Set (Variable "$x") (Variable "$y"))))
      )") + kDeleteRewrite + "))");
  EXPECT_EQ(r, kb.atom(R"((Set (List (List (Concept "a") (Concept "b")))))")) << kb.str(r);
}

TEST(Matcher, DeleteInARewriteSparesAOneVariableClauseTheSearchRemembers) {
  Kb kb;
  kb.load(R"(
(Member (Concept "a") (Concept "kit"))
(Member (Concept "b") (Concept "kit"))
(Evaluation (Predicate "uses") (List (Concept "a") (Concept "h")))
(Evaluation (Predicate "uses") (List (Concept "b") (Concept "h")))
(Evaluation (Predicate "uses") (List (Concept "z1") (Concept "z2")))
(Evaluation (Predicate "uses") (List (Concept "z2") (Concept "z3")))
(Inheritance (Concept "h") (Concept "hub"))
(Inheritance (Concept "z1") (Concept "hub"))
(Inheritance (Concept "z2") (Concept "hub"))
(Inheritance (Concept "z3") (Concept "hub"))
)");
  // Both groundings need (Inheritance h hub), which the first deletes; the
  // second is found all the same: the clause of $y alone was grounded for h
  // already, and OpenCog does not look again.
  Handle r = kb.atom(R"((cog-execute! (Bind (VariableList (Variable "$x") (Variable "$y"))
      (And (Member (Variable "$x") (Concept "kit"))
           (Evaluation (Predicate "uses") (List (Variable "$x") (Variable "$y")))
           (Inheritance (Variable "$y") (Concept "hub")))
      (List (Variable "$x") (Delete (Inheritance (Variable "$y") (Concept "hub")))))))");
  EXPECT_EQ(r, kb.atom(R"((Set (List (Concept "a")) (List (Concept "b"))))")) << kb.str(r);
  EXPECT_FALSE(kb.space.find_link(types::kInheritanceLink, {kb.space.find_node(types::kConceptNode, "h"),
                                                            kb.space.find_node(types::kConceptNode, "hub")})
                   .valid());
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

// OpenCog searches for an AbsentLink that holds a variable no clause grounds,
// climbing from a grounded value through its incoming set; when the query's
// own link holds that value beside the variable, it meets the query's own
// atom there and takes it for a match. An AbsentLink with every variable
// grounded is looked up instead, and the query's own atom never counts.
TEST(Matcher, AbsentSearchMeetsTheQuerysOwnAtom) {
  Kb kb;
  kb.load(R"(
(Member (Concept "Tom") (Concept "kit"))
(Member (Concept "Ann") (Concept "kit"))
)");
  // (Set $y $a Tom) holds Tom: for $y = Tom the search meets it; not for $y = Ann.
  Handle r = kb.atom(R"((cog-execute! (Bind (VariableList (TypedVariable (Variable "$y") (Type "ConceptNode")) (Variable "$a"))
      (And (Member (Variable "$y") (Concept "kit")) (Absent (Set (Variable "$y") (Variable "$a") (Concept "Tom"))))
      (Variable "$y"))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "Ann")))")) << kb.str(r);
  // No variable of its own: looked up, and (Set Tom Tom) is no atom of the space.
  Handle g = kb.atom(R"((cog-execute! (Get (TypedVariable (Variable "$y") (Type "ConceptNode"))
      (And (Member (Variable "$y") (Concept "kit")) (Absent (Set (Variable "$y") (Concept "Tom")))))))");
  EXPECT_EQ(g, kb.atom(R"((Set (Concept "Tom") (Concept "Ann")))")) << kb.str(g);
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

// OpenCog's PutLink (query/put.h): each case fails under the rule of
// returning the substituted body as written.
TEST(Matcher, PutLinkInARewriteIsReduced) {
  Kb kb;
  kb.load(R"((Inheritance (Concept "ball") (Concept "object")))");
  Handle r = kb.atom(R"((cog-execute! (Bind (Variable "$x") (Inheritance (Variable "$x") (Concept "object"))
      (Put (Lambda (Variable "$p") (Evaluation (Predicate "near") (List (Variable "$x") (Variable "$p"))))
           (Set (Concept "E") (Concept "F"))))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Set (Evaluation (Predicate "near") (List (Concept "ball") (Concept "E")))
                                     (Evaluation (Predicate "near") (List (Concept "ball") (Concept "F"))))))"))
      << kb.str(r);
  // The substituted PutLink itself was never a member of the space: a query does not meet it.
  Handle own = kb.atom(R"((cog-execute! (Get (Variable "$v")
      (Evaluation (Predicate "near") (List (Concept "ball") (Variable "$v"))))))");
  EXPECT_EQ(own, kb.atom(R"((Set (Concept "E") (Concept "F")))")) << kb.str(own);
}

TEST(Matcher, PutLinkRunsTheQueryItBuilds) {
  Kb kb;
  kb.load(R"((Evaluation (Predicate "owns") (List (Concept "C") (Concept "cup"))))");
  Handle r = kb.atom(R"((cog-execute! (Put (Variable "$x")
      (Get (Variable "$y") (Evaluation (Predicate "owns") (List (Variable "$x") (Variable "$y"))))
      (Concept "C"))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "cup")))")) << kb.str(r);
}

TEST(Matcher, PutLinkOfAVariableKeepsTheLambda) {
  Kb kb;
  // OpenCog alpha-converts instead of substituting: the variable stays bound.
  Handle r = kb.atom(R"((cog-execute! (Put (Lambda (Variable "$a") (Inheritance (Variable "$a") (Concept "block")))
                                           (Variable "$a"))))");
  EXPECT_EQ(r, kb.atom(R"((Lambda (Variable "$a") (Inheritance (Variable "$a") (Concept "block"))))")) << kb.str(r);
  Handle two = kb.atom(R"((cog-execute! (Put (Lambda (VariableList (Variable "$a") (Variable "$b"))
                                                     (Evaluation (Predicate "on") (List (Variable "$a") (Variable "$b"))))
                                             (List (Concept "A") (Variable "$z")))))");
  EXPECT_EQ(kb.str(two), R"((LambdaLink (VariableNode "$z") (EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "A") (VariableNode "$z")))))");
}

TEST(Matcher, PutLinkReductionsAreBounded) {
  Kb kb;
  kb.load(R"((Inheritance (Put (Variable "$x") (Get (Variable "$y") (Inheritance (Variable "$y") (Concept "T"))))
                           (Concept "T")))");
  Error e = kb.load_error(
      R"((cog-execute! (Put (Variable "$x") (Get (Variable "$y") (Inheritance (Variable "$y") (Concept "T"))))))");
  EXPECT_NE(e.message.find("nest deeper"), std::string::npos) << e.message;
}

// Plain atoms under a connective, as OpenCog's crisp evaluation takes them.
TEST(Matcher, MemberLinkUnderAnOrLinkIsSetMembership) {
  Kb kb;
  kb.load(R"((Inheritance (Concept "bin") (Concept "obj"))
             (Inheritance (Concept "cup") (Concept "obj")))");
  Handle r = kb.atom(R"((cog-execute! (Get (Variable "$s") (And (Inheritance (Variable "$s") (Concept "obj"))
      (Or (Member (Variable "$s") (Set (Concept "cup") (Concept "pan"))) (Member (Variable "$s") (Concept "kit")))))))");
  EXPECT_EQ(r, kb.atom(R"((Set (Concept "cup")))")) << kb.str(r);
  // An EvaluationLink the space lacks has the default truth value: true.
  Handle e = kb.atom(R"((cog-execute! (Get (Variable "$s") (And (Inheritance (Variable "$s") (Concept "obj"))
      (Or (Evaluation (Predicate "clear") (Variable "$s")) (Member (Variable "$s") (Concept "kit")))))))");
  EXPECT_EQ(kb.arity(e), 2u) << kb.str(e);
}

TEST(Matcher, SequentialLinksAreEvaluatedInOrder) {
  Kb kb;
  kb.load(R"((Inheritance (Concept "A") (Concept "block")) (Inheritance (Concept "B") (Concept "block")))");
  Handle a = kb.atom(R"((cog-execute! (Get (Variable "$x") (And (Inheritance (Variable "$x") (Concept "block"))
      (SequentialAnd (Not (Equal (Variable "$x") (Concept "B"))) (Not (Equal (Variable "$x") (Concept "C"))))))))");
  EXPECT_EQ(a, kb.atom(R"((Set (Concept "A")))")) << kb.str(a);
  Handle o = kb.atom(R"((cog-execute! (Get (Variable "$x") (And (Inheritance (Variable "$x") (Concept "block"))
      (SequentialOr (Equal (Variable "$x") (Concept "B")) (Equal (Variable "$x") (Concept "C")))))))");
  EXPECT_EQ(o, kb.atom(R"((Set (Concept "B")))")) << kb.str(o);
}

// A search that starts from a ChoiceLink's alternatives finds nothing through
// an alternative without a constant.
TEST(Matcher, ChoiceStartsFindOnlyTheirNeighbourhoods) {
  Kb kb;
  kb.load(R"((Evaluation (Predicate "part-of") (List (Concept "bin") (Concept "D")))
             (Set (Concept "bin") (Concept "C")))");
  Handle r = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$x") (Variable "$y"))
      (And (Evaluation (Predicate "part-of") (List (Variable "$x") (Concept "D")))
           (Choice (Set (Variable "$x") (Variable "$y")) (Member (Variable "$y") (Concept "kit")))))))");
  EXPECT_EQ(kb.arity(r), 0u) << kb.str(r);
  // Once the alternative with the constant has a neighbourhood, its grounding is found.
  kb.load(R"((Member (Concept "C") (Concept "kit")))");
  Handle found = kb.atom(R"((cog-execute! (Get (VariableList (Variable "$x") (Variable "$y"))
      (And (Evaluation (Predicate "part-of") (List (Variable "$x") (Concept "D")))
           (Choice (Set (Variable "$x") (Variable "$y")) (Member (Variable "$y") (Concept "kit")))))))");
  EXPECT_EQ(found, kb.atom(R"((Set (List (Concept "bin") (Concept "C"))))")) << kb.str(found);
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
