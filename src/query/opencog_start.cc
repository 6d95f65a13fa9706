#include "query/opencog_start.h"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "atomspace/types.h"
#include "query/opencog_hash.h"

namespace atomplan::query {
namespace {

namespace types = atomspace::types;
using atomspace::Type;

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

bool is_variable_type(Type t) { return t == types::kVariableNode || t == types::kGlobNode; }

// Clauses OpenCog evaluates rather than searches: never a place to start.
bool evaluable(Type t) {
  switch (t) {
    case types::kEqualLink:
    case types::kGreaterThanLink:
    case types::kNotLink:
    case types::kOrLink:
    case types::kAndLink:
    case types::kTrueLink:
    case types::kFalseLink:
    case types::kSatisfactionLink:
    case types::kAbsentLink:
    case types::kAlwaysLink: return true;
    default: return false;
  }
}

class StartFinder {
 public:
  StartFinder(const AtomView& v, const Pattern& p) : v_(v), p_(p) {}

  // OpenCog's search clauses, in the order its pattern holds them: the
  // members of the AndLink (PresentLink members each a clause; constants,
  // absent, always and evaluable clauses not), or the body itself. OpenCog
  // takes the AndLink's members from a set ordered by content
  // (opencog_hash.h).
  std::vector<Handle> clauses(Handle body) const {
    std::vector<Handle> top;
    if (v_.type(body) == types::kAndLink) {
      for (Handle h : v_.outgoing(body)) {
        if (std::find(top.begin(), top.end(), h) == top.end()) top.push_back(h);
      }
      OpenCogOrder order(v_);
      std::sort(top.begin(), top.end(), [&](Handle a, Handle b) { return order.less(a, b); });
    } else {
      top.push_back(body);
    }
    std::vector<Handle> out;
    for (Handle h : top) {
      Type t = v_.type(h);
      if (t == types::kPresentLink) {
        for (Handle m : v_.outgoing(h)) {
          if (has_variable(m)) out.push_back(m);
        }
      } else if (!evaluable(t) && has_variable(h)) {
        out.push_back(h);
      }
    }
    return out;
  }

  std::optional<SearchStart> find(Handle body) {
    std::size_t thinnest = kNone, deepest = 0;
    Handle best_term;
    for (Handle clause : clauses(body)) {
      clause_ = clause;
      std::size_t depth = 0, width = kNone;
      Handle term;
      Handle node = starter(clause, depth, term, width);
      if (node && term && (width < thinnest || (width == thinnest && depth > deepest))) {
        thinnest = width;
        deepest = depth;
        best_term = term;
        best_clause_ = clause;
      }
      if (!start_.choices.empty()) break;  // OpenCog takes the first clause's choices as they are
    }
    if (!start_.choices.empty()) {
      start_.from_choice = true;
      return std::move(start_);
    }
    if (!best_term) return rarest_type_start(body);
    SearchStart s;
    s.choices.push_back(SearchStart::Choice{clause_index(best_clause_), 0, best_term});
    return s;
  }

 private:
  // With no constant to start from, OpenCog explores every atom of the type
  // of a clause: the clause whose type the space holds fewest of (the first
  // on a tie, none it holds no atom of).
  std::optional<SearchStart> rarest_type_start(Handle body) const {
    std::size_t fewest = kNone;
    Handle root;
    for (Handle clause : clauses(body)) {
      if (v_.is_node(clause) || v_.type(clause) == types::kChoiceLink) continue;
      std::size_t n = 0;
      v_.for_each_of_type(v_.type(clause), [&](Handle) { ++n; });
      if (n > 0 && n < fewest) {
        fewest = n;
        root = clause;
      }
    }
    if (!root) return std::nullopt;
    SearchStart s;
    s.choices.push_back(SearchStart::Choice{clause_index(root), 0, root});
    return s;
  }

  bool has_variable(Handle h) const {
    if (p_.variable_index(h) >= 0) return true;
    for (Handle o : v_.outgoing(h)) {
      if (has_variable(o)) return true;
    }
    return false;
  }

  // The compiled clause an OpenCog clause is, and the alternative of it that
  // `alt` is (a ChoiceLink's member), if any.
  int clause_index(Handle clause) const {
    const auto& cls = p_.clauses();
    for (std::size_t i = 0; i < cls.size(); ++i) {
      if (p_.terms()[static_cast<std::size_t>(cls[i].term)].atom == clause) return static_cast<int>(i);
    }
    return -1;
  }
  int alternative_index(int clause, Handle alt) const {
    if (clause < 0) return 0;
    const Clause& cl = p_.clauses()[static_cast<std::size_t>(clause)];
    for (std::size_t a = 0; a < cl.alternatives.size(); ++a) {
      if (p_.terms()[static_cast<std::size_t>(cl.alternatives[a])].atom == alt) return static_cast<int>(a);
    }
    return 0;
  }

  // The thinnest constant below `h` (deepest on a tie); `term` becomes the
  // link holding it (never a ChoiceLink: a choice records a start per
  // alternative instead).
  Handle starter(Handle h, std::size_t& depth, Handle& term, std::size_t& width) {
    const Type t = v_.type(h);
    if (v_.is_node(h)) {
      if (is_variable_type(t)) return Handle();
      width = 0;  // the links of the view (the table also counts deleted ones)
      v_.for_each_incoming(h, [&](Handle) { ++width; });
      return h;
    }
    std::size_t deepest = depth, thinnest = kNone;
    Handle found;
    for (Handle child : v_.outgoing(h)) {
      std::size_t child_depth = depth + 1, child_width = kNone;
      Handle child_term = t == types::kChoiceLink ? term : h;
      Handle s = starter(child, child_depth, child_term, child_width);
      if (!s || !child_term) continue;
      if (v_.type(child_term) == types::kIdenticalLink) continue;
      if (t == types::kChoiceLink) {
        const int ci = clause_index(clause_);
        start_.choices.push_back(SearchStart::Choice{h == clause_ ? ci : -1,
                                                     h == clause_ ? alternative_index(ci, child) : 0, child_term});
      } else if (child_width < thinnest || (child_width == thinnest && deepest < child_depth)) {
        deepest = child_depth;
        found = s;
        term = child_term;
        thinnest = child_width;
      }
    }
    depth = deepest;
    width = thinnest;
    return found;
  }

  const AtomView& v_;
  const Pattern& p_;
  Handle clause_, best_clause_;
  SearchStart start_;
};

}  // namespace

Handle grounded_atom(const AtomView& view, const Pattern& pattern, const Grounding& g, Handle term) {
  const int vi = pattern.variable_index(term);
  if (vi >= 0) {
    const auto i = static_cast<std::size_t>(vi);
    return pattern.variables()[i].glob ? Handle() : g.values[i];
  }
  if (view.is_node(term)) return term;
  std::vector<Handle> out;
  for (Handle o : view.outgoing(term)) {
    Handle go = grounded_atom(view, pattern, g, o);
    if (!go) return Handle();
    out.push_back(go);
  }
  return view.find_link(view.type(term), std::move(out));
}

std::optional<SearchStart> opencog_search_start(const AtomView& view, const Pattern& pattern, Handle body) {
  StartFinder f(view, pattern);
  return f.find(body);
}

std::vector<std::pair<int, Handle>> neighbourhoods(const AtomView& view, const Pattern& pattern,
                                                   const SearchStart& start, const Grounding& g) {
  std::vector<std::pair<int, Handle>> out;
  for (std::size_t k = 0; k < start.choices.size(); ++k) {
    const SearchStart::Choice& c = start.choices[k];
    if (c.clause >= 0 && static_cast<std::size_t>(c.clause) < g.alternatives.size() &&
        g.alternatives[static_cast<std::size_t>(c.clause)] != c.alternative) {
      continue;  // found through another alternative of that ChoiceLink
    }
    if (Handle a = grounded_atom(view, pattern, g, c.term)) out.emplace_back(static_cast<int>(k), a);
  }
  return out;
}

}  // namespace atomplan::query
