#include "query/pattern.h"

#include <algorithm>
#include <cstdlib>

#include "atomese/writer.h"
#include "query/opencog_order.h"

namespace atomplan::query {

namespace types = atomspace::types;
using atomspace::TypeRegistry;

class PatternCompiler {
 public:
  PatternCompiler(const AtomView& view, Pattern& p) : v_(view), p_(p) {}

  Status declare(Handle decl) {
    Type t = v_.type(decl);
    if (t == types::kVariableList || t == types::kVariableSet) {
      for (Handle d : v_.outgoing(decl)) {
        if (Status s = declare(d); !s) return s;
      }
      return Ok{};
    }
    if (t == types::kVariableNode || t == types::kGlobNode) {
      add_var(decl, false, {});
      return Ok{};
    }
    if (t == types::kTypedVariableLink) {
      auto out = v_.outgoing(decl);
      if (out.size() != 2 || (v_.type(out[0]) != types::kVariableNode && v_.type(out[0]) != types::kGlobNode)) {
        return err("TypedVariableLink needs a variable and a type", decl);
      }
      std::vector<Type> allowed;
      if (Status s = collect_types(out[1], allowed); !s) return s;
      add_var(out[0], true, std::move(allowed));
      return Ok{};
    }
    return err("not a variable declaration", decl);
  }

  Status collect_types(Handle spec, std::vector<Type>& allowed) {
    Type t = v_.type(spec);
    const auto& reg = TypeRegistry::instance();
    if (t == types::kTypeNode) {
      auto found = reg.find(v_.name(spec));
      if (!found) return err("unknown type in TypeNode", spec);
      allowed.push_back(*found);
      return Ok{};
    }
    if (reg.is_a(t, types::kTypeNode)) {  // TypeInhNode etc.: the type and its subtypes
      auto found = reg.find(v_.name(spec));
      if (!found) return err("unknown type", spec);
      for (std::size_t s = 0; s < reg.size(); ++s) {
        if (reg.is_a(static_cast<Type>(s), *found)) allowed.push_back(static_cast<Type>(s));
      }
      return Ok{};
    }
    if (t == types::kTypeChoice) {
      for (Handle c : v_.outgoing(spec)) {
        if (Status s = collect_types(c, allowed); !s) return s;
      }
      return Ok{};
    }
    return err("unsupported type restriction (use TypeNode or TypeChoice)", spec);
  }

  std::vector<Handle> variable_atoms() const {
    std::vector<Handle> atoms;
    for (const Variable& var : p_.vars_) atoms.push_back(var.atom);
    return atoms;
  }
  // Puts the variables in the order of `atoms` (the same variables).
  void reorder(const std::vector<Handle>& atoms) {
    std::vector<Variable> vars;
    for (Handle a : atoms) vars.push_back(std::move(p_.vars_[static_cast<std::size_t>(p_.variable_index(a))]));
    p_.vars_ = std::move(vars);
  }

  void add_var(Handle atom, bool typed, std::vector<Type> allowed) {
    if (p_.variable_index(atom) >= 0) return;
    Variable var;
    var.atom = atom;
    var.glob = v_.type(atom) == types::kGlobNode;
    var.typed = typed;
    var.types = std::move(allowed);
    p_.vars_.push_back(std::move(var));
  }

  void find_free(Handle h, bool quoted) {
    Type t = v_.type(h);
    if (v_.is_node(h)) {
      if (!quoted && (t == types::kVariableNode || t == types::kGlobNode)) add_var(h, false, {});
      return;
    }
    if (t == types::kQuoteLink) quoted = true;
    if (t == types::kUnquoteLink) quoted = false;
    for (Handle o : v_.outgoing(h)) find_free(o, quoted);
  }

  // Compiles `h` into a term; returns its index.
  int term(Handle h, bool quoted) {
    Type t = v_.type(h);
    if (!quoted && t == types::kQuoteLink && v_.outgoing(h).size() == 1) return term(v_.outgoing(h)[0], true);
    if (quoted && t == types::kUnquoteLink && v_.outgoing(h).size() == 1) return term(v_.outgoing(h)[0], false);
    Term tm;
    tm.atom = h;
    tm.type = t;
    int var = quoted ? -1 : p_.variable_index(h);
    if (var >= 0) {
      tm.kind = Term::Kind::kVar;
      tm.var = var;
      tm.vars = {var};
      tm.simple = !p_.vars_[static_cast<std::size_t>(var)].glob;
      return push(std::move(tm));
    }
    if (v_.is_node(h) || !needs_structure(h, quoted)) {
      tm.kind = Term::Kind::kConst;
      tm.simple = true;
      return push(std::move(tm));
    }
    tm.kind = (!quoted && t == types::kChoiceLink) ? Term::Kind::kChoice : Term::Kind::kLink;
    tm.unordered = TypeRegistry::instance().is_unordered(t);
    std::vector<int> children;
    for (Handle o : v_.outgoing(h)) children.push_back(term(o, quoted));
    for (int c : children) {
      const Term& ct = p_.terms_[static_cast<std::size_t>(c)];
      if (ct.kind == Term::Kind::kVar && p_.vars_[static_cast<std::size_t>(ct.var)].glob) tm.has_glob = true;
      for (int vv : ct.vars) {
        if (std::find(tm.vars.begin(), tm.vars.end(), vv) == tm.vars.end()) tm.vars.push_back(vv);
      }
    }
    tm.simple = tm.kind == Term::Kind::kLink && !tm.unordered && !tm.has_glob &&
                std::all_of(children.begin(), children.end(),
                            [&](int c) { return p_.terms_[static_cast<std::size_t>(c)].simple; });
    tm.children = std::move(children);
    return push(std::move(tm));
  }

  // A link needs a structured term when a declared variable or a quote occurs inside.
  bool needs_structure(Handle h, bool quoted) const {
    if (v_.is_node(h)) return !quoted && p_.variable_index(h) >= 0;
    Type t = v_.type(h);
    if (t == types::kQuoteLink || t == types::kUnquoteLink) return true;
    if (!v_.table().has_variables(h)) return false;
    for (Handle o : v_.outgoing(h)) {
      if (needs_structure(o, quoted)) return true;
    }
    return false;
  }

  int push(Term tm) {
    p_.terms_.push_back(std::move(tm));
    return static_cast<int>(p_.terms_.size() - 1);
  }

  Status body(Handle b) {
    Type t = v_.type(b);
    if (t == types::kAndLink) {
      for (Handle c : v_.outgoing(b)) {
        if (Status s = body(c); !s) return s;
      }
      return Ok{};
    }
    if (t == types::kPresentLink) {
      for (Handle c : v_.outgoing(b)) add_clause(c);
      return Ok{};
    }
    if (t == types::kAbsentLink) {
      for (Handle c : v_.outgoing(b)) add_check(Check::Kind::kAbsent, c);
      return Ok{};
    }
    if (t == types::kAlwaysLink) {
      p_.has_always_ = true;
      for (Handle c : v_.outgoing(b)) add_check(Check::Kind::kAlways, c);
      return Ok{};
    }
    if (v_.is_node(b) && (t == types::kDefinedPredicateNode || t == types::kDefinedSchemaNode)) {
      const auto* space = dynamic_cast<const atomspace::AtomSpace*>(&v_);
      Handle def = space ? space->definition(b) : Handle();
      if (!def) return err("no DefineLink defines this", b);
      if (v_.type(def) == types::kLambdaLink && v_.outgoing(def).size() == 2) def = v_.outgoing(def)[1];
      return body(def);
    }
    if (is_evaluable(b)) {
      if (Status s = check_evaluable(b); !s) return s;
      add_check(Check::Kind::kEvaluate, b);
      return Ok{};
    }
    add_clause(b);
    return Ok{};
  }

  static bool is_evaluable(Type t) {
    return t == types::kEqualLink || t == types::kIdenticalLink || t == types::kGreaterThanLink ||
           t == types::kNotLink || t == types::kOrLink || t == types::kTrueLink || t == types::kFalseLink ||
           t == types::kSatisfactionLink || t == types::kSequentialAndLink || t == types::kSequentialOrLink;
  }
  bool is_evaluable(Handle h) const {
    Type t = v_.type(h);
    if (is_evaluable(t)) return true;
    if (t == types::kEvaluationLink && !v_.outgoing(h).empty()) {
      return v_.type(v_.outgoing(h)[0]) == types::kGroundedPredicateNode;
    }
    return false;
  }

  Status check_evaluable(Handle h) {
    Type t = v_.type(h);
    if (t == types::kSatisfactionLink) return err("SatisfactionLink nested in a query is not supported", h);
    if (t == types::kEvaluationLink && v_.type(v_.outgoing(h)[0]) == types::kGroundedPredicateNode) {
      return err("GroundedPredicateNode \"" + std::string(v_.name(v_.outgoing(h)[0])) +
                     "\" would run Scheme or Python code, which atomplan does not embed",
                 h);
    }
    if (t == types::kNotLink || t == types::kOrLink || t == types::kSequentialAndLink ||
        t == types::kSequentialOrLink) {
      for (Handle o : v_.outgoing(h)) {
        if (is_evaluable(o)) {
          if (Status s = check_evaluable(o); !s) return s;
        }
      }
    }
    return Ok{};
  }

  void add_clause(Handle h) {
    int t = term(h, false);
    const Term& tm = p_.terms_[static_cast<std::size_t>(t)];
    if (tm.kind == Term::Kind::kConst) {
      p_.constants_.push_back(h);
      return;
    }
    Clause c;
    c.term = t;
    c.vars = tm.vars;
    if (tm.kind == Term::Kind::kChoice) {
      c.alternatives = tm.children;
    } else {
      c.alternatives = {t};
    }
    for (int alt : c.alternatives) c.anchors.push_back(p_.anchors_of(alt));
    p_.clauses_.push_back(std::move(c));
  }

  void add_check(Check::Kind kind, Handle h) {
    Check c;
    c.kind = kind;
    c.term = term(h, false);
    c.vars = p_.terms_[static_cast<std::size_t>(c.term)].vars;
    p_.checks_.push_back(std::move(c));
  }

  Status err(std::string msg, Handle at) const {
    return Error{msg + ": " + atomese::write_compact(v_, at)};
  }

 private:
  const AtomView& v_;
  Pattern& p_;
};

int Pattern::variable_index(Handle var) const {
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    if (vars_[i].atom == var) return static_cast<int>(i);
  }
  return -1;
}

Pattern Pattern::without_checks(const std::function<bool(const Check&)>& drop) const {
  Pattern p = *this;
  std::erase_if(p.checks_, drop);
  p.has_always_ = std::any_of(p.checks_.begin(), p.checks_.end(), [](const Check& c) { return c.kind == Check::Kind::kAlways; });
  return p;
}

Pattern Pattern::without_negative_checks() const {
  Pattern p = *this;
  std::erase_if(p.checks_, [](const Check& c) { return c.kind != Check::Kind::kEvaluate; });
  p.has_always_ = false;
  return p;
}

namespace {
// The truth of a closed evaluable atom that no state can change; false in
// `is_static` when it depends on what the space holds.
bool static_truth(const AtomView& v, Handle h, bool& is_static) {
  auto out = v.outgoing(h);
  switch (v.type(h)) {
    case types::kTrueLink: return true;
    case types::kFalseLink: return false;
    case types::kEqualLink:
    case types::kIdenticalLink: return std::all_of(out.begin(), out.end(), [&](Handle o) { return o == out[0]; });
    case types::kGreaterThanLink: {
      if (out.size() != 2 || v.type(out[0]) != types::kNumberNode || v.type(out[1]) != types::kNumberNode) break;
      const std::string a(v.name(out[0])), b(v.name(out[1]));
      return std::strtod(a.c_str(), nullptr) > std::strtod(b.c_str(), nullptr);
    }
    case types::kNotLink:
      return !std::all_of(out.begin(), out.end(), [&](Handle o) { return static_truth(v, o, is_static); });
    case types::kAndLink:
    case types::kSequentialAndLink:
      return std::all_of(out.begin(), out.end(), [&](Handle o) { return static_truth(v, o, is_static); });
    case types::kOrLink:
    case types::kSequentialOrLink:
      return std::any_of(out.begin(), out.end(), [&](Handle o) { return static_truth(v, o, is_static); });
    default: break;
  }
  is_static = false;
  return false;
}
}  // namespace

std::vector<Handle> Pattern::fold_static_checks(const AtomView& view) {
  std::vector<Handle> false_checks;
  std::erase_if(checks_, [&](const Check& ch) {
    const Term& t = terms_[static_cast<std::size_t>(ch.term)];
    if (ch.kind != Check::Kind::kEvaluate || t.kind != Term::Kind::kConst) return false;
    bool is_static = true;
    bool holds = static_truth(view, t.atom, is_static);
    if (!is_static) return false;
    if (!holds) false_checks.push_back(t.atom);
    return true;
  });
  return false_checks;
}

void Pattern::use_opencog_space_semantics() {
  tv_evaluation_ = true;
  std::erase_if(checks_, [&](const Check& ch) {
    if (ch.kind != Check::Kind::kAbsent) return false;
    const Term& t = terms_[static_cast<std::size_t>(ch.term)];
    if (t.kind == Term::Kind::kConst) return true;
    return std::any_of(clauses_.begin(), clauses_.end(),
                       [&](const Clause& cl) { return terms_[static_cast<std::size_t>(cl.term)].atom == t.atom; });
  });
}

std::vector<Anchor> Pattern::anchors_of(int root) const {
  std::vector<Anchor> result;
  std::vector<std::pair<int, int>> path;
  auto walk = [&](auto&& self, int t) -> void {
    const Term& tm = terms_[static_cast<std::size_t>(t)];
    if (tm.kind == Term::Kind::kConst || tm.kind == Term::Kind::kVar) {
      if (tm.kind == Term::Kind::kVar && vars_[static_cast<std::size_t>(tm.var)].glob) return;
      result.push_back(Anchor{t, path});
      return;
    }
    if (tm.kind != Term::Kind::kLink || tm.has_glob) return;
    for (std::size_t i = 0; i < tm.children.size(); ++i) {
      path.emplace_back(t, static_cast<int>(i));
      self(self, tm.children[i]);
      path.pop_back();
    }
  };
  walk(walk, root);
  return result;
}

namespace {
// The variables: the declaration's, or else the free ones of body and scope.
// In OpenCog's order (`opencog_terms`, the terms it orders them by, not
// empty) when there is no declaration or a VariableSet.
Status declare_variables(const AtomView& view, PatternCompiler& c, Handle vardecl, Handle body,
                         const std::vector<Handle>& scope, std::span<const Handle> opencog_terms) {
  if (vardecl) {
    if (Status s = c.declare(vardecl); !s) return s;
    if (view.type(vardecl) != types::kVariableSet) return Ok{};
  } else {
    c.find_free(body, false);
    for (Handle h : scope) c.find_free(h, false);
  }
  if (!opencog_terms.empty()) c.reorder(opencog_variable_order(view, opencog_terms, c.variable_atoms()));
  return Ok{};
}
}  // namespace

void Pattern::find_parts() {
  part_.resize(vars_.size());
  for (std::size_t v = 0; v < vars_.size(); ++v) part_[v] = static_cast<int>(v);
  auto root = [&](int v) {
    while (part_[static_cast<std::size_t>(v)] != v) v = part_[static_cast<std::size_t>(v)];
    return v;
  };
  auto join = [&](const std::vector<int>& vars) {
    for (std::size_t i = 1; i < vars.size(); ++i) part_[static_cast<std::size_t>(root(vars[i]))] = root(vars[0]);
  };
  for (const Clause& cl : clauses_) join(cl.vars);
  for (const Check& ch : checks_) {
    if (ch.kind != Check::Kind::kEvaluate) join(ch.vars);
  }
  for (std::size_t v = 0; v < vars_.size(); ++v) part_[v] = root(static_cast<int>(v));
}

Result<Pattern> Pattern::variables_only(const AtomView& view, Handle vardecl, Handle body,
                                        std::span<const Handle> also_scoped) {
  Pattern p;
  PatternCompiler c(view, p);
  std::vector<Handle> terms{body};
  if (vardecl) terms.insert(terms.end(), also_scoped.begin(), also_scoped.end());  // a VariableSet's order counts them
  if (Status s = declare_variables(view, c, vardecl, body, {}, terms); !s) return s.error();
  p.find_parts();  // no clauses: each variable its own part
  return p;
}

Result<Pattern> Pattern::compile_as_opencog(const AtomView& view, Handle vardecl, Handle body,
                                            std::span<const Handle> rewrites) {
  std::vector<Handle> terms{body};
  if (vardecl) terms.insert(terms.end(), rewrites.begin(), rewrites.end());  // a VariableSet's order counts them
  Result<Pattern> p = compile(view, vardecl, body, {}, false, terms);
  if (p) p->use_opencog_space_semantics();
  return p;
}

Result<Pattern> Pattern::compile(const AtomView& view, Handle vardecl, Handle body, const std::vector<Handle>& scope,
                                 bool allow_unused) {
  return compile(view, vardecl, body, scope, allow_unused, {});
}

Result<Pattern> Pattern::compile(const AtomView& view, Handle vardecl, Handle body, const std::vector<Handle>& scope,
                                 bool allow_unused, std::span<const Handle> opencog_terms) {
  Pattern p;
  PatternCompiler c(view, p);
  if (Status s = declare_variables(view, c, vardecl, body, scope, opencog_terms); !s) return s.error();
  if (Status s = c.body(body); !s) return s.error();
  for (const Variable& var : p.vars_) p.has_globs_ = p.has_globs_ || var.glob;
  p.needs_dedup_ = p.has_globs_;
  for (const Term& t : p.terms_) {
    if (t.kind == Term::Kind::kChoice || (t.kind == Term::Kind::kLink && t.unordered)) p.needs_dedup_ = true;
  }

  // Variables that no mandatory clause grounds range over the whole space,
  // unless they only occur inside absent/always checks (existential there).
  std::vector<bool> in_clause(p.vars_.size(), false), in_eval(p.vars_.size(), false), anywhere(p.vars_.size(), false);
  for (const Clause& cl : p.clauses_) {
    for (int v : cl.vars) in_clause[static_cast<std::size_t>(v)] = anywhere[static_cast<std::size_t>(v)] = true;
  }
  for (const Check& ch : p.checks_) {
    for (int v : ch.vars) {
      anywhere[static_cast<std::size_t>(v)] = true;
      if (ch.kind == Check::Kind::kEvaluate) in_eval[static_cast<std::size_t>(v)] = true;
    }
  }
  p.find_parts();
  for (std::size_t v = 0; v < p.vars_.size(); ++v) {
    if (!anywhere[v] && vardecl && !allow_unused) {
      return Error{"variable " + atomese::write_compact(view, p.vars_[v].atom) + " is declared but used in no clause"};
    }
    if (!in_clause[v] && in_eval[v]) p.implicit_.push_back(static_cast<int>(v));
  }
  return p;
}

}  // namespace atomplan::query
