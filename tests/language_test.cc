// English in: a table of sentences (every shape, with names other than the
// paper's) and what they must mean; sentences that must be refused; the
// dialogue's contradictions, corrections and undo; answers from the
// knowledge base.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "facts/ordered.h"
#include "language/dialogue.h"
#include "language/explain.h"
#include "language/english.h"
#include "language/link_parser.h"

namespace atomplan::language {
namespace {

LinkParser& parser() {
  static std::unique_ptr<LinkParser> p = [] {
    auto r = LinkParser::open();
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r.value()) : nullptr;
  }();
  return *p;
}

using K = SentenceKind;
struct Case {
  const char* sentence;
  K kind;
  std::vector<Fact> facts;
};

class Sentences : public ::testing::TestWithParam<Case> {};

TEST_P(Sentences, MeanWhatTheySay) {
  const Case& c = GetParam();
  Interpreter in(parser());
  in.set_known_names({"BlueCrate", "workbench", "object", "fixed-object"});
  Interpretation r = in.interpret(c.sentence);
  EXPECT_EQ(to_string(r.kind), to_string(c.kind)) << c.sentence << ": " << r.error;
  EXPECT_EQ(r.facts, c.facts) << c.sentence;
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, Sentences,
    ::testing::Values(
        Case{"Gear7 is on Shaft2.", K::kFact, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"Gear7 is in the BlueCrate.", K::kFact, {{"on", {"Gear7", "BlueCrate"}}}},
        Case{"Gear7 is in the blue crate.", K::kFact, {{"on", {"Gear7", "BlueCrate"}}}},  // a known name
        Case{"Gear7 is on top of Shaft2.", K::kFact, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"Shaft2 is under Gear7.", K::kFact, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"The workbench is a fixed-object.", K::kFact, {{"is-a", {"workbench", "fixed-object"}}}},
        Case{"The BlueCrate is a fixed object.", K::kFact, {{"is-a", {"BlueCrate", "fixed-object"}}}},
        Case{"Gear7 is an object.", K::kFact, {{"is-a", {"Gear7", "object"}}}},
        Case{"Gear7, Shaft2 and Nut5 are objects.", K::kFact,
             {{"is-a", {"Gear7", "object"}}, {"is-a", {"Shaft2", "object"}}, {"is-a", {"Nut5", "object"}}}},
        Case{"The robot is holding Nut5.", K::kFact, {{"in-hand", {"Nut5"}}}},
        Case{"The robot holds Nut5.", K::kFact, {{"in-hand", {"Nut5"}}}},
        Case{"The gripper is empty.", K::kFact, {{"hand-free", {}}}},
        Case{"Nut5 is clear.", K::kFact, {{"clear", {"Nut5"}}}},
        Case{"Gear7 and Nut5 are on the workbench.", K::kFact,
             {{"on", {"Gear7", "workbench"}}, {"on", {"Nut5", "workbench"}}}},
        Case{"Gear7 is on Shaft2 and Nut5 is on Gear7.", K::kFact,
             {{"on", {"Gear7", "Shaft2"}}, {"on", {"Nut5", "Gear7"}}}},
        Case{"Gear7 is not on Shaft2.", K::kRetraction, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"Put Gear7 on Shaft2.", K::kGoal, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"Stack Nut5 on Gear7.", K::kGoal, {{"on", {"Nut5", "Gear7"}}}},
        Case{"Place Nut5 onto the workbench.", K::kGoal, {{"on", {"Nut5", "workbench"}}}},
        Case{"Move Gear7 to the workbench.", K::kGoal, {{"on", {"Gear7", "workbench"}}}},
        Case{"Move Gear7 from the BlueCrate to the workbench.", K::kGoal, {{"on", {"Gear7", "workbench"}}}},
        Case{"Pick up Nut5.", K::kGoal, {{"in-hand", {"Nut5"}}}},
        Case{"I want Gear7 on Shaft2.", K::kGoal, {{"on", {"Gear7", "Shaft2"}}}},
        Case{"Where is Gear7?", K::kQuestion, {}},
        Case{"What is on Shaft2?", K::kQuestion, {}},
        Case{"Is Gear7 on Shaft2?", K::kQuestion, {}},
        Case{"What is the robot holding?", K::kQuestion, {}},
        Case{"Which objects are in the BlueCrate?", K::kQuestion, {}},
        // Refused: no parse, or no rule explains every word.
        Case{"Flurble the wug.", K::kUnknown, {}},
        Case{"Colorless green ideas sleep furiously.", K::kUnknown, {}},
        Case{"Gear7 is on.", K::kUnknown, {}},
        Case{"Gear7 is on Shaft2 because of gravity.", K::kUnknown, {}},
        Case{"Paint Gear7 red.", K::kUnknown, {}},
        Case{"Gear7 on Shaft2.", K::kUnknown, {}}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string name = std::to_string(p.index) + "_";
      for (const char* c = p.param.sentence; *c; ++c) {
        if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
      }
      return name;
    });

TEST(Questions, AreParsedIntoTheirShape) {
  Interpreter in(parser());
  auto q = [&](const char* s) { return in.interpret(s).question; };
  ASSERT_TRUE(q("Where is Gear7?"));
  EXPECT_EQ(q("Where is Gear7?")->type, Question::Type::kWhere);
  EXPECT_EQ(q("Where is Gear7?")->args, std::vector<std::string>{"Gear7"});
  EXPECT_EQ(q("Is Gear7 on Shaft2?")->args, (std::vector<std::string>{"Gear7", "Shaft2"}));
  EXPECT_EQ(q("Which objects are in the BlueCrate?")->args, (std::vector<std::string>{"object", "BlueCrate"}));
  EXPECT_EQ(q("What is the robot holding?")->type, Question::Type::kHolding);
}

TEST(Sentences, SplitAfterEndMarksAndLines) {
  EXPECT_EQ(split_sentences("A is on B. Where is C? Put D on E!\nF is clear"),
            (std::vector<std::string>{"A is on B.", "Where is C?", "Put D on E!", "F is clear"}));
  EXPECT_TRUE(split_sentences("  \n ").empty());
}

TEST(Sentences, DeclarativesAreGoalsWhenAskedTo) {
  Interpreter in(parser());
  Interpretation r = in.interpret("Gear7 is on the workbench.", true);
  EXPECT_EQ(r.kind, K::kGoal);
  EXPECT_EQ(r.facts, (std::vector<Fact>{{"on", {"Gear7", "workbench"}}}));
}

struct Session {
  Interpreter in{parser()};
  Dialogue d{in};
  std::string say(const std::string& s) {
    auto replies = d.tell_text(s);
    return replies.empty() ? "" : replies.back().text;
  }
};

TEST(Dialogue, ContradictionsNameTheEarlierSentenceAndChangeNothing) {
  Session s;
  s.say("Gear7, Shaft2 and Nut5 are objects. The BlueCrate is a fixed object.");
  s.say("Gear7 is on Shaft2.");
  const auto before = s.d.facts();
  std::string r = s.say("Gear7 is on the BlueCrate.");
  EXPECT_NE(r.find("Gear7 is already on Shaft2"), std::string::npos) << r;
  EXPECT_NE(r.find("you said: \"Gear7 is on Shaft2.\""), std::string::npos) << r;
  EXPECT_EQ(s.d.facts(), before);
  EXPECT_NE(s.say("Nut5 is on Nut5.").find("cannot be on itself"), std::string::npos);
  EXPECT_NE(s.say("Shaft2 is on Gear7.").find("cycle"), std::string::npos);
  EXPECT_NE(s.say("Nut5 is on Shaft2.").find("already on Shaft2"), std::string::npos);  // one object on an object
  s.say("The robot is holding Nut5.");
  EXPECT_NE(s.say("The robot holds Bolt1.").find("already holding Nut5"), std::string::npos);
  EXPECT_NE(s.say("The gripper is empty.").find("holding Nut5"), std::string::npos);
  Session t;
  t.say("The BlueCrate is a fixed object.");
  EXPECT_NE(t.say("The robot is holding the BlueCrate.").find("fixed object"), std::string::npos);
  EXPECT_NE(t.say("The BlueCrate is an object.").find("fixed object"), std::string::npos);
  EXPECT_EQ(s.d.facts().size(), before.size() + 1);  // only the held nut was added
}

TEST(Dialogue, CorrectionsUndoAndTheClosedWorld) {
  Session s;
  s.say("Gear7 and Shaft2 are objects. The workbench is a fixed-object.");
  s.say("Shaft2 is on the workbench. Gear7 is on Shaft2.");
  EXPECT_EQ(s.say("Gear7 is not on Shaft2."), "Noted: no longer on(Gear7, Shaft2).");
  EXPECT_EQ(s.say("Gear7 is not on Shaft2."), "I did not know that; nothing changed.");
  EXPECT_TRUE(s.d.undo());
  EXPECT_EQ(s.say("Is Gear7 on Shaft2?"), "Yes.");
  // Completed: the top of the stack is clear, the one below is not; the hand is free.
  std::vector<Fact> all = s.d.completed_facts();
  auto has = [&](const Fact& f) { return std::find(all.begin(), all.end(), f) != all.end(); };
  EXPECT_TRUE(has({"clear", {"Gear7"}}));
  EXPECT_FALSE(has({"clear", {"Shaft2"}}));
  EXPECT_TRUE(has({"hand-free", {}}));
  EXPECT_TRUE(has({"is-a", {"robot", "robot"}}));
  const std::size_t n = s.d.facts().size();
  EXPECT_NE(s.say("Flurble the wug.").find("I did not understand"), std::string::npos);
  EXPECT_EQ(s.d.facts().size(), n);  // nothing stored from what was not understood
}

TEST(Dialogue, QuestionsAreAnsweredFromTheKnowledgeBase) {
  Session s;
  s.say("Gear7, Shaft2 and Nut5 are objects. The BlueCrate and the workbench are fixed objects.");
  s.say("Shaft2 and Nut5 are in the BlueCrate. Gear7 is on Shaft2.");
  EXPECT_EQ(s.say("Where is Gear7?"), "Gear7 is on Shaft2.");
  EXPECT_EQ(s.say("What is on Shaft2?"), "Gear7 is on Shaft2.");
  EXPECT_EQ(s.say("What is on Gear7?"), "Nothing is on Gear7.");
  EXPECT_EQ(s.say("Is Gear7 on Nut5?"), "No: Gear7 is on Shaft2.");
  // Fixed objects are said as a person says them, with the preposition of
  // their kind: in a crate, on the workbench.
  EXPECT_EQ(s.say("Which objects are in the blue crate?"), "Nut5 and Shaft2 are in the blue crate.");
  EXPECT_EQ(s.say("Where is Nut5?"), "Nut5 is in the blue crate.");
  EXPECT_EQ(s.say("Is Nut5 on the workbench?"), "No: Nut5 is in the blue crate.");
  EXPECT_EQ(s.say("What is on the workbench?"), "Nothing is on the workbench.");
  EXPECT_EQ(s.say("What is the robot holding?"), "The robot is holding nothing.");
  EXPECT_EQ(s.say("Where is Bolt9?"), "I do not know where Bolt9 is.");
  s.say("The red gear is an object. The red gear is on the workbench.");
  EXPECT_EQ(s.say("Where is the red gear?"), "The red gear is on the workbench.");
  // About several objects at once.
  EXPECT_EQ(s.say("Are Shaft2 and Nut5 in the blue crate?"),
            "Yes. Shaft2 is in the blue crate. Nut5 is in the blue crate.");
  EXPECT_EQ(s.say("Are Shaft2, Nut5 and Gear7 in the blue crate?"),
            "No. Shaft2 is in the blue crate. Nut5 is in the blue crate. Gear7 is on Shaft2.");
  EXPECT_EQ(s.say("Where are Gear7 and the red gear?"), "Gear7 is on Shaft2. The red gear is on the workbench.");
  // Held, asked of the hand: never a thing called "gripper" that Gear7 is on.
  EXPECT_EQ(s.say("Is Gear7 in the gripper?"), "No: the robot is holding nothing.");
  s.say("Gear7 is not on Shaft2. The robot is holding Gear7.");
  EXPECT_EQ(s.say("Is the robot holding Gear7?"), "Yes.");
  EXPECT_EQ(s.say("Does the robot have Shaft2?"), "No: the robot is holding Gear7.");
  EXPECT_EQ(s.say("Where is Gear7?"), "The robot is holding Gear7.");
  EXPECT_EQ(s.say("Are Gear7 and Shaft2 in the gripper?"), "No. The robot is holding Gear7. Shaft2 is in the blue crate.");
}

TEST(Dialogue, SpokenNames) {
  EXPECT_EQ(spoken_name("RedBin", true), "the red bin");
  EXPECT_EQ(spoken_name("workbench", true), "the workbench");
  EXPECT_EQ(spoken_name("red-gear", false), "the red gear");
  EXPECT_EQ(spoken_name("SnapRing1", false), "SnapRing1");
  EXPECT_EQ(spoken_name("Tray4", true), "Tray4");
  EXPECT_EQ(spoken_name("BoltA", false), "BoltA");
}

TEST(Dialogue, GoalsAccumulateAndSaveAsAtomese) {
  Session s;
  s.say("Gear7 and Shaft2 are objects.");
  EXPECT_EQ(s.say("Put Gear7 on Shaft2."), "Goal: on(Gear7, Shaft2).");
  EXPECT_EQ(s.say("Put Gear7 on Shaft2."), "That is already part of the goal.");
  EXPECT_EQ(s.d.goal(), (std::vector<Fact>{{"on", {"Gear7", "Shaft2"}}}));
  // A goal that contradicts a goal fact changes the goal; undo changes it back.
  s.say("Nut5 is an object. The workbench is a fixed-object.");
  EXPECT_EQ(s.say("Put Nut5 on the workbench."), "Goal: on(Nut5, workbench).");
  EXPECT_EQ(s.say("Put Gear7 on the workbench."), "Goal changed: on(Gear7, workbench) instead of on(Gear7, Shaft2).");
  EXPECT_EQ(s.d.goal(), (std::vector<Fact>{{"on", {"Nut5", "workbench"}}, {"on", {"Gear7", "workbench"}}}));
  EXPECT_TRUE(s.d.undo());
  EXPECT_EQ(s.d.goal(), (std::vector<Fact>{{"on", {"Gear7", "Shaft2"}}, {"on", {"Nut5", "workbench"}}}));
  const std::string a = s.d.to_atomese();
  EXPECT_NE(a.find("(DefinedPredicateNode \"goal\")"), std::string::npos);
  EXPECT_NE(a.find("(ConceptNode \"Gear7\")"), std::string::npos);
}

TEST(Facts, AtomsRoundTrip) {
  atomspace::AtomSpace kb;
  for (const Fact& f : std::vector<Fact>{{"on", {"a", "b"}}, {"is-a", {"a", "object"}}, {"in-hand", {"a"}},
                                         {"clear", {"b"}}, {"hand-free", {}}}) {
    atomspace::Handle h = fact_atom(kb, f);
    ASSERT_TRUE(h);
    auto back = atom_fact(kb, h);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, f);
  }
}

}  // namespace
}  // namespace atomplan::language

namespace atomplan::language {
namespace {

// Why a step: the goal it serves, or the later step that needs what it makes
// true, on the paper's plan and on two other tasks.
TEST(Dialogue, AGoalThatCanNeverHoldIsRefusedWithItsReason) {
  Session s;
  s.say("Cup1 is an object. The table is a fixed-object. Cup1 is on the table.");
  EXPECT_EQ(s.say("Put the table on Cup1."),
            "That goal can never hold: table is a fixed object, which rests on nothing (you said: \"The table is a "
            "fixed-object.\"). Nothing changed.");
  EXPECT_NE(s.say("Pick up the table.").find("which cannot be held"), std::string::npos);
  EXPECT_NE(s.say("Put Cup1 on Cup1.").find("That goal can never hold: Cup1 cannot be on itself"), std::string::npos);
  EXPECT_TRUE(s.d.goal().empty());
}

TEST(Dialogue, AnOrderedRequestKeepsItsStepsInTurn) {
  Session s;
  s.say("A, B and C are objects. The workbench is a fixed-object.");
  s.say("A is on B. B is on the workbench. C is on the workbench.");
  // The first step's fact gives way to the second's in the final goal, but
  // is reached first.
  EXPECT_EQ(s.say("Put A on the workbench and then put A on C."),
            "Goal, in this order: on(A, workbench); then on(A, C).");
  using Goals = std::vector<std::vector<Fact>>;
  EXPECT_EQ(s.d.goal_steps(), (Goals{{{"on", {"A", "workbench"}}}, {{"on", {"A", "C"}}}}));
  EXPECT_EQ(s.d.goal(), (std::vector<Fact>{{"on", {"A", "C"}}}));
  EXPECT_TRUE(s.d.undo());
  EXPECT_TRUE(s.d.goal_steps().empty());
  // "Then ..." continues the sentence before it: what came before is kept.
  auto replies = s.d.tell_text("Put C on B. Then put A on C.");
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[1].text, "Goal, after what comes before it: on(A, C).");
  EXPECT_EQ(s.d.goal_steps(), (Goals{{{"on", {"C", "B"}}}, {{"on", {"C", "B"}}, {"on", {"A", "C"}}}}));
  // Undo takes the whole input back, its order too.
  EXPECT_TRUE(s.d.undo());
  EXPECT_TRUE(s.d.goal_steps().empty());
  // A refused input changes nothing, not the order either.
  s.say("First put C on B, then put A on C.");
  const Goals before = s.d.goal_steps();
  EXPECT_NE(s.say("Put B on C. Then put A on A.").find("Sentence 2 of 2"), std::string::npos);
  EXPECT_EQ(s.d.goal_steps(), before);
  // A goal not told (one given to plan) is read the same way.
  std::string why;
  Interpreter in(parser());
  in.set_known_names({"A", "B", "C", "workbench"});
  const Goals given = Dialogue::ordered_goal(in.interpret_text("First put A on C, then put A on B.", true), why);
  EXPECT_EQ(why, "");
  EXPECT_EQ(given, (Goals{{{"on", {"A", "C"}}}, {{"on", {"A", "B"}}}}));
  // A step that is not something to do is refused.
  EXPECT_EQ(in.interpret("First put A on C, then A is heavy.").kind, SentenceKind::kUnknown);
}

TEST(Facts, AnOrderedGoalIsPlannedStepByStep) {
  const std::string domain = std::string(ATOMPLAN_SOURCE_DIR) + "/domains/manipulation.scm";
  std::vector<Fact> facts = {{"is-a", {"A", "object"}},     {"is-a", {"B", "object"}},
                             {"is-a", {"C", "object"}},     {"is-a", {"workbench", "fixed-object"}},
                             {"is-a", {"robot", "robot"}},  {"on", {"A", "workbench"}},
                             {"on", {"B", "workbench"}},    {"on", {"C", "workbench"}},
                             {"clear", {"A"}},              {"clear", {"B"}},
                             {"clear", {"C"}},              {"hand-free", {}}};
  const std::vector<std::vector<Fact>> goals = {
      {{"on", {"A", "C"}}}, {{"on", {"A", "B"}}}, {{"on", {"A", "B"}}, {"on", {"B", "C"}}}};
  auto parts = facts::plan_in_order(domain, facts, goals, [](const planner::Task& t) {
    planner::PlanRequest r;
    r.seconds = 30;
    return planner::plan(t, r);
  });
  ASSERT_TRUE(parts.ok()) << parts.error().message;
  ASSERT_EQ(parts->size(), 3u);
  std::vector<Fact> now = facts;
  for (std::size_t k = 0; k < parts->size(); ++k) {
    const facts::StepPlan& part = (*parts)[k];
    ASSERT_TRUE(part.result.solved()) << "part " << k + 1;
    EXPECT_FALSE(part.result.plan.empty()) << "part " << k + 1;
    // Each part ends where its own goal holds, and the next starts there.
    now = facts::facts_after(*part.task, now, part.result.plan);
    for (const Fact& f : goals[k]) EXPECT_NE(std::find(now.begin(), now.end(), f), now.end()) << f.to_string();
  }
  // What no action changes stays; the moved block is no longer where it was.
  EXPECT_NE(std::find(now.begin(), now.end(), Fact{"is-a", {"A", "object"}}), now.end());
  EXPECT_EQ(std::find(now.begin(), now.end(), Fact{"on", {"A", "C"}}), now.end());
  EXPECT_EQ(std::find(now.begin(), now.end(), Fact{"on", {"B", "workbench"}}), now.end());
  // A part that cannot be planned ends the sequence with its reason.
  auto stuck = facts::plan_in_order(domain, facts, {{{"on", {"A", "B"}}}, {{"on", {"workbench", "A"}}}},
                                    [](const planner::Task& t) { return planner::plan(t, planner::PlanRequest{}); });
  ASSERT_TRUE(stuck.ok());
  ASSERT_EQ(stuck->size(), 2u);
  EXPECT_TRUE((*stuck)[0].result.solved());
  EXPECT_FALSE((*stuck)[1].result.solved());
}

TEST(Explain, StepsByTheirCausalLinks) {
  const std::vector<Fact> goal = {{"on", {"SnapRing1", "workbench"}},       {"on", {"BearingSleeve1", "SnapRing1"}},
                                  {"on", {"RecirculatingBallSleeve", "BearingSleeve1"}},
                                  {"on", {"BearingSleeve2", "RecirculatingBallSleeve"}},
                                  {"on", {"SnapRing2", "BearingSleeve2"}}};
  const std::vector<PlanStep> paper = {{"unstack", {"SnapRing1", "SnapRing2"}},
                                       {"place", {"SnapRing1", "workbench"}},
                                       {"unstack", {"BearingSleeve1", "BearingSleeve2"}},
                                       {"stack", {"BearingSleeve1", "SnapRing1"}},
                                       {"pickup", {"RecirculatingBallSleeve", "GreenBin"}},
                                       {"stack", {"RecirculatingBallSleeve", "BearingSleeve1"}},
                                       {"pickup", {"BearingSleeve2", "BlueBin"}},
                                       {"stack", {"BearingSleeve2", "RecirculatingBallSleeve"}},
                                       {"pickup", {"SnapRing2", "RedBin"}},
                                       {"stack", {"SnapRing2", "BearingSleeve2"}}};
  auto fixed = [](const std::string& n) { return n == "workbench" || n.find("Bin") != std::string::npos; };
  EXPECT_EQ(why_step(paper, 0, goal, fixed), "To clear SnapRing2, which must go on BearingSleeve2.");
  EXPECT_EQ(why_step(paper, 1, goal, fixed), "To have SnapRing1 on the workbench, as the goal says.");
  EXPECT_EQ(why_step(paper, 4, goal, fixed), "To put RecirculatingBallSleeve on BearingSleeve1, as the goal says.");
  EXPECT_EQ(asked_step(paper, "Why did you unstack SnapRing1?"), 0u);
  EXPECT_EQ(asked_step(paper, "Why take SnapRing2 out of the red bin?"), 8u);
  EXPECT_EQ(asked_step(paper, "Why?"), 0u);
  EXPECT_EQ(asked_step(paper, "Why did you unstack Gear9?"), paper.size());

  // Two cubes swapped: the top one is set aside so that the other can be taken.
  const std::vector<PlanStep> swap = {{"unstack", {"Cube1", "Cube2"}}, {"place", {"Cube1", "table"}},
                                      {"pickup", {"Cube2", "table"}}, {"stack", {"Cube2", "Cube1"}}};
  const std::vector<Fact> swapped = {{"on", {"Cube2", "Cube1"}}};
  auto table = [](const std::string& n) { return n == "table"; };
  EXPECT_EQ(why_step(swap, 0, swapped, table), "To clear Cube2, which must go on Cube1.");
  EXPECT_EQ(why_step(swap, 1, swapped, table), "To clear Cube1, on which Cube2 must go.");
  EXPECT_EQ(why_step(swap, 2, swapped, table), "To put Cube2 on Cube1, as the goal says.");

  // A tower built on a cleared base: the block on the base moves away first.
  const std::vector<PlanStep> tower = {{"unstack", {"A", "Base"}}, {"place", {"A", "Shelf"}},
                                       {"pickup", {"B", "Shelf"}}, {"stack", {"B", "Base"}}};
  const std::vector<Fact> built = {{"on", {"B", "Base"}}};
  EXPECT_EQ(why_step(tower, 0, built, table), "To clear Base, on which B must go.");
  EXPECT_EQ(why_step(tower, 3, built, table), "To have B on Base, as the goal says.");
  EXPECT_TRUE(asks_why_not("Why not?"));
  EXPECT_FALSE(asks_why("Why not?"));
  EXPECT_TRUE(asks_why("Why did you stack B on Base?"));
}

TEST(Explain, AStepOfAnotherDomainByThePlannersLinks) {
  // An action that is none of the four: the answer is the planner's causal
  // links, and the step is found by the action's own name.
  ExplanationContext c;
  c.planned = true;
  c.plan = {{"pickup", {"A", "table"}, ""},
            {"drive", {"Van", "Depot"}, "It makes (at Van Depot) true, which the goal needs."}};
  c.facts = {{"is-a", {"table", "fixed-object"}}};
  EXPECT_EQ(asked_step(c.plan, "Why did you drive Van?"), 1u);
  EXPECT_EQ(explain("Why did you drive Van?", c),
            "Step 2, drive(Van, Depot): It makes (at Van Depot) true, which the goal needs.");
  // Without links, the step is not explained rather than explained wrongly.
  c.plan[1].links.clear();
  EXPECT_EQ(why_step(c.plan, 1, {}, [](const std::string&) { return false; }),
            "I can explain only the steps pickup, place, stack and unstack.");
}

}  // namespace
}  // namespace atomplan::language
