// Matcher: finds the groundings of a compiled Pattern in an AtomView.
//
// The search is a backtracking join over the mandatory clauses. At each step
// it takes the remaining clause with the most selective anchor — a constant
// or an already grounded variable with the fewest incoming links — and climbs
// the incoming sets from that anchor to the candidate atoms, so a clause that
// holds a constant is never answered by scanning the space. Checks (absent,
// evaluable) run as soon as their variables are grounded. Unordered links are
// matched in every order, globs over every split.
//
// Groundings come in a deterministic order for a given view. Each grounding is
// reported once. A variable is never grounded by itself (OpenCog's rule that
// keeps a query from matching its own body).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "atomspace/atomspace.h"
#include "query/pattern.h"

namespace atomplan::query {

// One grounding: a value per variable, in declaration order. A glob's value
// is its sequence (globs()[i]); values()[i] is then undefined.
struct Grounding {
  std::vector<Handle> values;
  std::vector<std::vector<Handle>> globs;  // empty unless the pattern has globs
  bool always_ok = true;                   // every AlwaysLink held for it
  // Per clause of Pattern::clauses(): the alternative of a ChoiceLink clause
  // that found this grounding (0 for other clauses); empty for patterns
  // without ChoiceLink clauses. (OpenCog starts a search from each
  // alternative: query/opencog_start.h.)
  std::vector<int> alternatives;
};

// Reports a grounding; return false to stop the search.
using GroundingSink = std::function<bool(const Grounding&)>;

class Search;

// A reusable search for one pattern: it keeps its buffers between runs, which
// pays when one query runs on many views (the planner's states).
class Matcher {
 public:
  explicit Matcher(const Pattern& pattern);  // `pattern` must outlive the Matcher
  ~Matcher();
  Matcher(Matcher&&) noexcept;
  bool run(const AtomView& view, std::span<const Handle> prebound, const GroundingSink& sink);
  bool satisfiable(const AtomView& view, std::span<const Handle> prebound = {});

 private:
  std::unique_ptr<Search> search_;
};

// Runs `pattern` on `view`. `prebound` is empty, or has one entry per variable:
// a defined handle fixes that variable in advance ("with parameters" mode).
// Returns false if the sink stopped the search.
bool match(const AtomView& view, const Pattern& pattern, std::span<const Handle> prebound, const GroundingSink& sink);

// All groundings ("without parameters" mode), in the order found.
std::vector<Grounding> find_groundings(const AtomView& view, const Pattern& pattern,
                                       std::span<const Handle> prebound = {});

// True when at least one grounding exists.
bool satisfiable(const AtomView& view, const Pattern& pattern, std::span<const Handle> prebound = {});

}  // namespace atomplan::query
