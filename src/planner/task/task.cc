#include "planner/task/task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <absl/container/inlined_vector.h>

#include "atomese/writer.h"
#include "planner/task/task_atoms.h"

namespace atomplan::planner {

namespace types = atomspace::types;
using atomspace::AtomView;

bool Task::is_fluent(Handle h) const {
  return std::any_of(fluent_templates.begin(), fluent_templates.end(),
                     [&](Handle t) { return has_shape(*kb, t, h); });
}

Handle Task::instantiate(const Action& a, const std::vector<Handle>& values, Handle templ) const {
  return instantiate(a.pattern, values, templ);
}

namespace {

// `templ` with the pattern's variables replaced by `values`: interned when
// kIntern, else looked up (undefined if the table does not hold it).
template <bool kIntern>
Handle substitute(const Task& task, const query::Pattern& p, const std::vector<Handle>& values, Handle templ) {
  const AtomView& v = *task.kb;
  if (v.is_node(templ)) {
    if (v.type(templ) == types::kVariableNode) {
      int i = p.variable_index(templ);
      if (i >= 0 && values[static_cast<std::size_t>(i)]) return values[static_cast<std::size_t>(i)];
    }
    return templ;
  }
  if (!v.table().has_variables(templ)) return templ;
  // A copy of the members: interning a nested result may move the table's
  // outgoing storage (AtomTable::outgoing).
  const absl::InlinedVector<Handle, 8> members(v.outgoing(templ).begin(), v.outgoing(templ).end());
  absl::InlinedVector<Handle, 8> out;
  for (Handle o : members) {
    Handle h = substitute<kIntern>(task, p, values, o);
    if (!h) return Handle();
    out.push_back(h);
  }
  v.canonicalize(v.type(templ), out);
  if constexpr (kIntern) {
    return task.kb->shared_table().intern_link(v.type(templ), out);
  } else {
    return task.kb->table().find_link(v.type(templ), out);
  }
}

}  // namespace

Handle Task::instantiate(const query::Pattern& p, const std::vector<Handle>& values, Handle templ) const {
  return substitute<true>(*this, p, values, templ);
}

Handle Task::find_instance(const query::Pattern& p, const std::vector<Handle>& values, Handle templ) const {
  return substitute<false>(*this, p, values, templ);
}

std::vector<Handle> Task::step_args(const Action& a, const std::vector<Handle>& values) const {
  std::vector<Handle> args;
  for (int p : a.parameters) args.push_back(values[static_cast<std::size_t>(p)]);
  return args;
}

std::string Task::step_text(const Action& a, const std::vector<Handle>& values) const {
  std::string s = "(" + a.name;
  for (Handle h : step_args(a, values)) s += " " + atomese::write_compact(*kb, h);
  return s + ")";
}

double Task::cost(const Transition& t) const {
  const Action& a = actions[static_cast<std::size_t>(t.action)];
  if (a.cost_variable < 0) return a.cost;
  double v = 0;
  const Handle h = t.values[static_cast<std::size_t>(a.cost_variable)];
  return h && kb->type(h) == types::kNumberNode && number_of(*kb, h, v) && v >= 0 ? v : 0;
}

int Task::search_cost(const Transition& t) const {
  if (!has_costs) return 1;
  const double scaled = std::round(cost(t) * cost_scale);
  return scaled >= kMaxSearchCost ? kMaxSearchCost : static_cast<int>(scaled);
}

long long Task::search_cost(const std::vector<Transition>& plan) const {
  long long c = 0;
  for (const Transition& t : plan) c += search_cost(t);
  return c;
}

std::string cost_text(double cost) {
  if (cost == std::floor(cost) && std::fabs(cost) < 1e15) return std::to_string(static_cast<long long>(cost));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", cost);
  return buf;
}

double Task::cost(const std::vector<Transition>& plan) const {
  double c = 0;
  for (const Transition& t : plan) c += cost(t);
  return c;
}

const Action* Task::find_action(const std::string& name) const {
  for (const Action& a : actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

bool is_declaration(const AtomSpace& kb, Handle fact) {
  if (kb.type(fact) != types::kEvaluationLink || kb.outgoing(fact).size() != 2) return false;
  Handle p = kb.outgoing(fact)[0];
  if (kb.type(p) != types::kPredicateNode) return false;
  static constexpr std::string_view kinds[] = {"parameters", "follows", "cost", "functional", "irreflexive",
                                               "acyclic", "at-most-one"};
  return std::find(std::begin(kinds), std::end(kinds), kb.name(p)) != std::end(kinds);
}

}  // namespace atomplan::planner
