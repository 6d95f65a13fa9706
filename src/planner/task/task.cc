#include "planner/task/task.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "query/executor.h"

namespace atomplan::planner {
namespace {

// The value of a NumberNode.
bool number_of(const AtomSpace& kb, Handle h, double& out) {
  const std::string_view s = kb.name(h);
  auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

namespace types = atomspace::types;
using atomspace::AtomView;

// Does `atom` have the shape of `templ` (template variables match anything)?
bool has_shape(const AtomView& v, Handle templ, Handle atom) {
  if (templ == atom) return true;
  atomspace::Type tt = v.type(templ);
  if (tt == types::kVariableNode) return true;
  if (v.is_node(templ) || v.is_node(atom) || tt != v.type(atom)) return false;
  auto a = v.outgoing(templ);
  auto b = v.outgoing(atom);
  if (a.size() != b.size()) return false;
  if (atomspace::TypeRegistry::instance().is_unordered(tt)) {
    // Good enough for facts: every template member fits some atom member.
    return std::all_of(a.begin(), a.end(), [&](Handle x) {
      return std::any_of(b.begin(), b.end(), [&](Handle y) { return has_shape(v, x, y); });
    });
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!has_shape(v, a[i], b[i])) return false;
  }
  return true;
}

// The predicates named by (Evaluation (Predicate "<kind>") (Predicate P)).
std::vector<Handle> declared(const AtomSpace& kb, const std::vector<Handle>& facts, std::string_view kind) {
  std::vector<Handle> r;
  for (Handle f : facts) {
    if (kb.type(f) != types::kEvaluationLink) continue;
    auto out = kb.outgoing(f);
    if (out.size() == 2 && kb.type(out[0]) == types::kPredicateNode && kb.name(out[0]) == kind &&
        kb.type(out[1]) == types::kPredicateNode) {
      r.push_back(out[1]);
    }
  }
  return r;
}

// (Evaluation (Predicate "<kind>") (List a b)) pairs.
std::vector<std::pair<Handle, Handle>> declared_pairs(const AtomSpace& kb, const std::vector<Handle>& atoms,
                                                      std::string_view kind) {
  std::vector<std::pair<Handle, Handle>> r;
  for (Handle f : atoms) {
    if (kb.type(f) != types::kEvaluationLink) continue;
    auto out = kb.outgoing(f);
    if (out.size() != 2 || kb.type(out[0]) != types::kPredicateNode || kb.name(out[0]) != kind) continue;
    if (kb.type(out[1]) != types::kListLink || kb.outgoing(out[1]).size() != 2) continue;
    r.emplace_back(kb.outgoing(out[1])[0], kb.outgoing(out[1])[1]);
  }
  return r;
}

// The arguments of a binary fact of predicate `pred`: (Evaluation pred (List a b)).
bool binary_fact(const AtomView& v, Handle f, Handle pred, Handle& a, Handle& b) {
  if (v.type(f) != types::kEvaluationLink) return false;
  auto out = v.outgoing(f);
  if (out.size() != 2 || out[0] != pred || v.type(out[1]) != types::kListLink || v.outgoing(out[1]).size() != 2) {
    return false;
  }
  a = v.outgoing(out[1])[0];
  b = v.outgoing(out[1])[1];
  return true;
}

}  // namespace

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

namespace {

// A rewrite term (BindLink <own variables> <condition> <rewrite>...) of an
// action whose variables `outer` declares, as a conditional effect.
Result<ConditionalEffect> conditional_effect(AtomSpace& kb, const query::Pattern& outer, Handle bind) {
  const std::string what = "the conditional effect " + atomese::write_compact(kb, bind);
  Result<query::QueryParts> parts = query::split_query(kb, bind);
  if (!parts) return Error{what + ": " + parts.error().message};
  // Its variables: the action's, then its own (a VariableList, one
  // declaration, or none: a `when` without `forall`).
  std::vector<Handle> decl;
  for (const query::Variable& v : outer.variables()) decl.push_back(v.atom);
  if (parts->vardecl) {
    if (kb.type(parts->vardecl) == types::kVariableList) {
      for (Handle d : kb.outgoing(parts->vardecl)) decl.push_back(d);
    } else {
      decl.push_back(parts->vardecl);
    }
  }
  Handle vardecl = kb.add_link(types::kVariableList, decl);
  Result<query::Pattern> pat = query::Pattern::compile(kb, vardecl, parts->body, {}, true);
  if (!pat) return Error{what + ": " + pat.error().message};
  ConditionalEffect ce{bind, std::move(pat.value()), {}, {}, {}};
  for (const query::Variable& v : outer.variables()) ce.outer.push_back(ce.pattern.variable_index(v.atom));
  for (Handle rw : parts->rewrites) {
    if (kb.type(rw) == types::kDeleteLink) {
      for (Handle d : kb.outgoing(rw)) ce.deletes.push_back(d);
    } else if (kb.type(rw) == types::kBindLink || kb.type(rw) == types::kQueryLink) {
      return Error{what + " holds another; conditional effects do not nest"};
    } else {
      ce.adds.push_back(rw);
    }
  }
  if (ce.adds.empty() && ce.deletes.empty()) return Error{what + " has no rewrite terms"};
  return ce;
}

// The least of 1, 10, 100 and 1000 that makes every cost an action can have
// whole: its declared number, or any NumberNode for a cost variable.
int cost_scale_of(const AtomSpace& kb, const std::vector<Action>& actions) {
  std::vector<double> costs;
  bool variable = false;
  for (const Action& a : actions) {
    if (a.cost_variable >= 0) variable = true; else costs.push_back(a.cost);
  }
  if (variable) {
    kb.for_each_of_type(types::kNumberNode, [&](Handle h) {
      double v = 0;
      if (number_of(kb, h, v) && v >= 0 && v <= Task::kMaxSearchCost) costs.push_back(v);
    });
  }
  for (int scale : {1, 10, 100}) {
    if (std::all_of(costs.begin(), costs.end(), [&](double c) {
          const double s = c * scale;
          return std::fabs(s - std::round(s)) <= 1e-9 * std::max(1.0, s);
        })) {
      return scale;
    }
  }
  return 1000;
}

}  // namespace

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

Result<std::shared_ptr<Task>> load_task(const std::vector<std::string>& paths) {
  auto kb = std::make_shared<AtomSpace>();
  atomese::Evaluator eval(*kb, query::cog_execute());
  std::vector<Handle> top;
  eval.set_top_level_sink([&](Handle h) { top.push_back(h); });
  for (const std::string& p : paths) {
    if (Status s = eval.load_file(p); !s) return s.error();
  }
  return make_task(std::move(kb), top);
}

Result<std::shared_ptr<Task>> make_task(std::shared_ptr<AtomSpace> space, const std::vector<Handle>& top) {
  auto task = std::make_shared<Task>();
  task->kb = std::move(space);
  AtomSpace& kb = *task->kb;

  // Actions and the goal, from the DefineLinks.
  std::vector<std::pair<Handle, Handle>> params = declared_pairs(kb, top, "parameters");
  std::vector<std::pair<Handle, Handle>> follows = declared_pairs(kb, top, "follows");
  std::vector<std::pair<Handle, Handle>> costs = declared_pairs(kb, top, "cost");
  for (Handle def : kb.of_type(types::kDefineLink)) {
    Handle name = kb.outgoing(def)[0];
    Handle body = kb.outgoing(def)[1];
    if (kb.type(name) == types::kDefinedPredicateNode && kb.name(name) == "goal") {
      task->goal_atom = body;
      continue;
    }
    if (kb.type(name) != types::kDefinedSchemaNode) continue;
    if (kb.type(body) != types::kQueryLink && kb.type(body) != types::kBindLink) continue;
    Result<query::QueryParts> parts = query::split_query(kb, body);
    if (!parts) return Error{"action \"" + std::string(kb.name(name)) + "\": " + parts.error().message};
    Result<query::Pattern> pat = query::Pattern::compile(kb, parts->vardecl, parts->body);
    if (!pat) return Error{"action \"" + std::string(kb.name(name)) + "\": " + pat.error().message};
    Action a{std::string(kb.name(name)), name, body, std::move(pat.value()), {}, {}, parts->rewrites, {}, {}};
    for (Handle rw : parts->rewrites) {
      if (kb.type(rw) == types::kDeleteLink) {
        for (Handle d : kb.outgoing(rw)) a.deletes.push_back(d);
      } else if (kb.type(rw) == types::kBindLink) {
        Result<ConditionalEffect> ce = conditional_effect(kb, a.pattern, rw);
        if (!ce) return Error{"action \"" + a.name + "\": " + ce.error().message};
        a.conditional.push_back(std::move(ce.value()));
        task->has_conditional_effects = true;
      } else {
        a.adds.push_back(rw);
      }
    }
    if (a.adds.empty() && a.deletes.empty() && a.conditional.empty()) {
      return Error{"action \"" + a.name + "\" has no effects (a QueryLink needs rewrite terms)"};
    }
    bool declared_params = false;
    for (auto [schema, list] : params) {
      if (schema != name) continue;
      declared_params = true;
      for (Handle var : kb.outgoing(list)) {
        int i = a.pattern.variable_index(var);
        if (i < 0) {
          return Error{"action \"" + a.name + "\": parameter " + atomese::write_compact(kb, var) +
                       " is not one of its variables"};
        }
        a.parameters.push_back(i);
      }
    }
    if (!declared_params) {
      for (std::size_t i = 0; i < a.pattern.variables().size(); ++i) a.parameters.push_back(static_cast<int>(i));
    }
    for (auto [schema, c] : costs) {
      if (schema != name) continue;
      task->has_costs = true;
      double v = 0;
      if (kb.type(c) == types::kNumberNode && number_of(kb, c, v) && v >= 0 && std::isfinite(v)) {
        if (v > Task::kMaxSearchCost) {
          return Error{"action \"" + a.name + "\": its cost " + atomese::write_compact(kb, c) + " is above " +
                       std::to_string(Task::kMaxSearchCost) + ", the most a step may cost"};
        }
        a.cost = v;
      } else if (kb.type(c) == types::kVariableNode && a.pattern.variable_index(c) >= 0) {
        a.cost_variable = a.pattern.variable_index(c);
        // Typed NumberNode, so that every grounding gives a number.
        const query::Variable& var = a.pattern.variables()[static_cast<std::size_t>(a.cost_variable)];
        if (!var.typed || var.types != std::vector<atomspace::Type>{types::kNumberNode}) {
          return Error{"action \"" + a.name + "\": its cost variable " + atomese::write_compact(kb, c) +
                       " must be declared (TypedVariable " + atomese::write_compact(kb, c) + " (Type \"NumberNode\"))"};
        }
      } else {
        return Error{"action \"" + a.name + "\": its cost " + atomese::write_compact(kb, c) +
                     " is neither a NumberNode of at least 0 nor one of its variables"};
      }
    }
    task->actions.push_back(std::move(a));
  }
  if (task->actions.empty()) {
    return Error{"no actions: define them as (DefineLink (DefinedSchemaNode \"name\") (QueryLink ...))"};
  }
  std::sort(task->actions.begin(), task->actions.end(), [](const Action& x, const Action& y) { return x.name < y.name; });
  for (Action& a : task->actions) {
    for (auto [from, to] : follows) {
      if (from != a.schema) continue;
      for (std::size_t j = 0; j < task->actions.size(); ++j) {
        if (task->actions[j].schema == to) a.successors.push_back(static_cast<int>(j));
      }
    }
  }
  if (task->has_costs) task->cost_scale = cost_scale_of(kb, task->actions);
  if (!task->goal_atom) return Error{"no goal: define it as (DefineLink (DefinedPredicateNode \"goal\") (And ...))"};
  Result<query::Pattern> goal = query::Pattern::compile(kb, Handle(), task->goal_atom);
  if (!goal) return Error{"goal: " + goal.error().message};
  task->goal = std::move(goal.value());
  // A goal such as (= o1 o2) is decided once: false makes the task
  // unsolvable (diagnose() says why), true leaves a goal of facts.
  task->static_goal_false = task->goal.fold_static_checks(kb);

  for (const Action& a : task->actions) {
    task->fluent_templates.insert(task->fluent_templates.end(), a.adds.begin(), a.adds.end());
    task->fluent_templates.insert(task->fluent_templates.end(), a.deletes.begin(), a.deletes.end());
    for (const ConditionalEffect& ce : a.conditional) {
      task->fluent_templates.insert(task->fluent_templates.end(), ce.adds.begin(), ce.adds.end());
      task->fluent_templates.insert(task->fluent_templates.end(), ce.deletes.begin(), ce.deletes.end());
    }
  }
  // Facts: top-level atoms that are neither definitions nor patterns.
  absl::flat_hash_set<Handle> seen;
  for (Handle h : top) {
    if (!kb.contains(h) || kb.table().has_variables(h) || kb.type(h) == types::kDefineLink) continue;
    if (!seen.insert(h).second) continue;
    if (task->is_fluent(h)) {
      task->initial.push_back(h);
    } else {
      task->static_facts.push_back(h);
    }
  }
  std::sort(task->initial.begin(), task->initial.end());
  task->functional = declared(kb, task->static_facts, "functional");
  task->irreflexive = declared(kb, task->static_facts, "irreflexive");
  task->acyclic = declared(kb, task->static_facts, "acyclic");
  task->at_most_one = declared(kb, task->static_facts, "at-most-one");
  return task;
}

bool is_declaration(const AtomSpace& kb, Handle fact) {
  if (kb.type(fact) != types::kEvaluationLink || kb.outgoing(fact).size() != 2) return false;
  Handle p = kb.outgoing(fact)[0];
  if (kb.type(p) != types::kPredicateNode) return false;
  static constexpr std::string_view kinds[] = {"parameters", "follows", "cost", "functional", "irreflexive",
                                               "acyclic", "at-most-one"};
  return std::find(std::begin(kinds), std::end(kinds), kb.name(p)) != std::end(kinds);
}

std::vector<Reason> diagnose(const Task& task) {
  std::vector<Reason> why;
  using K = Reason::Kind;
  const AtomSpace& kb = *task.kb;
  auto show = [&](Handle h) { return atomese::write_compact(kb, h); };
  std::vector<Handle> facts = task.initial;
  facts.insert(facts.end(), task.static_facts.begin(), task.static_facts.end());

  // Contradictions among the facts the domain declares exclusive.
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

  for (Handle c : task.static_goal_false) {
    why.push_back({K::kStaticGoalFalse, "the goal's " + show(c) + " is false, and no action can change it"});
  }
  // Goal facts: known objects, and reachable predicates.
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
  return why;
}

}  // namespace atomplan::planner
