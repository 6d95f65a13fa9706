// Tasks from a knowledge base's atoms (make_task) and from Atomese files
// (load_task): the actions' QueryLinks compiled, their declarations read,
// the goal compiled, the facts split into fluents and static ones.
#include <algorithm>
#include <cmath>

#include <absl/container/flat_hash_set.h>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "planner/task/task.h"
#include "planner/task/task_atoms.h"
#include "query/executor.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;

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


using Pairs = std::vector<std::pair<Handle, Handle>>;

// The rewrite terms as effects: adds, the atoms of DeleteLinks, and
// conditional effects (BindLinks).
Status read_effects(AtomSpace& kb, Action& a, bool& conditional) {
  for (Handle rw : a.rewrites) {
    if (kb.type(rw) == types::kDeleteLink) {
      for (Handle d : kb.outgoing(rw)) a.deletes.push_back(d);
    } else if (kb.type(rw) == types::kBindLink) {
      Result<ConditionalEffect> ce = conditional_effect(kb, a.pattern, rw);
      if (!ce) return Error{"action \"" + a.name + "\": " + ce.error().message};
      a.conditional.push_back(std::move(ce.value()));
      conditional = true;
    } else {
      a.adds.push_back(rw);
    }
  }
  if (a.adds.empty() && a.deletes.empty() && a.conditional.empty()) {
    return Error{"action \"" + a.name + "\" has no effects (a QueryLink needs rewrite terms)"};
  }
  return Ok{};
}

// The plan step's arguments: the declared parameters, else every variable.
Status read_parameters(const AtomSpace& kb, Action& a, const Pairs& params) {
  bool declared_params = false;
  for (auto [schema, list] : params) {
    if (schema != a.schema) continue;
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
  return Ok{};
}

// The declared cost: a NumberNode, or a variable typed NumberNode.
Status read_cost(const AtomSpace& kb, Action& a, const Pairs& costs, bool& has_costs) {
  for (auto [schema, c] : costs) {
    if (schema != a.schema) continue;
    has_costs = true;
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
  return Ok{};
}

// The action (DefineLink (DefinedSchema name) body), body a QueryLink.
Result<Action> read_action(AtomSpace& kb, Handle name, Handle body, const Pairs& params, const Pairs& costs,
                           Task& task) {
  Result<query::QueryParts> parts = query::split_query(kb, body);
  if (!parts) return Error{"action \"" + std::string(kb.name(name)) + "\": " + parts.error().message};
  Result<query::Pattern> pat = query::Pattern::compile(kb, parts->vardecl, parts->body);
  if (!pat) return Error{"action \"" + std::string(kb.name(name)) + "\": " + pat.error().message};
  Action a{std::string(kb.name(name)), name, body, std::move(pat.value()), {}, {}, parts->rewrites, {}, {}};
  if (Status s = read_effects(kb, a, task.has_conditional_effects); !s) return s.error();
  if (Status s = read_parameters(kb, a, params); !s) return s.error();
  if (Status s = read_cost(kb, a, costs, task.has_costs); !s) return s.error();
  return a;
}

// The goal's pattern; a goal such as (= o1 o2) is decided once: false makes
// the task unsolvable (diagnose() says why), true leaves a goal of facts.
Status read_goal(Task& task) {
  if (!task.goal_atom) return Error{"no goal: define it as (DefineLink (DefinedPredicateNode \"goal\") (And ...))"};
  Result<query::Pattern> goal = query::Pattern::compile(*task.kb, Handle(), task.goal_atom);
  if (!goal) return Error{"goal: " + goal.error().message};
  task.goal = std::move(goal.value());
  task.static_goal_false = task.goal.fold_static_checks(*task.kb);
  return Ok{};
}

// Facts: top-level atoms that are neither definitions nor patterns, fluent
// where some effect has their shape, else static.
void read_facts(Task& task, const std::vector<Handle>& top) {
  const AtomSpace& kb = *task.kb;
  for (const Action& a : task.actions) {
    task.fluent_templates.insert(task.fluent_templates.end(), a.adds.begin(), a.adds.end());
    task.fluent_templates.insert(task.fluent_templates.end(), a.deletes.begin(), a.deletes.end());
    for (const ConditionalEffect& ce : a.conditional) {
      task.fluent_templates.insert(task.fluent_templates.end(), ce.adds.begin(), ce.adds.end());
      task.fluent_templates.insert(task.fluent_templates.end(), ce.deletes.begin(), ce.deletes.end());
    }
  }
  absl::flat_hash_set<Handle> seen;
  for (Handle h : top) {
    if (!kb.contains(h) || kb.table().has_variables(h) || kb.type(h) == types::kDefineLink) continue;
    if (!seen.insert(h).second) continue;
    (task.is_fluent(h) ? task.initial : task.static_facts).push_back(h);
  }
  std::sort(task.initial.begin(), task.initial.end());
  task.functional = declared(kb, task.static_facts, "functional");
  task.irreflexive = declared(kb, task.static_facts, "irreflexive");
  task.acyclic = declared(kb, task.static_facts, "acyclic");
  task.at_most_one = declared(kb, task.static_facts, "at-most-one");
}

}  // namespace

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
  const Pairs params = declared_pairs(kb, top, "parameters");
  const Pairs follows = declared_pairs(kb, top, "follows");
  const Pairs costs = declared_pairs(kb, top, "cost");
  for (Handle def : kb.of_type(types::kDefineLink)) {
    Handle name = kb.outgoing(def)[0];
    Handle body = kb.outgoing(def)[1];
    if (kb.type(name) == types::kDefinedPredicateNode && kb.name(name) == "goal") {
      task->goal_atom = body;
      continue;
    }
    if (kb.type(name) != types::kDefinedSchemaNode) continue;
    if (kb.type(body) != types::kQueryLink && kb.type(body) != types::kBindLink) continue;
    Result<Action> a = read_action(kb, name, body, params, costs, *task);
    if (!a) return a.error();
    task->actions.push_back(std::move(a.value()));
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
  if (Status s = read_goal(*task); !s) return s.error();
  read_facts(*task, top);
  return task;
}

}  // namespace atomplan::planner
