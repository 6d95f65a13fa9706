#include "planner/task/validate.h"

#include <mutex>

#include <algorithm>
#include <cctype>

#include "atomese/reader.h"
#include "atomese/sexp.h"
#include "atomese/writer.h"
#include "query/executor.h"
#include "query/matcher.h"

namespace atomplan::planner {

Result<std::vector<PlanStep>> parse_plan(Task& task, const std::string& text, const std::string& file) {
  Result<std::vector<atomese::Sexp>> forms = atomese::parse_sexps(text, file);
  if (!forms) return forms.error();
  atomese::Evaluator eval(*task.kb, nullptr);
  std::vector<PlanStep> steps;
  for (const atomese::Sexp& f : forms.value()) {
    if (f.kind != atomese::Sexp::Kind::kList || f.head().empty()) {
      return Error{"a plan step is (action argument...)", file, f.line, f.column};
    }
    std::string name(f.head());
    if (task.find_action(name) == nullptr) {  // PDDL names are read in lower case
      std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    }
    PlanStep step{name, {}, f.line};
    if (task.find_action(step.action) == nullptr) {
      return Error{"unknown action '" + step.action + "'", file, f.line, f.column};
    }
    for (std::size_t i = 1; i < f.children.size(); ++i) {
      const atomese::Sexp& arg = f.children[i];
      if (arg.kind == atomese::Sexp::Kind::kSymbol || arg.kind == atomese::Sexp::Kind::kNumber) {
        // FF's format, (stack b1 b2): a bare name is the object of that name.
        std::string n = arg.text;
        std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
        step.args.push_back(task.kb->add_node(atomspace::types::kConceptNode, n));
        continue;
      }
      Result<atomspace::Value> v = eval.eval_form(arg, file);
      if (!v || !v->is_atom()) {
        return Error{"a plan step's arguments are atoms such as (ConceptNode \"a\")", file, arg.line, arg.column};
      }
      step.args.push_back(v->atom);
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

namespace {

// The first clause of `p` that does not hold on `s` with `prebound`.
std::string failing_clause(const Task& task, const State& s, const query::Pattern& p,
                           Handle decl, const std::vector<Handle>& prebound, const std::vector<Handle>& clauses) {
  StateView view(task);
  view.load(s);
  for (Handle c : clauses) {
    Result<query::Pattern> one = query::Pattern::compile(*task.kb, decl, c, {}, true);
    if (!one) continue;
    std::vector<Handle> pre(one->variables().size());
    for (std::size_t i = 0; i < one->variables().size(); ++i) {
      int j = p.variable_index(one->variables()[i].atom);
      if (j >= 0 && static_cast<std::size_t>(j) < prebound.size()) pre[i] = prebound[static_cast<std::size_t>(j)];
    }
    if (!query::satisfiable(view, one.value(), pre)) return atomese::write_compact(*task.kb, c);
  }
  return "the preconditions taken together";
}

std::vector<Handle> body_clauses(const Task& task, Handle body) {
  namespace types = atomspace::types;
  std::vector<Handle> r;
  auto add = [&](auto&& self, Handle h) -> void {
    auto t = task.kb->type(h);
    if (t == types::kAndLink || t == types::kPresentLink) {
      for (Handle o : task.kb->outgoing(h)) self(self, o);
    } else {
      r.push_back(h);
    }
  };
  add(add, body);
  return r;
}

}  // namespace

ValidationReport validate_plan(const Task& task, const std::vector<PlanStep>& plan,
                               std::vector<Transition>* transitions) {
  std::lock_guard<std::recursive_timed_mutex> hold(task.kb->table().calls());  // the replay interns its states' facts
  LiftedSuccessorGenerator gen(task);
  std::vector<Transition> replayed;
  State s = task.initial;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    const Action* a = task.find_action(step.action);
    std::string where = "step " + std::to_string(i + 1) + " (line " + std::to_string(step.line) + ")";
    if (a == nullptr) return {false, where + ": unknown action '" + step.action + "'"};
    if (step.args.size() != a->parameters.size()) {
      return {false, where + ": " + a->name + " takes " + std::to_string(a->parameters.size()) + " arguments, given " +
                         std::to_string(step.args.size())};
    }
    std::vector<Handle> pre(a->pattern.variables().size());
    for (std::size_t k = 0; k < a->parameters.size(); ++k) pre[static_cast<std::size_t>(a->parameters[k])] = step.args[k];
    int ai = static_cast<int>(a - task.actions.data());
    auto gs = gen.groundings(s, ai, pre);
    if (gs.empty()) {
      auto parts = query::split_query(*task.kb, a->query);
      std::string clause = failing_clause(task, s, a->pattern, parts->vardecl, pre, body_clauses(task, parts->body));
      return {false, where + " " + task.step_text(*a, pre) + ": precondition " + clause + " does not hold"};
    }
    replayed.push_back(Transition{ai, gs.front()});
    s = gen.apply(s, replayed.back());
  }
  if (!gen.is_goal(s)) {
    std::string clause = failing_clause(task, s, task.goal, Handle(), {}, body_clauses(task, task.goal_atom));
    return {false, "after " + std::to_string(plan.size()) + " steps the goal does not hold: " + clause + " is false"};
  }
  std::string done = "the plan reaches the goal in " + std::to_string(plan.size()) + " steps";
  if (task.has_costs) done += " at a cost of " + cost_text(task.cost(replayed));
  if (transitions != nullptr) *transitions = std::move(replayed);
  return {true, done};
}

ValidationReport validate_transitions(const Task& task, const std::vector<Transition>& plan) {
  std::vector<PlanStep> steps;
  steps.reserve(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Action& a = task.actions[static_cast<std::size_t>(plan[i].action)];
    steps.push_back(PlanStep{a.name, task.step_args(a, plan[i].values), static_cast<int>(i + 1)});
  }
  return validate_plan(task, steps);
}

}  // namespace atomplan::planner
