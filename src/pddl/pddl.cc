#include "pddl/pddl.h"

#include <charconv>
#include <cmath>

#include "atomese/writer.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <functional>
#include <set>

#include "atomese/reader.h"
#include "atomese/sexp.h"

namespace atomplan::pddl {
namespace {

using atomese::Sexp;
using atomspace::AtomSpace;
using atomspace::Handle;
namespace types = atomspace::types;

struct Failure {
  std::string message;
  int line, column;
  bool limit = false;  // a stop request ended the translation
};
[[noreturn]] void fail(const Sexp& at, std::string msg) { throw Failure{std::move(msg), at.line, at.column}; }

bool is_symbol(const Sexp& s) { return s.kind == Sexp::Kind::kSymbol || s.kind == Sexp::Kind::kNumber; }
const std::string& symbol(const Sexp& s, const char* what) {
  if (!is_symbol(s)) fail(s, std::string("expected ") + what);
  return s.text;
}

// A typed list: names with "- type" separators; the type is a name or (either t...).
std::vector<std::pair<std::string, std::vector<std::string>>> typed_list(const std::vector<Sexp>& items,
                                                                         std::size_t from) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  std::size_t pending = out.size();
  for (std::size_t i = from; i < items.size(); ++i) {
    const Sexp& it = items[i];
    if (is_symbol(it) && it.text == "-") {
      if (i + 1 >= items.size()) fail(it, "'-' must be followed by a type");
      const Sexp& t = items[++i];
      std::vector<std::string> ts;
      if (t.kind == Sexp::Kind::kList) {
        if (t.head() != "either") fail(t, "a type is a name or (either type...)");
        for (std::size_t k = 1; k < t.children.size(); ++k) ts.push_back(symbol(t.children[k], "a type name"));
      } else {
        ts.push_back(symbol(t, "a type name"));
      }
      for (std::size_t k = pending; k < out.size(); ++k) out[k].second = ts;
      pending = out.size();
      continue;
    }
    out.emplace_back(symbol(it, "a name"), std::vector<std::string>{"object"});
  }
  return out;
}

class Translator {
 public:
  Translator(AtomSpace& kb, const StopFlag* stop) : kb_(kb), stop_(stop) {}

  void domain(const Sexp& d) {
    expect_define(d, "domain");
    for (std::size_t i = 2; i < d.children.size(); ++i) {
      const Sexp& sec = d.children[i];
      std::string_view h = sec.head();
      if (h == ":requirements") {
        for (std::size_t k = 1; k < sec.children.size(); ++k) {
          const std::string& r = symbol(sec.children[k], "a requirement");
          static const std::set<std::string> ok = {
              ":strips", ":typing", ":negative-preconditions", ":equality", ":action-costs", ":conditional-effects",
              ":adl", ":disjunctive-preconditions", ":existential-preconditions", ":universal-preconditions",
              ":quantified-preconditions"};
          if (!ok.count(r)) fail(sec.children[k], "unsupported requirement " + r);
        }
      } else if (h == ":types") {
        for (auto& [name, parents] : typed_list(sec.children, 1)) {
          if (parents.size() != 1) fail(sec, "a type's parent cannot be an either-type");
          parent_[name] = parents[0];
        }
        // A parent that is not declared itself is a type of its own, under object.
        std::vector<std::string> implicit;
        for (auto& [name, par] : parent_) {
          if (par != "object" && !parent_.count(par)) implicit.push_back(par);
        }
        for (const std::string& t : implicit) parent_.emplace(t, "object");
      } else if (h == ":constants") {
        for (auto& [name, ts] : typed_list(sec.children, 1)) declare_object(sec, name, ts);
      } else if (h == ":predicates") {
        for (std::size_t k = 1; k < sec.children.size(); ++k) {
          const Sexp& p = sec.children[k];
          if (p.kind != Sexp::Kind::kList || p.head().empty()) fail(p, "a predicate is (name ?arg...)");
          predicates_[std::string(p.head())] = typed_list(p.children, 1).size();
        }
      } else if (h == ":functions") {
        // (:functions (total-cost) - number (road-length ?a ?b - location) - number):
        // total-cost and static functions that give actions their costs.
        for (std::size_t k = 1; k < sec.children.size(); ++k) {
          const Sexp& f = sec.children[k];
          if (is_symbol(f) && f.text == "-") {
            if (k + 1 >= sec.children.size() || symbol(sec.children[k + 1], "a function type") != "number") {
              fail(f, "a function's type is number");
            }
            ++k;
            continue;
          }
          if (f.kind != Sexp::Kind::kList || f.head().empty()) fail(f, "a function is (name ?arg...)");
          functions_[std::string(f.head())] = typed_list(f.children, 1).size();
        }
        if (!functions_.contains("total-cost")) fail(sec, "atomplan reads one kind of function: (total-cost) and the static functions that give its increases");
      } else if (h == ":action") {
        actions_.push_back(&sec);
      } else {
        fail(sec, "unsupported domain section " + (h.empty() ? std::string("()") : std::string(h)));
      }
    }
  }

  void problem(const Sexp& p) {
    expect_define(p, "problem");
    for (std::size_t i = 2; i < p.children.size(); ++i) {
      const Sexp& sec = p.children[i];
      std::string_view h = sec.head();
      if (h == ":domain" || h == ":requirements") {
        continue;
      } else if (h == ":objects") {
        for (auto& [name, ts] : typed_list(sec.children, 1)) declare_object(sec, name, ts);
      } else if (h == ":init") {
        for (std::size_t k = 1; k < sec.children.size(); ++k) {
          const Sexp& f = sec.children[k];
          if (f.head() == "=") {
            function_value(f);
          } else {
            top_.push_back(fact(f, {}));
          }
        }
      } else if (h == ":metric") {
        if (sec.children.size() != 3 || !is_symbol(sec.children[1]) || sec.children[1].text != "minimize" ||
            sec.children[2].kind != Sexp::Kind::kList || sec.children[2].children.size() != 1 ||
            sec.children[2].head() != "total-cost") {
          fail(sec, "atomplan reads one metric: (:metric minimize (total-cost))");
        }
        costs_ = true;
      } else if (h == ":goal") {
        if (sec.children.size() != 2) fail(sec, "(:goal <formula>)");
        std::vector<Handle> clauses;
        condition(sec.children[1], {}, clauses, false);
        Handle body = kb_.add_link(types::kAndLink, clauses);
        top_.push_back(kb_.add_link(types::kDefineLink, {kb_.add_node(types::kDefinedPredicateNode, "goal"), body}));
      } else {
        fail(sec, "unsupported problem section " + (h.empty() ? std::string("()") : std::string(h)));
      }
    }
  }

  // The actions are translated last: their types need the problem's objects.
  void actions() {
    for (const Sexp* a : actions_) action(*a);
  }

  std::vector<Handle> take_top() { return std::move(top_); }

 private:
  static void expect_define(const Sexp& d, const char* what) {
    if (d.head() != "define" || d.children.size() < 2 || d.children[1].head() != what) {
      fail(d, std::string("expected (define (") + what + " name) ...)");
    }
  }

  Handle concept_node(const std::string& n) { return kb_.add_node(types::kConceptNode, n); }

  // The types an object of declared types `ts` belongs to, with supertypes.
  std::vector<std::string> closure(const Sexp& at, std::vector<std::string> ts) {
    std::vector<std::string> all;
    while (!ts.empty()) {
      std::string t = ts.back();
      ts.pop_back();
      if (std::find(all.begin(), all.end(), t) != all.end()) continue;
      all.push_back(t);
      if (t == "object") continue;
      auto it = parent_.find(t);
      if (it == parent_.end()) fail(at, "unknown type " + t);
      ts.push_back(it->second);
    }
    return all;
  }

  // Refuses a type the domain does not declare, at the word in `list` (a
  // variable list) that names it.
  void check_types(const Sexp& list, const std::vector<std::string>& ts) {
    for (const std::string& t : ts) {
      if (t == "object" || parent_.contains(t)) continue;
      const Sexp* at = &list;
      for (const Sexp& c : list.children) {
        if (c.kind == Sexp::Kind::kSymbol && c.text == t) at = &c;
      }
      fail(*at, "unknown type " + t);
    }
  }

  // An `either` type is a type of its own: the union of its members.
  std::string type_name(const std::vector<std::string>& ts) {
    if (ts.size() == 1) return ts[0];
    std::string n = "either";
    for (const std::string& t : ts) n += "-" + t;
    if (either_.emplace(n, ts).second) {
      std::vector<std::pair<std::string, std::string>> known(typed_.begin(), typed_.end());
      for (auto& [obj, type] : known) {
        if (std::find(ts.begin(), ts.end(), type) != ts.end()) member(obj, n);
      }
    }
    return n;
  }

  void declare_object(const Sexp& at, const std::string& name, const std::vector<std::string>& ts) {
    objects_.insert(name);
    for (const std::string& t : closure(at, ts)) member(name, t);
  }
  void member(const std::string& obj, const std::string& type) {
    if (!typed_.insert({obj, type}).second) return;
    top_.push_back(kb_.add_link(types::kInheritanceLink, {concept_node(obj), concept_node(type)}));
    for (auto& [either, members] : either_) {
      if (std::find(members.begin(), members.end(), type) != members.end()) member(obj, either);
    }
  }

  Handle argument(const Sexp& a, const std::map<std::string, Handle>& vars) {
    const std::string& n = symbol(a, "a name or a ?variable");
    if (!n.empty() && n[0] == '?') {
      auto it = vars.find(n);
      if (it == vars.end()) fail(a, "variable " + n + " is not a parameter");
      return it->second;
    }
    if (!objects_.count(n)) fail(a, "unknown object or constant " + n);
    return concept_node(n);
  }

  Handle fact(const Sexp& f, const std::map<std::string, Handle>& vars) {
    if (f.kind != Sexp::Kind::kList || f.head().empty()) fail(f, "expected an atom (predicate argument...)");
    std::string pred(f.head());
    auto it = predicates_.find(pred);
    if (it == predicates_.end()) fail(f, "unknown predicate " + pred);
    if (it->second != f.children.size() - 1) {
      fail(f, "predicate " + pred + " takes " + std::to_string(it->second) + " arguments");
    }
    std::vector<Handle> args;
    for (std::size_t i = 1; i < f.children.size(); ++i) args.push_back(argument(f.children[i], vars));
    return kb_.add_link(types::kEvaluationLink,
                        {kb_.add_node(types::kPredicateNode, pred), kb_.add_link(types::kListLink, args)});
  }

  // Appends the clauses of a precondition or goal: atoms (in a PresentLink),
  // AbsentLinks for negated atoms, EqualLinks; an exists directly in the
  // conjunction gives the action (or the goal) variables of its own, typed
  // by clauses; any other or, imply, forall, exists or not becomes one
  // evaluable clause (formula()).
  void condition(const Sexp& f, const std::map<std::string, Handle>& vars, std::vector<Handle>& out, bool negated) {
    if (f.kind != Sexp::Kind::kList) fail(f, "expected a formula");
    if (f.children.empty()) return;  // () : no condition
    std::string_view h = f.head();
    if (h == "and" && !negated) {
      for (std::size_t i = 1; i < f.children.size(); ++i) condition(f.children[i], vars, out, false);
    } else if (h == "not" && f.children.size() == 2 && is_literal(f.children[1])) {
      condition(f.children[1], vars, out, !negated);
    } else if (h == "=") {
      if (f.children.size() != 3) fail(f, "(= a b)");
      Handle eq = kb_.add_link(types::kEqualLink, {argument(f.children[1], vars), argument(f.children[2], vars)});
      out.push_back(negated ? kb_.add_link(types::kNotLink, {eq}) : eq);
    } else if (h == "exists" && !negated && existential_ != nullptr) {
      if (f.children.size() != 3 || f.children[1].kind != Sexp::Kind::kList) fail(f, "(exists (?v - type ...) <formula>)");
      std::map<std::string, Handle> inner = vars;
      for (auto& [v, ts] : typed_list(f.children[1].children, 0)) {
        if (v.empty() || v[0] != '?') fail(f.children[1], "variable " + v + " must start with '?'");
        check_types(f.children[1], ts);
        std::string name = v;
        while (used_variables_.contains(name)) name += "'";
        used_variables_.insert(name);
        Handle var = kb_.add_node(types::kVariableNode, name);
        inner[v] = var;
        existential_->push_back(
            kb_.add_link(types::kTypedVariableLink, {var, kb_.add_node(types::kTypeNode, "ConceptNode")}));
        out.push_back(kb_.add_link(types::kPresentLink,
                                   {kb_.add_link(types::kInheritanceLink, {var, concept_node(type_name(ts))})}));
      }
      condition(f.children[2], inner, out, false);
    } else if (h == "or" || h == "imply" || h == "forall" || h == "exists" || h == "not" || h == "and") {
      out.push_back(formula(f, vars, negated));
    } else if (h == "when") {
      fail(f, "(when ...) is an effect, not a condition");
    } else if (h == "<" || h == ">" || h == "<=" || h == ">=") {
      fail(f, "unsupported formula (" + std::string(h) + " ...): numeric conditions are not read (:numeric-fluents)");
    } else {
      Handle a = fact(f, vars);
      out.push_back(kb_.add_link(negated ? types::kAbsentLink : types::kPresentLink, {a}));
    }
  }

  static bool is_literal(const Sexp& f) {
    if (f.kind != Sexp::Kind::kList || f.children.empty()) return false;
    static const std::set<std::string_view> connectives = {"and", "or", "not", "imply", "forall", "exists", "when"};
    return !connectives.contains(f.head());
  }

  // A formula as one evaluable term, its negation pushed to the atoms: a
  // literal is a PresentLink or AbsentLink, and/or are AndLink/OrLink,
  // (imply a b) is (or (not a) b), and a forall or exists is expanded over
  // the objects of its variables' types (known: the actions are read after
  // the problem) into an AndLink or OrLink. The matcher evaluates it on a
  // state once the action's variables are bound; the grounding folds it
  // over the static facts into preconditions.
  Handle formula(const Sexp& f, const std::map<std::string, Handle>& vars, bool negated) {
    if (f.kind != Sexp::Kind::kList || f.children.empty()) fail(f, "expected a formula");
    if (++formula_nodes_ > kMaxFormulaNodes) {
      fail(f, "the quantifiers expand into more than " + std::to_string(kMaxFormulaNodes) +
                  " terms over the problem's objects");
    }
    if (stop_ != nullptr && formula_nodes_ % 1024 == 0 && stop_->requested()) {
      throw Failure{"the " + std::string(stop_->reason() == StopReason::kTime ? "time limit" : "stop request") +
                        " ended the expansion of the quantifiers (" + std::to_string(formula_nodes_) + " terms so far)",
                    f.line, f.column, true};
    }
    std::string_view h = f.head();
    auto junction = [&](bool all, std::vector<Handle> parts) {
      if (parts.empty()) return kb_.add_link(all ? types::kTrueLink : types::kFalseLink, std::vector<Handle>{});
      if (parts.size() == 1) return parts[0];
      return kb_.add_link(all ? types::kAndLink : types::kOrLink, parts);
    };
    if (h == "and" || h == "or") {
      std::vector<Handle> parts;
      for (std::size_t i = 1; i < f.children.size(); ++i) parts.push_back(formula(f.children[i], vars, negated));
      return junction((h == "and") != negated, parts);
    }
    if (h == "not") {
      if (f.children.size() != 2) fail(f, "(not <formula>)");
      return formula(f.children[1], vars, !negated);
    }
    if (h == "imply") {
      if (f.children.size() != 3) fail(f, "(imply <formula> <formula>)");
      std::vector<Handle> parts{formula(f.children[1], vars, !negated), formula(f.children[2], vars, negated)};
      return junction(negated, parts);  // not (a -> b) is (and a (not b))
    }
    if (h == "forall" || h == "exists") {
      if (f.children.size() != 3 || f.children[1].kind != Sexp::Kind::kList) {
        fail(f, "(" + std::string(h) + " (?v - type ...) <formula>)");
      }
      auto declared = typed_list(f.children[1].children, 0);
      std::vector<Handle> parts;
      std::map<std::string, Handle> inner = vars;
      // Every combination of objects of the variables' types.
      std::function<void(std::size_t)> expand = [&](std::size_t i) {
        if (i == declared.size()) {
          parts.push_back(formula(f.children[2], inner, negated));
          return;
        }
        const auto& [v, ts] = declared[i];
        if (v.empty() || v[0] != '?') fail(f.children[1], "variable " + v + " must start with '?'");
        check_types(f.children[1], ts);
        const std::string t = type_name(ts);
        for (const auto& [obj, type] : typed_) {
          if (type != t) continue;
          inner[v] = concept_node(obj);
          expand(i + 1);
        }
      };
      expand(0);
      return junction((h == "forall") != negated, parts);
    }
    if (h == "=") {
      if (f.children.size() != 3) fail(f, "(= a b)");
      Handle eq = kb_.add_link(types::kEqualLink, {argument(f.children[1], vars), argument(f.children[2], vars)});
      return negated ? kb_.add_link(types::kNotLink, {eq}) : eq;
    }
    if (h == "when") fail(f, "(when ...) is an effect, not a condition");
    if (h == "<" || h == ">" || h == "<=" || h == ">=") {
      fail(f, "unsupported formula (" + std::string(h) + " ...): numeric conditions are not read (:numeric-fluents)");
    }
    return kb_.add_link(negated ? types::kAbsentLink : types::kPresentLink, {fact(f, vars)});
  }

  // (increase (total-cost) N) or (increase (total-cost) (f ?x ...)), f static.
  void cost_effect(const Sexp& f) {
    if (f.children.size() != 3 || f.children[1].kind != Sexp::Kind::kList || f.children[1].children.size() != 1 ||
        f.children[1].head() != "total-cost") {
      fail(f, "unsupported effect: atomplan increases (total-cost) alone (:numeric-fluents is not read)");
    }
    if (cost_.given) fail(f, "one (increase (total-cost) ...) an action");
    cost_.given = true;
    const Sexp& by = f.children[2];
    if (by.kind == Sexp::Kind::kNumber) {
      cost_.value = number_of(by);
    } else if (by.kind == Sexp::Kind::kList && functions_.contains(std::string(by.head())) && by.head() != "total-cost") {
      if (functions_[std::string(by.head())] != by.children.size() - 1) {
        fail(by, "function " + std::string(by.head()) + " takes " + std::to_string(functions_[std::string(by.head())]) +
                     " arguments");
      }
      cost_.term = &by;
    } else {
      fail(by, "a cost is a number or a static function's value, (name ?arg...)");
    }
  }

  // The variables and conditions that a conditional effect has gathered
  // from the forall and when around it.
  struct Scope {
    std::vector<Handle> decl, cond;
  };

  // Appends an effect's atoms to `out`; a forall or when becomes a
  // conditional effect of its own, (BindLink (VariableList <forall's
  // variables>) (And <their types> <when's condition>) <its atoms>...), in
  // `top` (the action's rewrite), nested ones with the conditions of all
  // around them (every condition reads the state before the step).
  void effect(const Sexp& f, const std::map<std::string, Handle>& vars, std::vector<Handle>& out,
              std::vector<Handle>& top, const Scope* scope = nullptr) {
    if (f.kind != Sexp::Kind::kList) fail(f, "expected an effect");
    if (f.children.empty()) return;
    std::string_view h = f.head();
    if (h == "forall" || h == "when") {
      Scope inner = scope != nullptr ? *scope : Scope{};
      std::map<std::string, Handle> inner_vars = vars;
      if (f.children.size() != 3) fail(f, h == "forall" ? "(forall (?v - type ...) <effect>)" : "(when <condition> <effect>)");
      if (h == "forall") {
        if (f.children[1].kind != Sexp::Kind::kList) fail(f.children[1], "forall takes a list of variables");
        for (auto& [v, ts] : typed_list(f.children[1].children, 0)) {
          if (v.empty() || v[0] != '?') fail(f.children[1], "variable " + v + " must start with '?'");
          check_types(f.children[1], ts);
          // Each quantifier's variable is its own: a name the action already
          // binds (a parameter, a precondition's exists) is renamed.
          std::string name = v;
          while (used_variables_.contains(name)) name += "'";
          used_variables_.insert(name);
          Handle var = kb_.add_node(types::kVariableNode, name);
          inner_vars[v] = var;
          inner.decl.push_back(
              kb_.add_link(types::kTypedVariableLink, {var, kb_.add_node(types::kTypeNode, "ConceptNode")}));
          inner.cond.push_back(kb_.add_link(
              types::kPresentLink, {kb_.add_link(types::kInheritanceLink, {var, concept_node(type_name(ts))})}));
        }
      } else {
        std::vector<Handle>* outer = existential_;
        existential_ = &inner.decl;
        condition(f.children[1], inner_vars, inner.cond, false);
        existential_ = outer;
      }
      std::vector<Handle> atoms;
      effect(f.children[2], inner_vars, atoms, top, &inner);
      if (atoms.empty()) return;
      std::vector<Handle> bind{kb_.add_link(types::kVariableList, inner.decl), kb_.add_link(types::kAndLink, inner.cond)};
      bind.insert(bind.end(), atoms.begin(), atoms.end());
      top.push_back(kb_.add_link(types::kBindLink, bind));
      return;
    }
    if (h == "and") {
      for (std::size_t i = 1; i < f.children.size(); ++i) effect(f.children[i], vars, out, top, scope);
    } else if (h == "increase" && scope != nullptr) {
      fail(f, "a cost inside forall or when: atomplan reads one (increase (total-cost) ...) an action, unconditional");
    } else if (h == "not") {
      if (f.children.size() != 2) fail(f, "(not <atom>)");
      out.push_back(kb_.add_pending_delete(fact(f.children[1], vars)));
    } else if (h == "increase") {
      cost_effect(f);
    } else if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down") {
      fail(f, "unsupported effect (" + std::string(h) + " ...): atomplan reads (increase (total-cost) ...) alone "
              "(:numeric-fluents is not read)");
    } else {
      out.push_back(fact(f, vars));
    }
  }

  // An action's parts: :parameters, :precondition, :effect (each optional).
  struct ActionParts {
    const Sexp* params = nullptr;
    const Sexp* pre = nullptr;
    const Sexp* eff = nullptr;
  };
  ActionParts action_parts(const Sexp& a) {
    ActionParts parts;
    for (std::size_t i = 2; i < a.children.size(); i += 2) {
      const std::string& key = symbol(a.children[i], "an action key (:parameters, :precondition, :effect)");
      if (i + 1 >= a.children.size()) fail(a.children[i], key + " needs a value");
      const Sexp* v = &a.children[i + 1];
      if (key == ":parameters") {
        parts.params = v;
      } else if (key == ":precondition") {
        parts.pre = v;
      } else if (key == ":effect") {
        parts.eff = v;
      } else {
        fail(a.children[i], "unsupported action key " + key);
      }
    }
    return parts;
  }

  // The parameters as typed variables, each with the clause of its type.
  void parameters(const Sexp* params, std::map<std::string, Handle>& vars, std::vector<Handle>& decl,
                  std::vector<Handle>& clauses, std::vector<Handle>& param_vars) {
    if (params == nullptr) return;
    if (params->kind != Sexp::Kind::kList) fail(*params, ":parameters takes a list");
    for (auto& [v, ts] : typed_list(params->children, 0)) {
      if (v.empty() || v[0] != '?') fail(*params, "parameter " + v + " must start with '?'");
      check_types(*params, ts);
      Handle var = kb_.add_node(types::kVariableNode, v);
      vars[v] = var;
      param_vars.push_back(var);
      decl.push_back(kb_.add_link(types::kTypedVariableLink, {var, kb_.add_node(types::kTypeNode, "ConceptNode")}));
      clauses.push_back(kb_.add_link(
          types::kPresentLink, {kb_.add_link(types::kInheritanceLink, {var, concept_node(type_name(ts))})}));
    }
  }

  // With (:metric minimize (total-cost)) each action declares its cost: a
  // number, or a variable that a precondition on the static function's
  // fact binds, (Evaluation (Predicate "road-length") (List ?a ?b ?cost)).
  // Without a metric the costs are ignored, as Fast Downward does.
  Handle action_cost(const std::map<std::string, Handle>& vars, std::vector<Handle>& decl,
                     std::vector<Handle>& clauses) {
    if (!costs_) return Handle();
    if (cost_.term == nullptr) return kb_.add_node(types::kNumberNode, atomese::format_number(cost_.given ? cost_.value : 0));
    std::string vname = "?cost";
    while (vars.contains(vname)) vname += "-";
    Handle var = kb_.add_node(types::kVariableNode, vname);
    decl.push_back(kb_.add_link(types::kTypedVariableLink, {var, kb_.add_node(types::kTypeNode, "NumberNode")}));
    std::vector<Handle> args;
    for (std::size_t i = 1; i < cost_.term->children.size(); ++i) args.push_back(argument(cost_.term->children[i], vars));
    args.push_back(var);
    clauses.push_back(kb_.add_link(
        types::kPresentLink,
        {kb_.add_link(types::kEvaluationLink, {kb_.add_node(types::kPredicateNode, std::string(cost_.term->head())),
                                               kb_.add_link(types::kListLink, args)})}));
    return var;
  }

  void action(const Sexp& a) {
    if (a.children.size() < 2) fail(a, "(:action name ...)");
    const std::string& name = symbol(a.children[1], "an action name");
    if (auto [it, fresh] = action_lines_.try_emplace(name, a.line); !fresh) {
      fail(a.children[1], "action " + name + " is already defined (line " + std::to_string(it->second) + ")");
    }
    const ActionParts parts = action_parts(a);
    std::map<std::string, Handle> vars;
    std::vector<Handle> decl, clauses, param_vars;
    parameters(parts.params, vars, decl, clauses, param_vars);
    used_variables_.clear();
    for (const auto& [v, var] : vars) used_variables_.insert(v);
    existential_ = &decl;
    if (parts.pre != nullptr) condition(*parts.pre, vars, clauses, false);
    existential_ = nullptr;
    std::vector<Handle> effects;
    cost_ = {};
    if (parts.eff != nullptr) {
      std::vector<Handle> conditional;
      effect(*parts.eff, vars, effects, conditional);
      effects.insert(effects.end(), conditional.begin(), conditional.end());
    }
    if (effects.empty()) fail(a, "action " + name + " has no effects");
    const Handle cost = action_cost(vars, decl, clauses);
    std::vector<Handle> query{kb_.add_link(types::kVariableList, decl), kb_.add_link(types::kAndLink, clauses)};
    query.insert(query.end(), effects.begin(), effects.end());
    Handle schema = kb_.add_node(types::kDefinedSchemaNode, name);
    top_.push_back(kb_.add_link(types::kDefineLink, {schema, kb_.add_link(types::kQueryLink, query)}));
    top_.push_back(kb_.add_link(
        types::kEvaluationLink,
        {kb_.add_node(types::kPredicateNode, "parameters"),
         kb_.add_link(types::kListLink, {schema, kb_.add_link(types::kListLink, param_vars)})}));
    if (cost) {
      top_.push_back(kb_.add_link(types::kEvaluationLink,
                                  {kb_.add_node(types::kPredicateNode, "cost"), kb_.add_link(types::kListLink, {schema, cost})}));
    }
  }

  static double number_of(const Sexp& n) {
    double d = 0;
    auto res = std::from_chars(n.text.data(), n.text.data() + n.text.size(), d);
    if (res.ec != std::errc() || res.ptr != n.text.data() + n.text.size() || !std::isfinite(d) || d < 0) {
      fail(n, "a cost is a number of at least 0");
    }
    return d;
  }

  // (= (f a b) N) of the problem's init: the fact (Evaluation (Predicate f)
  // (List a b (Number N))); (= (total-cost) 0) starts the count.
  void function_value(const Sexp& f) {
    if (f.children.size() != 3 || f.children[1].kind != Sexp::Kind::kList || f.children[1].head().empty() ||
        f.children[2].kind != Sexp::Kind::kNumber) {
      fail(f, "a function's value is (= (name arg...) number)");
    }
    const Sexp& term = f.children[1];
    const std::string name(term.head());
    auto it = functions_.find(name);
    if (it == functions_.end()) fail(term, "unknown function " + name);
    const double v = number_of(f.children[2]);
    if (name == "total-cost") {
      if (v != 0) fail(f, "(total-cost) starts at 0");
      return;
    }
    if (it->second != term.children.size() - 1) {
      fail(term, "function " + name + " takes " + std::to_string(it->second) + " arguments");
    }
    std::vector<Handle> args;
    for (std::size_t i = 1; i < term.children.size(); ++i) args.push_back(argument(term.children[i], {}));
    args.push_back(kb_.add_node(types::kNumberNode, atomese::format_number(v)));
    top_.push_back(kb_.add_link(types::kEvaluationLink,
                                {kb_.add_node(types::kPredicateNode, name), kb_.add_link(types::kListLink, args)}));
  }

  struct Cost {
    bool given = false;
    double value = 1;
    const Sexp* term = nullptr;  // (f ?x ...)
  };
  Cost cost_;  // of the action being translated
  bool costs_ = false;  // (:metric minimize (total-cost))
  std::map<std::string, std::size_t> functions_;

  AtomSpace& kb_;
  std::map<std::string, std::string> parent_;
  std::map<std::string, std::vector<std::string>> either_;
  std::map<std::string, std::size_t> predicates_;
  std::set<std::string> objects_;
  std::set<std::pair<std::string, std::string>> typed_;
  // Where an exists in a conjunction declares its variables (the action's
  // or the conditional effect's declaration; null for the goal, whose free
  // variables are its own), and the names taken.
  std::vector<Handle>* existential_ = nullptr;
  std::set<std::string> used_variables_;
  static constexpr std::size_t kMaxFormulaNodes = 1'000'000;
  std::size_t formula_nodes_ = 0;
  const StopFlag* stop_ = nullptr;
  std::vector<const Sexp*> actions_;
  std::vector<Handle> top_;
  std::map<std::string, int> action_lines_;  // action name -> the line of its (:action ...)
};

// In PDDL a '?' starts a variable wherever it stands, as FF and Fast
// Downward read it: "(aircraft?a)" is the predicate aircraft and the variable
// ?a (the s-expression reader, made for Scheme, reads one symbol).
void split_variables(Sexp& s) {
  for (Sexp& c : s.children) split_variables(c);
  if (std::none_of(s.children.begin(), s.children.end(), [](const Sexp& c) {
        return c.kind == Sexp::Kind::kSymbol && c.text.find('?', 1) != std::string::npos;
      })) {
    return;
  }
  std::vector<Sexp> out;
  for (Sexp& c : s.children) {
    const std::size_t q = c.kind == Sexp::Kind::kSymbol ? c.text.find('?', 1) : std::string::npos;
    if (q == std::string::npos) {
      out.push_back(std::move(c));
      continue;
    }
    for (std::size_t from = 0; from < c.text.size();) {
      const std::size_t to = std::min(c.text.find('?', from + 1), c.text.size());
      Sexp part = c;
      part.text = c.text.substr(from, to - from);
      part.column = c.column + static_cast<int>(from);
      out.push_back(std::move(part));
      from = to;
    }
  }
  s.children = std::move(out);
}

// `text` holds the file's contents; it is lowered in place (PDDL ignores case).
Result<Sexp> parse_one(const std::string& path, std::string& text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  Result<std::vector<Sexp>> forms = atomese::parse_sexps(text, path);
  if (!forms) return forms.error();
  for (Sexp& f : *forms) split_variables(f);
  if (forms->size() != 1) return Error{"a PDDL file holds one (define ...)", path, forms->empty() ? 1 : (*forms)[1].line,
                                       forms->empty() ? 1 : (*forms)[1].column};
  return std::move((*forms)[0]);
}

}  // namespace

bool is_pddl_file(const std::string& path) {
  return path.size() > 5 && path.substr(path.size() - 5) == ".pddl";
}

Result<std::vector<Handle>> translate(AtomSpace& kb, const std::string& domain_file, const std::string& problem_file,
                                      const StopFlag* stop) {
  Result<std::string> d = atomese::read_file(domain_file);
  if (!d) return d.error();
  Result<std::string> p = atomese::read_file(problem_file);
  if (!p) return p.error();
  return translate_text(kb, d.value(), p.value(), domain_file, problem_file, stop);
}

Result<std::vector<Handle>> translate_text(AtomSpace& kb, std::string dtext, std::string ptext,
                                           const std::string& domain_file, const std::string& problem_file,
                                           const StopFlag* stop) {
  Result<Sexp> d = parse_one(domain_file, dtext);
  if (!d) return d.error();
  Result<Sexp> p = parse_one(problem_file, ptext);
  if (!p) return p.error();
  Translator tr(kb, stop);
  const std::string* at = &domain_file;
  try {
    tr.domain(d.value());
    at = &problem_file;
    tr.problem(p.value());
    at = &domain_file;
    tr.actions();
  } catch (const Failure& f) {
    return Error{f.message, *at, f.line, f.column, f.limit};
  } catch (const atomspace::AtomSpaceError& e) {
    return Error{e.what(), *at};
  }
  return tr.take_top();
}

}  // namespace atomplan::pddl
