#include "pddl/export.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomese/writer.h"
#include "query/executor.h"

namespace atomplan::pddl {
namespace {

namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::Handle;

// A valid PDDL name from any text: letters, digits, '-' and '_', starting
// with a letter.
std::string pddl_name(std::string_view text) {
  std::string s;
  for (char c : text) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "x" + s;
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Unique names in one PDDL namespace (case-insensitive).
class Names {
 public:
  // The name for `key`, made from `wanted`.
  const std::string& get(const std::string& key, std::string_view wanted) {
    auto it = by_key_.find(key);
    if (it != by_key_.end()) return it->second;
    std::string base = pddl_name(wanted), name = base;
    for (int n = 2; used_.contains(lower(name)); ++n) name = base + "-" + std::to_string(n);
    used_.insert(lower(name));
    if (name != wanted) renamed_.emplace_back(std::string(wanted), name);
    return by_key_.emplace(key, name).first->second;
  }
  const std::vector<std::pair<std::string, std::string>>& renamed() const { return renamed_; }

 private:
  std::map<std::string, std::string> by_key_;
  std::set<std::string> used_;
  std::vector<std::pair<std::string, std::string>> renamed_;
};

class Exporter {
 public:
  explicit Exporter(const planner::Task& task) : task_(task), kb_(*task.kb) {}

  Result<PddlTask> run(const std::string& domain_name, const std::string& problem_name) {
    const std::string dname = pddl_name(domain_name);
    // Actions first: their constants are the domain's.
    std::vector<ActionText> actions;
    for (const planner::Action& a : task_.actions) {
      auto text = action(a);
      if (!text) return text.error();
      actions.push_back(std::move(text.value()));
    }
    constants_ = objects_;
    auto init = init_facts();
    if (!init) return init.error();
    auto g = goal();
    if (!g) return g.error();
    typed_ = use_types();
    const std::string header = renaming_header();
    return PddlTask{header + domain_text(dname, actions),
                    header + problem_text(dname, pddl_name(problem_name), init.value(), g.value())};
  }

 private:
  using VarNames = absl::flat_hash_map<Handle, std::string>;

  std::string show(Handle h) const { return atomese::write_compact(kb_, h); }

  std::string type_name(atomspace::Type t) {
    std::string n = lower(atomspace::TypeRegistry::instance().info(t).short_name);
    if (std::find(type_names_.begin(), type_names_.end(), n) == type_names_.end()) type_names_.push_back(n);
    return n;
  }

  const std::string& object(Handle n) {
    objects_.insert(n);
    return objects_names_.get(std::to_string(n.id), kb_.name(n));
  }

  const std::string& predicate(const std::string& key, std::string_view wanted, std::size_t arity) {
    const std::string& p = names_.get(key + "/" + std::to_string(arity), wanted);
    predicates_.emplace(p, arity);
    return p;
  }

  // An argument: a node (an object) or one of `vars`.
  Result<std::string> argument(Handle h, const VarNames& vars) {
    if (kb_.type(h) == types::kVariableNode) {
      auto it = vars.find(h);
      if (it == vars.end()) return Error{"the variable " + show(h) + " is not declared"};
      return it->second;
    }
    if (!kb_.is_node(h)) return Error{show(h) + " is a link, and a PDDL argument must be an object"};
    return object(h);
  }

  // A fact or a fact pattern as a PDDL atom.
  Result<std::string> literal(Handle h, const VarNames& vars) {
    if (kb_.is_node(h)) return Error{"the node " + show(h) + " is not a fact"};
    auto out = kb_.outgoing(h);
    std::string pred;
    std::vector<Handle> args;
    if (kb_.type(h) == types::kEvaluationLink && out.size() == 2 && kb_.type(out[0]) == types::kPredicateNode) {
      if (kb_.type(out[1]) == types::kListLink) {
        auto list = kb_.outgoing(out[1]);
        args.assign(list.begin(), list.end());
      } else {
        args.push_back(out[1]);
      }
      pred = predicate("E " + std::string(kb_.name(out[0])), kb_.name(out[0]), args.size());
    } else if (kb_.type(h) == types::kInheritanceLink && out.size() == 2 && kb_.type(out[1]) == types::kConceptNode) {
      args.push_back(out[0]);
      pred = predicate("I " + std::string(kb_.name(out[1])), kb_.name(out[1]), 1);
    } else {
      std::string t = lower(std::string(atomspace::type_name(kb_.type(h))));
      args.assign(out.begin(), out.end());
      pred = predicate("L " + t, t, args.size());
    }
    std::string s = "(" + pred;
    for (Handle a : args) {
      auto arg = argument(a, vars);
      if (!arg) return Error{"cannot write " + show(h) + " as PDDL: " + arg.error().message};
      s += " " + arg.value();
    }
    return s + ")";
  }

  // A precondition or goal clause, appended to `out`; `negated` under an
  // AbsentLink or NotLink.
  Status condition(Handle c, bool negated, const VarNames& vars, std::vector<std::string>& out) {
    const atomspace::Type t = kb_.type(c);
    auto members = kb_.outgoing(c);
    if (t == types::kPresentLink || t == types::kAbsentLink) {
      for (Handle m : members) {
        if (Status s = condition(m, negated != (t == types::kAbsentLink), vars, out); !s) return s;
      }
      return Ok{};
    }
    if (t == types::kNotLink && members.size() == 1) return condition(members[0], !negated, vars, out);
    if (t == types::kAndLink && !negated) {
      for (Handle m : members) {
        if (Status s = condition(m, false, vars, out); !s) return s;
      }
      return Ok{};
    }
    if ((t == types::kEqualLink || t == types::kIdenticalLink) && members.size() == 2) {
      auto a = argument(members[0], vars);
      auto b = argument(members[1], vars);
      if (!a || !b) return Error{"cannot write " + show(c) + " as PDDL: " + (!a ? a : b).error().message};
      equality_ = true;
      std::string eq = "(= " + a.value() + " " + b.value() + ")";
      if (negated) negative_ = true;
      out.push_back(negated ? "(not " + eq + ")" : eq);
      return Ok{};
    }
    if (t == types::kOrLink || t == types::kAndLink || t == types::kNotLink || t == types::kTrueLink ||
        t == types::kFalseLink) {
      auto f = formula(c, negated, vars);
      if (!f) return f.error();
      disjunctive_ = true;
      out.push_back(f.value());
      return Ok{};
    }
    if (t == types::kChoiceLink || t == types::kAlwaysLink || t == types::kGreaterThanLink) {
      return Error{"PDDL has no equivalent of " + show(c)};
    }
    auto lit = literal(c, vars);
    if (!lit) return lit.error();
    if (negated) negative_ = true;
    out.push_back(negated ? "(not " + lit.value() + ")" : lit.value());
    return Ok{};
  }

  // An evaluable formula (AndLink, OrLink, NotLink of PresentLink,
  // AbsentLink, EqualLink and atoms) as a PDDL formula, negated when
  // `negated` (the negation written at the atoms).
  Result<std::string> formula(Handle c, bool negated, const VarNames& vars) {
    const atomspace::Type t = kb_.type(c);
    auto members = kb_.outgoing(c);
    auto junction = [&](bool all, bool neg, bool literals) -> Result<std::string> {
      if (members.size() == 1) return literals ? literal_text(members[0], neg, vars) : formula(members[0], neg, vars);
      std::string s = (all != neg) ? "(and" : "(or";
      for (Handle m : members) {
        Result<std::string> part = literals ? literal_text(m, neg, vars) : formula(m, neg, vars);
        if (!part) return part;
        s += " " + part.value();
      }
      return s + ")";
    };
    switch (t) {
      case types::kTrueLink: return std::string(negated ? "(or)" : "(and)");
      case types::kFalseLink: return std::string(negated ? "(and)" : "(or)");
      case types::kAndLink: return junction(true, negated, false);
      case types::kOrLink: return junction(false, negated, false);
      case types::kNotLink: return junction(true, !negated, false);
      case types::kPresentLink: return junction(true, negated, true);
      case types::kAbsentLink: return junction(true, !negated, true);
      default: break;
    }
    std::vector<std::string> out;
    if (Status st = condition(c, negated, vars, out); !st) return st.error();
    if (out.size() != 1) return Error{"cannot write " + show(c) + " as one PDDL formula"};
    return out[0];
  }
  Result<std::string> literal_text(Handle atom, bool negated, const VarNames& vars) {
    auto lit = literal(atom, vars);
    if (!lit) return lit;
    if (negated) negative_ = true;
    return negated ? "(not " + lit.value() + ")" : lit.value();
  }

  static std::string conjunction(const std::vector<std::string>& parts, const std::string& indent) {
    if (parts.size() == 1) return parts[0];
    std::string s = "(and";
    for (const std::string& p : parts) s += "\n" + indent + p;
    return s + ")";
  }

  struct ActionText {
    std::string name;
    std::vector<std::pair<std::string, const query::Variable*>> params;
    std::vector<std::string> pre, eff;
  };

  std::string render(const ActionText& a, bool typed) {
    std::string s = "  (:action " + a.name + "\n    :parameters (";
    for (std::size_t i = 0; i < a.params.size(); ++i) {
      const auto& [name, v] = a.params[i];
      s += (i ? " " : "") + name;
      if (!typed) continue;
      if (!v->typed) {
        s += " - object";
      } else if (v->types.size() == 1) {
        s += " - " + type_name(v->types[0]);
      } else {
        s += " - (either";
        for (atomspace::Type t : v->types) s += " " + type_name(t);
        s += ")";
      }
    }
    s += ")\n";
    if (!a.pre.empty()) s += "    :precondition " + conjunction(a.pre, "      ") + "\n";
    return s + "    :effect " + conjunction(a.eff, "      ") + ")\n";
  }

  Result<ActionText> action(const planner::Action& a) {
    auto err = [&](const std::string& m) { return Error{"action \"" + a.name + "\": " + m}; };
    auto parts = query::split_query(kb_, a.query);
    if (!parts) return err(parts.error().message);
    VarNames vars;
    Names local;
    ActionText text;
    text.name = names_.get("A " + a.name, a.name);
    for (const query::Variable& v : a.pattern.variables()) {
      if (v.glob) return err("a GlobNode has no PDDL equivalent");
      std::string n(kb_.name(v.atom));
      if (!n.empty() && n[0] == '$') n.erase(0, 1);
      std::string pname = "?" + local.get(std::to_string(v.atom.id), n);
      vars.emplace(v.atom, pname);
      text.params.emplace_back(pname, &v);
      const bool is_cost = &v - a.pattern.variables().data() == a.cost_variable;  // a number, not a parameter
      if (v.typed && !is_cost) declared_types_.push_back(v.types);
    }
    std::vector<std::string>& pre = text.pre;
    const std::vector<Handle> clauses = conjuncts(parts->body);
    // A cost variable is the last argument of the clause that binds it: a
    // static function's value, (= (road-length a b) 3) in PDDL.
    Handle cost_clause, cost_var;
    std::string cost_term;
    if (a.cost_variable >= 0) {
      cost_var = a.pattern.variables()[static_cast<std::size_t>(a.cost_variable)].atom;
      for (Handle c : clauses) {
        if (auto term = function_term(c, cost_var, vars)) {
          cost_clause = c;
          cost_term = *term;
          break;
        }
      }
      if (!cost_clause) {
        return err("its cost variable " + show(cost_var) +
                   " is not the last argument of a precondition (Evaluation (Predicate F) (List ... " + show(cost_var) +
                   ")), which PDDL would write (F ...)");
      }
      std::erase_if(text.params, [&](const auto& p) { return p.second->atom == cost_var; });
    }
    for (Handle c : clauses) {
      if (c == cost_clause) continue;
      if (Status s = condition(c, false, vars, pre); !s) return err(s.error().message);
    }
    // A variable in no positive precondition would be existential in
    // OpenCog but a free parameter in PDDL.
    for (const query::Variable& v : a.pattern.variables()) {
      if (v.atom == cost_var) continue;
      const std::string& n = vars.at(v.atom);
      bool bound = std::any_of(pre.begin(), pre.end(), [&](const std::string& p) {
        return p.rfind("(not", 0) != 0 && p.rfind("(=", 0) != 0 && mentions(p, n);
      });
      if (!bound && !v.typed) return err("the variable " + show(v.atom) + " is in no positive precondition");
    }
    std::vector<std::string>& eff = text.eff;
    for (Handle rw : parts->rewrites) {
      if (kb_.type(rw) == types::kBindLink) {
        auto ce = conditional_effect(rw, vars);
        if (!ce) return err(ce.error().message);
        eff.push_back(ce.value());
        continue;
      }
      const bool del = kb_.type(rw) == types::kDeleteLink;
      std::vector<Handle> atoms;
      if (del) {
        auto o = kb_.outgoing(rw);
        atoms.assign(o.begin(), o.end());
      } else {
        atoms.push_back(rw);
      }
      for (Handle x : atoms) {
        auto lit = literal(x, vars);
        if (!lit) return err("effect " + show(x) + ": " + lit.error().message);
        eff.push_back(del ? "(not " + lit.value() + ")" : lit.value());
      }
    }
    if (task_.has_costs) {
      eff.push_back("(increase (total-cost) " + (cost_var ? cost_term : planner::cost_text(a.cost)) + ")");
    }
    return text;
  }

  // A conditional effect, (BindLink (VariableList own...) condition atoms...),
  // as (forall (?own...) (when <condition> <atoms>)); without variables of
  // its own, the when alone.
  Result<std::string> conditional_effect(Handle bind, const VarNames& outer) {
    auto parts = query::split_query(kb_, bind);
    if (!parts) return parts.error();
    VarNames vars = outer;
    std::vector<std::string> own;
    std::vector<Handle> decls;
    if (parts->vardecl) {
      if (kb_.type(parts->vardecl) == types::kVariableList) {
        auto d = kb_.outgoing(parts->vardecl);
        decls.assign(d.begin(), d.end());
      } else {
        decls.push_back(parts->vardecl);
      }
    }
    for (Handle d : decls) {
      Handle v = kb_.type(d) == types::kTypedVariableLink ? kb_.outgoing(d)[0] : d;
      if (kb_.type(v) != types::kVariableNode) return Error{"the conditional effect " + show(bind) + " has a GlobNode"};
      std::string n(kb_.name(v));
      if (!n.empty() && n[0] == '$') n.erase(0, 1);
      if (!n.empty() && n[0] == '?') n.erase(0, 1);
      std::string name = "?" + effect_names_.get(std::to_string(v.id), n);
      vars[v] = name;
      own.push_back(name);
    }
    std::vector<std::string> cond, atoms;
    for (Handle c : conjuncts(parts->body)) {
      if (Status st = condition(c, false, vars, cond); !st) return Error{"the conditional effect " + show(bind) + ": " + st.error().message};
    }
    for (Handle rw : parts->rewrites) {
      const bool del = kb_.type(rw) == types::kDeleteLink;
      std::vector<Handle> xs;
      if (del) {
        auto o = kb_.outgoing(rw);
        xs.assign(o.begin(), o.end());
      } else {
        xs.push_back(rw);
      }
      for (Handle x : xs) {
        auto lit = literal(x, vars);
        if (!lit) return Error{"the conditional effect " + show(bind) + ": " + lit.error().message};
        atoms.push_back(del ? "(not " + lit.value() + ")" : lit.value());
      }
    }
    conditional_ = true;
    std::string body = cond.empty() ? conjunction(atoms, "        ")
                                    : "(when " + conjunction(cond, "          ") + " " + conjunction(atoms, "          ") + ")";
    if (own.empty()) return body;
    std::string decl;
    for (const std::string& n : own) decl += (decl.empty() ? "" : " ") + n;
    return "(forall (" + decl + ") " + body + ")";
  }

  // (Present (Evaluation (Predicate F) (List x... var))): F's value at x...
  // as PDDL writes it, "(F ?x...)" (F becomes a function); nullopt for
  // another clause.
  std::optional<std::string> function_term(Handle clause, Handle var, const VarNames& vars) {
    if (kb_.type(clause) != types::kPresentLink || kb_.outgoing(clause).size() != 1) return std::nullopt;
    auto [name, args] = function_parts(kb_.outgoing(clause)[0]);
    if (name.empty() || args.empty() || args.back() != var) return std::nullopt;
    std::string term = "(" + function(name, args.size() - 1);
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == var) return std::nullopt;
      auto arg = argument(args[i], vars);
      if (!arg) return std::nullopt;
      term += " " + arg.value();
    }
    return term + ")";
  }

  // An Evaluation of a predicate on a list: its name and arguments.
  std::pair<std::string, std::vector<Handle>> function_parts(Handle h) const {
    if (kb_.type(h) != types::kEvaluationLink || kb_.outgoing(h).size() != 2) return {};
    auto out = kb_.outgoing(h);
    if (kb_.type(out[0]) != types::kPredicateNode || kb_.type(out[1]) != types::kListLink) return {};
    auto list = kb_.outgoing(out[1]);
    return {std::string(kb_.name(out[0])), std::vector<Handle>(list.begin(), list.end())};
  }

  const std::string& function(const std::string& name, std::size_t arity) {
    const std::string& f = names_.get("F " + name + "/" + std::to_string(arity), name);
    functions_.emplace(f, arity);
    function_keys_.insert(name + "/" + std::to_string(arity));
    return f;
  }

  // A fact of a cost function, (Evaluation (Predicate F) (List a b (Number 3))),
  // as "(= (F a b) 3)"; nullopt for any other fact.
  std::optional<std::string> function_value(Handle fact) {
    auto [name, args] = function_parts(fact);
    if (name.empty() || args.empty() || kb_.type(args.back()) != types::kNumberNode) return std::nullopt;
    if (!function_keys_.contains(name + "/" + std::to_string(args.size() - 1))) return std::nullopt;
    std::string s = "(= (" + function(name, args.size() - 1);
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (!kb_.is_node(args[i])) return std::nullopt;
      s += " " + object(args[i]);
    }
    return s + ") " + std::string(kb_.name(args.back())) + ")";
  }

  static bool mentions(const std::string& lit, const std::string& var) {
    for (std::size_t at = lit.find(var); at != std::string::npos; at = lit.find(var, at + 1)) {
      std::size_t end = at + var.size();
      if (end == lit.size() || lit[end] == ' ' || lit[end] == ')') return true;
    }
    return false;
  }

  void variables_in(Handle h, std::vector<Handle>& out) const {
    if (kb_.type(h) == types::kVariableNode) {
      if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
      return;
    }
    if (!kb_.is_node(h)) {
      for (Handle o : kb_.outgoing(h)) variables_in(o, out);
    }
  }

  // The members of an AndLink, or the atom itself.
  std::vector<Handle> conjuncts(Handle body) const {
    if (kb_.type(body) != types::kAndLink) return {body};
    auto o = kb_.outgoing(body);
    return {o.begin(), o.end()};
  }

  Result<std::string> goal() {
    const std::vector<Handle> clauses = conjuncts(task_.goal_atom);
    // Variables of positive clauses are existential over the whole goal;
    // those only in an AbsentLink are "no such atom".
    std::vector<Handle> outer;
    for (Handle c : clauses) {
      if (kb_.type(c) != types::kAbsentLink) variables_in(c, outer);
    }
    VarNames vars;
    Names local;
    auto name_of = [&](Handle v) {
      std::string n(kb_.name(v));
      if (!n.empty() && n[0] == '$') n.erase(0, 1);
      return "?" + local.get(std::to_string(v.id), n);
    };
    for (Handle v : outer) vars.emplace(v, name_of(v));
    std::vector<std::string> parts;
    for (Handle c : clauses) {
      std::vector<Handle> own;
      if (kb_.type(c) == types::kAbsentLink) variables_in(c, own);
      std::erase_if(own, [&](Handle v) { return vars.contains(v); });
      if (own.empty()) {
        if (Status s = condition(c, false, vars, parts); !s) return Error{"goal: " + s.error().message};
        continue;
      }
      VarNames inner = vars;
      std::string decl;
      for (Handle v : own) {
        inner.emplace(v, name_of(v));
        decl += (decl.empty() ? "" : " ") + inner.at(v);
      }
      std::vector<std::string> lits;
      for (Handle m : kb_.outgoing(c)) {
        if (Status s = condition(m, false, inner, lits); !s) return Error{"goal: " + s.error().message};
      }
      existential_ = disjunctive_ = true;
      parts.push_back("(not (exists (" + decl + ") " + conjunction(lits, "      ") + "))");
    }
    std::string g = conjunction(parts, "    ");
    if (outer.empty()) return g;
    existential_ = true;
    std::string decl;
    for (Handle v : outer) decl += (decl.empty() ? "" : " ") + vars.at(v);
    return "(exists (" + decl + ") " + g + ")";
  }

  // Types are written when the objects, or the variables' declared types,
  // are of more than one atom type.
  bool use_types() {
    std::set<atomspace::Type> all;
    for (Handle o : objects_) all.insert(kb_.type(o));
    for (const auto& ts : declared_types_) all.insert(ts.begin(), ts.end());
    if (all.size() <= 1) {
      type_names_.clear();
      return false;
    }
    for (atomspace::Type t : all) type_name(t);
    return true;
  }

  // The problem's :init: the fluent and static facts (declarations left
  // out) and the cost functions' values, sorted.
  Result<std::vector<std::string>> init_facts() {
    std::vector<std::string> init;
    std::vector<Handle> facts = task_.initial;
    for (Handle f : task_.static_facts) {
      if (!planner::is_declaration(kb_, f)) facts.push_back(f);
    }
    for (Handle f : facts) {
      if (auto value = function_value(f)) {
        init.push_back(*value);
        continue;
      }
      auto lit = literal(f, {});
      if (!lit) return Error{"fact " + show(f) + ": " + lit.error().message};
      init.push_back(lit.value());
    }
    std::sort(init.begin(), init.end());
    return init;
  }

  // " a b - type1 c - type2" (or " a b c" untyped).
  std::string typed_list(const std::vector<Handle>& nodes) {
    std::map<std::string, std::vector<std::string>> by_type;
    for (Handle n : nodes) by_type[typed_ ? type_name(kb_.type(n)) : ""].push_back(object(n));
    std::string s;
    for (auto& [t, names] : by_type) {
      for (const std::string& n : names) s += " " + n;
      if (typed_) s += " - " + t;
    }
    return s;
  }

  // The objects of `set` not in `minus`, by their PDDL names.
  std::vector<Handle> sorted_objects(const absl::flat_hash_set<Handle>& set, const absl::flat_hash_set<Handle>& minus) {
    std::vector<Handle> v;
    for (Handle h : set) {
      if (!minus.contains(h)) v.push_back(h);
    }
    std::sort(v.begin(), v.end(), [&](Handle x, Handle y) { return object(x) < object(y); });
    return v;
  }

  std::string renaming_header() const {
    std::string header = ";; Written by atomplan export-pddl.\n";
    for (const Names* n : {&names_, &objects_names_}) {
      for (const auto& [from, to] : n->renamed()) header += ";; \"" + from + "\" is written " + to + "\n";
    }
    return header;
  }

  std::string requirements() const {
    std::string r = "  (:requirements :strips";
    if (typed_) r += " :typing";
    if (negative_) r += " :negative-preconditions";
    if (equality_) r += " :equality";
    if (existential_) r += " :existential-preconditions";
    if (disjunctive_) r += " :disjunctive-preconditions";
    if (task_.has_costs) r += " :action-costs";
    if (conditional_) r += " :conditional-effects";
    return r + ")\n";
  }

  // "(name ?a1 ... ?aN)": a predicate's or function's declaration.
  static std::string schema(const std::string& name, std::size_t arity) {
    std::string s = "(" + name;
    for (std::size_t i = 0; i < arity; ++i) s += " ?a" + std::to_string(i + 1);
    return s + ")";
  }

  std::string domain_text(const std::string& dname, const std::vector<ActionText>& actions) {
    std::string d = "(define (domain " + dname + ")\n" + requirements();
    if (typed_) {
      d += "  (:types";
      for (const std::string& t : type_names_) d += " " + t;
      d += ")\n";
    }
    std::vector<Handle> constants = sorted_objects(constants_, {});
    if (!constants.empty()) d += "  (:constants" + typed_list(constants) + ")\n";
    d += "  (:predicates";
    for (const auto& [p, arity] : predicates_) d += "\n    " + schema(p, arity);
    d += ")\n";
    if (task_.has_costs) {
      d += "  (:functions (total-cost) - number";
      for (const auto& [f, arity] : functions_) d += "\n    " + schema(f, arity) + " - number";
      d += ")\n";
    }
    for (const ActionText& a : actions) d += render(a, typed_);
    return d + ")\n";
  }

  std::string problem_text(const std::string& dname, const std::string& pname, const std::vector<std::string>& init,
                           const std::string& goal_text) {
    std::string p = "(define (problem " + pname + ")\n  (:domain " + dname + ")\n";
    std::vector<Handle> objects = sorted_objects(objects_, constants_);
    if (!objects.empty()) p += "  (:objects" + typed_list(objects) + ")\n";
    p += "  (:init";
    for (const std::string& f : init) p += "\n    " + f;
    if (task_.has_costs) p += "\n    (= (total-cost) 0)";
    p += ")\n  (:goal " + goal_text + ")";
    if (task_.has_costs) p += "\n  (:metric minimize (total-cost))";
    return p + ")\n";
  }

  const planner::Task& task_;
  const AtomSpace& kb_;
  Names names_;          // predicates and actions
  Names objects_names_;  // objects
  std::map<std::string, std::size_t> predicates_;
  std::map<std::string, std::size_t> functions_;  // cost functions: name -> arity
  std::set<std::string> function_keys_;           // their Atomese predicates, "name/arity"
  absl::flat_hash_set<Handle> objects_, constants_;
  std::vector<std::string> type_names_;
  std::vector<std::vector<atomspace::Type>> declared_types_;
  bool negative_ = false, equality_ = false, existential_ = false, disjunctive_ = false, conditional_ = false;
  bool typed_ = false;  // the export uses :typing (use_types)
  Names effect_names_;  // the variables of conditional effects
};

}  // namespace

Result<PddlTask> export_task(const planner::Task& task, const std::string& domain_name,
                             const std::string& problem_name) {
  return Exporter(task).run(domain_name, problem_name);
}

}  // namespace atomplan::pddl
