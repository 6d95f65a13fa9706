// A conversation with the operator: sentences add facts, set goals, correct
// earlier facts and ask questions; contradictions are caught as a fact
// arrives and leave the knowledge unchanged; every change can be undone.
//
// Contradictions (each names the earlier sentence it conflicts with): an
// object on two things, on itself, a cycle of "on", a second object on an
// object, something on a held object, two objects in the hand, a fixed
// object held or on something, a held object said to rest somewhere, the
// gripper said empty while holding, an object both movable and fixed, a
// clear object with something on it.
//
// For planning, the stated facts are completed under a closed world: every
// object that nothing is on and that is not held is clear; the hand is free
// when nothing is held; the robot exists (the domain's actions name it).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "language/english.h"

namespace atomplan::language {

class Dialogue {
 public:
  explicit Dialogue(Interpreter& interpreter);

  struct Reply {
    Interpretation interpretation;
    std::string text;       // what to say to the operator
    bool understood = false;
    bool changed = false;        // the facts or the goal changed
    bool contradiction = false;  // refused: it contradicts an earlier fact
    std::string reason;          // a contradiction: what it contradicts
  };
  // One sentence. `as_goal`: a declarative sentence states a goal.
  Reply tell(const std::string& sentence, bool as_goal = false);
  // Every sentence of a text, as one input: when one is refused (not
  // understood, or a contradiction) nothing of the input is kept and the one
  // reply says which sentence failed; undo() takes a whole input back.
  std::vector<Reply> tell_text(const std::string& text, bool as_goal = false);
  // What `to` lacks of `from` and `from` of `to`, in words ("the goal
  // on(A, B); on(C, D) is back"), to say what an undo took back.
  static std::string describe_change(const facts::Belief& from, const facts::Belief& to);
  // Takes back the last change; false if there is none.
  bool undo();

  const std::vector<Fact>& facts() const { return facts_; }
  const std::vector<Fact>& goal() const { return goal_; }
  // The goals to reach in turn: after an ordered request ("First put A on B,
  // then put C on A.") each step's goal (the step's facts, with those of the
  // steps before that it does not contradict), the last being goal(); else
  // goal() alone. The order lives in the conversation: save, load and the
  // knowledge base keep the goal.
  std::vector<std::vector<Fact>> goal_steps() const;
  // The same for sentences that are not told (a goal given to plan or
  // execute); empty with `why` set when a step contradicts itself.
  static std::vector<std::vector<Fact>> ordered_goal(const std::vector<Interpretation>& sentences, std::string& why);
  // The facts with what follows from them (see above).
  std::vector<Fact> completed_facts() const;
  // A knowledge base of the completed facts (for questions).
  std::shared_ptr<atomspace::AtomSpace> knowledge() const;
  // Why `f` cannot join `facts` (a goal joins the goal's facts); empty if it can.
  static std::string conflict(const Fact& f, const std::vector<Fact>& facts, const std::vector<std::string>& said);
  // Facts and goal in Atomese, and back (save / load); `completed`: with
  // what follows under the closed world, so that the file can be planned from.
  std::string to_atomese(bool completed = false) const;
  // The facts and goal of a file, checked as sentences are: the first
  // contradiction is returned (the reason) and nothing changes.
  std::string replace(std::vector<Fact> facts, std::vector<Fact> goal);
  // The facts and goal with the sentence each came from, and back: a
  // knowledge base keeps them (persist/belief.h). restore() checks them as
  // sentences are checked: the first contradiction is returned and nothing
  // changes; otherwise the state is replaced and, when `undoable`, undo()
  // goes back to the state before.
  facts::Belief state() const;
  std::string restore(const facts::Belief& belief, bool undoable = false);
  // Names the interpreter should match (besides the facts' own).
  void set_domain_names(std::vector<std::string> names);

 private:
  struct Change {
    std::vector<Fact> facts, goal;
    std::vector<std::string> said, goal_said;
    std::vector<std::vector<Fact>> waypoints;
  };
  void remember();
  void refresh_names();
  // "yes" or "no" to the last reply's "Did you mean ...?", if one was asked.
  std::optional<Reply> confirm(const std::string& sentence);
  Reply interpret_and_apply(const std::string& sentence, bool as_goal);
  static bool holds(const std::vector<Fact>& facts, const Fact& f);
  // Adds `f` (said in `sentence`) to `facts`; with `give_way`, the facts it
  // contradicts one by one make way for it (into `replaced`). The
  // contradiction that remains, or empty.
  static std::string join(std::vector<Fact>& facts, std::vector<std::string>& said, const Fact& f,
                          const std::string& sentence, bool give_way, std::vector<Fact>& replaced);

  Interpreter& interpreter_;
  std::vector<Fact> facts_, goal_;
  std::vector<std::string> said_, goal_said_;  // the sentence each fact came from
  std::vector<std::vector<Fact>> waypoints_;    // goal_steps() before goal_
  std::vector<Change> history_;
  std::vector<std::string> domain_names_;
  struct Pending {  // a sentence refused with a suggestion, until the next one
    std::string sentence;
    bool as_goal = false;
    Suggestion suggestion;
  };
  std::optional<Pending> pending_;
};

}  // namespace atomplan::language
