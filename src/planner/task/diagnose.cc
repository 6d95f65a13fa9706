// What can be told of a task without searching (diagnose() in diagnose.h).
#include "planner/task/diagnose.h"

#include <algorithm>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomese/writer.h"
#include "planner/task/task_atoms.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;
using K = Reason::Kind;

// The facts of the initial state, fluent and static.
std::vector<Handle> all_facts(const Task& task) {
  std::vector<Handle> facts = task.initial;
  facts.insert(facts.end(), task.static_facts.begin(), task.static_facts.end());
  return facts;
}

std::string show(const Task& task, Handle h) { return atomese::write_compact(*task.kb, h); }

// Contradictions among the facts the domain declares exclusive: a
// functional predicate with two values, an irreflexive one of an object and
// itself, a cycle of an acyclic one, two holders of an at-most-one one.
void contradictions(const Task& task, const std::vector<Handle>& facts, std::vector<Reason>& why) {
  const AtomSpace& kb = *task.kb;
  auto show = [&](Handle h) { return planner::show(task, h); };
  for (Handle pred : task.functional) {
    absl::flat_hash_map<Handle, Handle> first_of;
    for (Handle f : facts) {
      Handle a, b;
      if (!binary_fact(kb, f, pred, a, b)) continue;
      auto [it, inserted] = first_of.try_emplace(a, b);
      if (!inserted && it->second != b) {
        why.push_back({K::kContradictoryFacts, "contradictory facts: " + show(a) + " is " +
                                                   std::string(kb.name(pred)) + " both " + show(it->second) +
                                                   " and " + show(b)});
      }
    }
  }
  for (Handle pred : task.irreflexive) {
    for (Handle f : facts) {
      Handle a, b;
      if (binary_fact(kb, f, pred, a, b) && a == b) {
        why.push_back({K::kContradictoryFacts,
                       "contradictory fact: " + show(a) + " is " + std::string(kb.name(pred)) + " itself"});
      }
    }
  }
  for (Handle pred : task.acyclic) {
    absl::flat_hash_map<Handle, Handle> next;
    for (Handle f : facts) {
      Handle a, b;
      if (binary_fact(kb, f, pred, a, b) && a != b) next.try_emplace(a, b);
    }
    absl::flat_hash_set<Handle> reported;
    for (auto [start, unused] : next) {
      Handle x = start;
      for (std::size_t steps = 0; steps <= next.size(); ++steps) {
        auto it = next.find(x);
        if (it == next.end()) break;
        x = it->second;
        if (x == start) {
          if (reported.insert(start).second) {
            why.push_back({K::kContradictoryFacts,
                           "contradictory facts: a cycle of " + std::string(kb.name(pred)) + " through " + show(start)});
          }
          break;
        }
      }
    }
  }
  for (Handle pred : task.at_most_one) {
    std::vector<Handle> holders;
    for (Handle f : facts) {
      auto out = kb.outgoing(f);
      if (kb.type(f) == types::kEvaluationLink && out.size() == 2 && out[0] == pred) holders.push_back(out[1]);
    }
    if (holders.size() > 1) {
      why.push_back({K::kContradictoryFacts, "contradictory facts: " + std::string(kb.name(pred)) +
                                                 " holds for both " + show(holders[0]) + " and " + show(holders[1])});
    }
  }

}

// Goal facts: known objects, and reachable predicates.
void goal_reasons(const Task& task, const std::vector<Handle>& facts, std::vector<Reason>& why) {
  const AtomSpace& kb = *task.kb;
  auto show = [&](Handle h) { return planner::show(task, h); };
  for (Handle c : task.static_goal_false) {
    why.push_back({K::kStaticGoalFalse, "the goal's " + show(c) + " is false, and no action can change it"});
  }
  absl::flat_hash_set<Handle> known;
  auto collect = [&](auto&& self, Handle h) -> void {
    if (!known.insert(h).second) return;
    for (Handle o : kb.outgoing(h)) self(self, o);
  };
  for (Handle f : facts) collect(collect, f);
  for (const Action& a : task.actions) collect(collect, a.query);
  std::vector<Handle> goal_atoms = task.goal.constant_clauses();
  for (const query::Clause& c : task.goal.clauses()) goal_atoms.push_back(task.goal.terms()[static_cast<std::size_t>(c.term)].atom);
  for (Handle g : goal_atoms) {
    std::vector<Handle> stack{g};
    while (!stack.empty()) {
      Handle h = stack.back();
      stack.pop_back();
      if (kb.is_node(h)) {
        if (!known.contains(h) && kb.type(h) != types::kVariableNode) {
          why.push_back({K::kUnknownObject, "the goal names " + show(h) + ", which no fact or action mentions"});
        }
      } else {
        for (Handle o : kb.outgoing(h)) stack.push_back(o);
      }
    }
    bool initially = std::any_of(facts.begin(), facts.end(), [&](Handle f) { return has_shape(kb, g, f); });
    auto adds = [&](const std::vector<Handle>& templates) {
      return std::any_of(templates.begin(), templates.end(),
                         [&](Handle t) { return has_shape(kb, t, g) || has_shape(kb, g, t); });
    };
    bool added = std::any_of(task.actions.begin(), task.actions.end(), [&](const Action& a) {
      return adds(a.adds) || std::any_of(a.conditional.begin(), a.conditional.end(),
                                         [&](const ConditionalEffect& ce) { return adds(ce.adds); });
    });
    if (!initially && !added) {
      why.push_back({K::kGoalNeverAdded, "no action makes " + show(g) + " true and the initial state lacks it"});
    }
  }
}

}  // namespace

std::vector<Reason> diagnose(const Task& task) {
  std::vector<Reason> why;
  const std::vector<Handle> facts = all_facts(task);
  contradictions(task, facts, why);
  goal_reasons(task, facts, why);
  return why;
}

}  // namespace atomplan::planner
