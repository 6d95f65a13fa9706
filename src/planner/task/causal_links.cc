#include "planner/task/causal_links.h"

#include <algorithm>

#include <absl/container/flat_hash_map.h>

#include "atomese/writer.h"
#include "atomspace/types.h"
#include "planner/task/successors.h"

namespace atomplan::planner {

namespace types = atomspace::types;

namespace {

// The facts `p`'s clauses and constants demand under `values` that a step
// can change (the fluents), and, in `absent`, those its absent checks demand
// false.
std::vector<Handle> needed(const Task& task, const query::Pattern& p, const std::vector<Handle>& values,
                           std::vector<Handle>* absent) {
  std::vector<Handle> out;
  auto take = [&](std::vector<Handle>& to, Handle h) {
    if (h && task.is_fluent(h) && std::find(to.begin(), to.end(), h) == to.end()) to.push_back(h);
  };
  auto instance = [&](int term) {
    return task.find_instance(p, values, p.terms()[static_cast<std::size_t>(term)].atom);
  };
  for (const query::Clause& c : p.clauses()) {
    if (c.alternatives.size() != 1) continue;  // a choice: no one fact is needed
    take(out, instance(c.term));
  }
  for (Handle h : p.constant_clauses()) take(out, h);
  for (const query::Check& ch : p.checks()) {
    // An atom that is not in the knowledge base was never true: no step made it false.
    if (ch.kind == query::Check::Kind::kAbsent) take(*absent, instance(ch.term));
  }
  return out;
}

}  // namespace

std::vector<CausalLink> causal_links(const Task& task, const std::vector<Transition>& plan) {
  LiftedSuccessorGenerator gen(task);
  // The step that last made each fact true (while it is) and false (while it is not).
  absl::flat_hash_map<Handle, std::size_t> made_by, removed_by;
  std::vector<CausalLink> links;
  auto link = [&](const absl::flat_hash_map<Handle, std::size_t>& by, Handle fact, std::size_t consumer, bool absent) {
    auto it = by.find(fact);
    if (it != by.end()) links.push_back({it->second, fact, consumer, absent});
  };
  auto link_all = [&](const query::Pattern& p, const std::vector<Handle>& values, std::size_t consumer) {
    std::vector<Handle> absent;
    for (Handle h : needed(task, p, values, &absent)) link(made_by, h, consumer, false);
    for (Handle h : absent) link(removed_by, h, consumer, true);
  };
  State s = task.initial;
  for (std::size_t j = 0; j < plan.size(); ++j) {
    link_all(task.actions[static_cast<std::size_t>(plan[j].action)].pattern, plan[j].values, j);
    State next = gen.apply(s, plan[j]);
    std::vector<Handle> gone, made;
    std::set_difference(s.begin(), s.end(), next.begin(), next.end(), std::back_inserter(gone));
    std::set_difference(next.begin(), next.end(), s.begin(), s.end(), std::back_inserter(made));
    for (Handle h : gone) {
      made_by.erase(h);
      removed_by[h] = j;
    }
    for (Handle h : made) {
      removed_by.erase(h);
      made_by[h] = j;
    }
    s = std::move(next);
  }
  if (task.goal.variables().empty()) link_all(task.goal, {}, plan.size());
  return links;
}

std::string fact_text(const Task& task, Handle fact) {
  const atomspace::AtomView& kb = *task.kb;
  auto node_names = [&](Handle list, std::string& out) {
    if (kb.is_node(list)) {
      out += " " + std::string(kb.name(list));
      return true;
    }
    if (kb.type(list) != types::kListLink) return false;
    for (Handle x : kb.outgoing(list)) {
      if (!kb.is_node(x)) return false;
      out += " " + std::string(kb.name(x));
    }
    return true;
  };
  if (!kb.is_node(fact) && kb.type(fact) == types::kEvaluationLink && kb.outgoing(fact).size() == 2 &&
      kb.type(kb.outgoing(fact)[0]) == types::kPredicateNode) {
    std::string args;
    if (node_names(kb.outgoing(fact)[1], args)) return "(" + std::string(kb.name(kb.outgoing(fact)[0])) + args + ")";
  }
  return atomese::write_compact(kb, fact);
}

std::string step_words(const Task& task, const Transition& step) {
  const Action& a = task.actions[static_cast<std::size_t>(step.action)];
  std::string s = "(" + a.name;
  for (Handle h : task.step_args(a, step.values)) {
    s += " " + (task.kb->is_node(h) ? std::string(task.kb->name(h)) : atomese::write_compact(*task.kb, h));
  }
  return s + ")";
}

namespace {

// Step `i`'s chain of links to the goal, steps numbered from `first`.
std::string chain(const Task& task, const std::vector<Transition>& plan, const std::vector<CausalLink>& links,
                  std::size_t i, std::size_t first) {
  std::string out;
  std::size_t at = i;
  // At most as many links as steps: each one leads to a later step.
  for (std::size_t hops = 0; hops <= plan.size(); ++hops) {
    const CausalLink* next = nullptr;
    for (const CausalLink& l : links) {
      if (l.producer != at) continue;
      // The goal first; else the nearest step it serves.
      if (l.consumer == plan.size()) {
        next = &l;
        break;
      }
      if (next == nullptr || l.consumer < next->consumer) next = &l;
    }
    if (next == nullptr) {
      return out.empty() ? "Nothing the goal or a later step needs comes from it." : out + ".";
    }
    out += std::string(out.empty() ? "It makes " : "; step " + std::to_string(at + first) + " makes ") +
           fact_text(task, next->fact) + (next->absent ? " false" : " true") + ", which ";
    if (next->consumer == plan.size()) return out + "the goal needs.";
    out += "step " + std::to_string(next->consumer + first) + ", " + step_words(task, plan[next->consumer]) + ", needs";
    at = next->consumer;
  }
  return out + ".";
}

}  // namespace

std::vector<std::string> why_steps(const Task& task, const std::vector<Transition>& plan, std::size_t first) {
  const std::vector<CausalLink> links = causal_links(task, plan);
  std::vector<std::string> out;
  out.reserve(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) out.push_back(chain(task, plan, links, i, first));
  return out;
}

std::string why_step(const Task& task, const std::vector<Transition>& plan, std::size_t i) {
  if (i >= plan.size()) return "There is no such step in the plan.";
  return chain(task, plan, causal_links(task, plan), i, 1);
}

}  // namespace atomplan::planner
