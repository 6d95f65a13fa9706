#include "language/explain.h"

#include <algorithm>

#include "language/english.h"
#include "language/vocabulary.h"
#include "language/words.h"

namespace atomplan::language {

using facts::Fact;

std::vector<Fact> step_achieves(const PlanStep& s) {
  if (s.args.size() != 2) return {};
  const std::string& x = s.args[0];
  const std::string& y = s.args[1];
  if (s.action == "unstack") return {{"clear", {y}}, {"in-hand", {x}}};
  if (s.action == "pickup") return {{"in-hand", {x}}};
  if (s.action == "place" || s.action == "stack") return {{"on", {x, y}}, {"clear", {x}}, {"hand-free", {}}};
  return {};
}

std::vector<Fact> step_needs(const PlanStep& s) {
  if (s.args.size() != 2) return {};
  const std::string& x = s.args[0];
  const std::string& y = s.args[1];
  if (s.action == "unstack" || s.action == "pickup") return {{"clear", {x}}, {"hand-free", {}}, {"on", {x, y}}};
  if (s.action == "place") return {{"in-hand", {x}}};
  if (s.action == "stack") return {{"in-hand", {x}}, {"clear", {y}}};
  return {};
}

namespace {

bool holds(const std::vector<Fact>& facts, const Fact& f) { return std::find(facts.begin(), facts.end(), f) != facts.end(); }

// Where the goal wants `x`, if it says.
std::string goal_place(const std::vector<Fact>& goal, const std::string& x) {
  for (const Fact& f : goal) {
    if (f.predicate == "on" && f.args[0] == x) return f.args[1];
  }
  return "";
}

}  // namespace

std::string why_step(const std::vector<PlanStep>& plan, std::size_t i, const std::vector<Fact>& goal,
                     const std::function<bool(const std::string&)>& fixed) {
  if (i >= plan.size()) return "There is no such step in the plan.";
  auto say = [&](const std::string& n) { return facts::spoken_name(n, fixed(n)); };
  auto place = [&](const std::string& n) {
    const std::string w = say(n);
    return facts::preposition_of(w) + " " + w;
  };
  const std::vector<Fact> made = step_achieves(plan[i]);
  if (made.empty()) {
    return plan[i].links.empty() ? "I can explain only the steps pickup, place, stack and unstack."
                                 : plan[i].links;
  }
  // The goal it serves directly.
  for (const Fact& f : made) {
    if (f.predicate == "on" && holds(goal, f)) {
      return "To have " + say(f.args[0]) + " " + place(f.args[1]) + ", as the goal says.";
    }
  }
  // The first later step that needs what it makes true: the clearing first,
  // then the hold (the hand is the means, not the end).
  for (const char* kind : {"clear", "in-hand", "on"}) {
    for (const Fact& f : made) {
      if (f.predicate != kind) continue;
      for (std::size_t j = i + 1; j < plan.size(); ++j) {
        if (!holds(step_needs(plan[j]), f)) continue;
        const PlanStep& next = plan[j];
        const std::string& moved = next.args[0];
        if (f.predicate == "clear") {
          const std::string& freed = f.args[0];
          if (freed == moved) {
            const std::string to = goal_place(goal, freed);
            return "To clear " + say(freed) + (to.empty() ? ", which step " + std::to_string(j + 1) + " moves."
                                                          : ", which must go " + place(to) + ".");
          }
          return "To clear " + say(freed) + ", on which " + say(moved) + " must go.";
        }
        if (f.predicate == "in-hand") {
          const std::string to = next.args[1];
          const bool wanted = holds(goal, Fact{"on", {moved, to}});
          return "To put " + say(moved) + " " + place(to) + (wanted ? ", as the goal says." : ", which step " +
                                                                                            std::to_string(j + 1) + " does.");
        }
        return "So that step " + std::to_string(j + 1) + " can take " + say(moved) + " from there.";
      }
    }
  }
  return "It is a step on the way to the goal.";
}

std::size_t asked_step(const std::vector<PlanStep>& plan, const std::string& question) {
  const std::vector<std::string> words = words_of(question);
  std::vector<std::string> keys;
  for (const std::string& w : words) keys.push_back(key(w));
  if (keys.size() <= 1) return plan.empty() ? plan.size() : 0;  // "Why?"
  // The verb's actions.
  std::vector<std::string> actions;
  for (const std::string& k : keys) {
    if (one_of(k, {"unstack", "unstacked", "unstacking"})) actions = {"unstack"};
    if (one_of(k, {"pick", "picked", "pickup", "take", "took", "grab", "grabbed", "lift", "lifted"})) actions = {"pickup", "unstack"};
    if (one_of(k, {"put", "place", "placed", "set", "move", "moved"})) actions = {"place", "stack"};
    if (one_of(k, {"stack", "stacked"})) actions = {"stack"};
    if (!actions.empty()) break;
  }
  // An action of another domain is named by its own name ("Why did you move Cube2?").
  for (const PlanStep& step : plan) {
    if (std::find(keys.begin(), keys.end(), key(step.action)) != keys.end() &&
        std::find(actions.begin(), actions.end(), step.action) == actions.end()) {
      actions.push_back(step.action);
    }
  }
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!actions.empty() && std::find(actions.begin(), actions.end(), plan[i].action) == actions.end()) continue;
    const std::string object = key(plan[i].args.empty() ? "" : plan[i].args[0]);
    if (std::find(keys.begin(), keys.end(), object) != keys.end()) return i;
  }
  return plan.size();
}

bool asks_why(const std::string& sentence) {
  const std::vector<std::string> words = words_of(sentence);
  return !words.empty() && key(words[0]) == "why" && !asks_why_not(sentence);
}

bool asks_why_not(const std::string& sentence) {
  const std::vector<std::string> words = words_of(sentence);
  return words.size() >= 2 && key(words[0]) == "why" && key(words[1]) == "not";
}

std::optional<std::string> explain(const std::string& sentence, const ExplanationContext& c) {
  if (asks_why_not(sentence)) {
    return c.last_refusal.empty() ? std::string("Nothing was refused.") : with_full_stop("Because " + c.last_refusal);
  }
  if (!asks_why(sentence)) return std::nullopt;
  if (!c.planned || c.plan.empty()) return std::string("I have no plan to explain yet: say plan.");
  auto fixed = [&](const std::string& n) {
    return std::find(c.facts.begin(), c.facts.end(), Fact{"is-a", {n, "fixed-object"}}) != c.facts.end();
  };
  const std::size_t i = asked_step(c.plan, sentence);
  if (i >= c.plan.size()) return std::string("No step of the plan does that.");
  // A step of another domain is said as its action, "move(Cube1, Cube2, Cube4)", without a full stop.
  const std::string said = facts::step_sentence(c.plan[i].action, c.plan[i].args, fixed);
  return "Step " + std::to_string(i + 1) + ", " + said + (said.ends_with('.') ? " " : ": ") +
         why_step(c.plan, i, c.goal, fixed);
}

}  // namespace atomplan::language
