#include "planner/grounding/formula.h"

#include <algorithm>
#include <span>
#include <string>

#include "atomese/writer.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;

// Whether a closed atom's truth, as the matcher evaluates it, depends on
// what the state holds: a PresentLink, AbsentLink or plain atom does (its
// presence), EqualLink and the like do not, connectives as their members.
bool atom_reads_state(const atomspace::AtomTable& tab, Handle h) {
  switch (tab.type(h)) {
    case types::kTrueLink:
    case types::kFalseLink:
    case types::kEqualLink:
    case types::kIdenticalLink:
    case types::kGreaterThanLink: return false;
    case types::kNotLink:
    case types::kOrLink:
    case types::kAndLink: {
      auto out = tab.outgoing(h);
      return std::any_of(out.begin(), out.end(), [&](Handle o) { return atom_reads_state(tab, o); });
    }
    default: return true;
  }
}

// An evaluable check that reads only its variables' values (not the state).
bool reads_no_state(const atomspace::AtomTable& tab, const query::Pattern& p, int ti) {
  const query::Term& t = p.terms()[static_cast<std::size_t>(ti)];
  if (t.kind == query::Term::Kind::kConst) return !atom_reads_state(tab, t.atom);
  if (t.kind != query::Term::Kind::kLink) return false;  // a variable: its value's presence
  switch (t.type) {
    case types::kNotLink:
    case types::kOrLink:
    case types::kAndLink:
      return std::all_of(t.children.begin(), t.children.end(), [&](int c) { return reads_no_state(tab, p, c); });
    case types::kEqualLink:
    case types::kIdenticalLink:
    case types::kGreaterThanLink: return true;  // its members are values, not evaluated
    default: return false;
  }
}

}  // namespace

bool reads_state(const atomspace::AtomTable& tab, const query::Pattern& p, const query::Check& ch) {
  return ch.kind == query::Check::Kind::kEvaluate && !reads_no_state(tab, p, ch.term);
}

void simplify(Dnf& d) {
  for (Conj& c : d) {
    for (auto* v : {&c.pos, &c.neg}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }
  std::erase_if(d, [](const Conj& c) {
    return std::any_of(c.pos.begin(), c.pos.end(), [&](Handle h) { return std::binary_search(c.neg.begin(), c.neg.end(), h); });
  });
  auto within = [](const Conj& small, const Conj& big) {
    return std::includes(big.pos.begin(), big.pos.end(), small.pos.begin(), small.pos.end()) &&
           std::includes(big.neg.begin(), big.neg.end(), small.neg.begin(), small.neg.end());
  };
  std::vector<char> absorbed(d.size(), 0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size() && !absorbed[i]; ++j) {
      if (j == i || !within(d[j], d[i])) continue;
      absorbed[i] = !within(d[i], d[j]) || j < i;  // of two equal ones, the first stays
    }
  }
  Dnf kept;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!absorbed[i]) kept.push_back(std::move(d[i]));  // moved once every comparison is done
  }
  d = std::move(kept);
}

Result<Dnf> product(const Dnf& a, const Dnf& b) {
  if (a.size() * b.size() > kMaxAlternatives) {
    return Error{"a precondition has more than " + std::to_string(kMaxAlternatives) +
                 " alternatives once the static facts are folded in"};
  }
  Dnf out;
  for (const Conj& x : a) {
    for (const Conj& y : b) {
      Conj c = x;
      c.pos.insert(c.pos.end(), y.pos.begin(), y.pos.end());
      c.neg.insert(c.neg.end(), y.neg.begin(), y.neg.end());
      out.push_back(std::move(c));
    }
  }
  simplify(out);
  return out;
}

Result<Dnf> dnf(const Task& task, const query::Pattern& p, const std::vector<Handle>& values, Handle templ,
                bool negated, const absl::flat_hash_set<Handle>& statics) {
  const atomspace::AtomTable& tab = task.kb->table();
  const Dnf yes{Conj{}}, no{};
  auto literal = [&](Handle t, bool neg) -> Result<Dnf> {
    const Handle atom = task.find_instance(p, values, t);
    if (!atom) return neg ? yes : no;
    if (tab.has_variables(atom)) {
      return Error{"a formula holds " + atomese::write_compact(*task.kb, atom) + ", with a variable of its own"};
    }
    if (statics.contains(atom)) return neg ? no : yes;
    if (!task.is_fluent(atom)) return neg ? yes : no;  // an atom no state holds
    Conj c;
    (neg ? c.neg : c.pos).push_back(atom);
    return Dnf{c};
  };
  // all (an AndLink's reading) or any of `parts`, each negated when `neg`.
  auto junction = [&](std::span<const Handle> parts, bool all, bool neg, auto&& each) -> Result<Dnf> {
    const bool conjunction = all != neg;
    Dnf acc = conjunction ? yes : no;
    for (Handle part : parts) {
      Result<Dnf> d = each(part, neg);
      if (!d) return d;
      if (conjunction) {
        Result<Dnf> both = product(acc, d.value());
        if (!both) return both;
        acc = std::move(both.value());
        if (acc.empty()) break;  // false
      } else {
        acc.insert(acc.end(), d->begin(), d->end());
        simplify(acc);
        if (acc.size() > kMaxAlternatives) {
          return Error{"a precondition has more than " + std::to_string(kMaxAlternatives) +
                       " alternatives once the static facts are folded in"};
        }
        if (acc.size() == 1 && acc[0].pos.empty() && acc[0].neg.empty()) break;  // true
      }
    }
    return acc;
  };
  const std::vector<Handle> out(tab.outgoing(templ).begin(), tab.outgoing(templ).end());
  auto sub = [&](Handle x, bool neg) { return dnf(task, p, values, x, neg, statics); };
  switch (tab.type(templ)) {
    case types::kTrueLink: return negated ? no : yes;
    case types::kFalseLink: return negated ? yes : no;
    case types::kAndLink: return junction(out, true, negated, sub);
    case types::kOrLink: return junction(out, false, negated, sub);
    case types::kNotLink: return junction(out, true, !negated, sub);  // not all of them
    case types::kPresentLink: return junction(out, true, negated, literal);
    case types::kAbsentLink: return junction(out, true, !negated, literal);
    case types::kEqualLink:
    case types::kIdenticalLink: {
      std::vector<Handle> ground;
      for (Handle o : out) ground.push_back(task.find_instance(p, values, o));
      const bool same = std::all_of(ground.begin(), ground.end(), [&](Handle o) { return o && o == ground[0]; });
      return same != negated ? yes : no;
    }
    default: break;
  }
  return literal(templ, negated);
}

}  // namespace atomplan::planner
