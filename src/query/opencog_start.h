// Where OpenCog's pattern engine starts a search, and which groundings it
// therefore judges together.
//
// OpenCog's engine starts from the "thinnest" constant of the query: of every
// clause it may search (not an evaluable one), the constant node with the
// smallest incoming set, the deepest on a tie; the start term is the link that
// holds that node directly. It then explores the neighbourhood of each atom of
// the node's incoming set of the start term's type, one after the other. A
// ChoiceLink met on the way makes each of its alternatives a start of its own.
// An AlwaysLink is judged per neighbourhood: its groundings are kept only if
// the AlwaysLink held for every grounding found from that atom (all the
// permutations of one SetLink, for instance).
//
// atomplan's matcher searches in its own order; this module names, for a
// grounding, the neighbourhood OpenCog would have found it in, so that the
// executor can judge AlwaysLinks as OpenCog does.
#pragma once

#include <optional>
#include <vector>

#include "atomspace/atomspace.h"
#include "query/matcher.h"
#include "query/pattern.h"

namespace atomplan::query {

struct SearchStart {
  struct Choice {
    int clause = -1;    // index into Pattern::clauses() (-1: not a clause of its own)
    int alternative = 0;  // the clause's alternative the start term lies in
    Handle term;        // the start term: a body atom, grounded per grounding
  };
  // One start, or one per ChoiceLink alternative that holds a constant.
  std::vector<Choice> choices;
  // The starts are a ChoiceLink's alternatives: OpenCog searches from them
  // alone, and so finds no grounding that grounds none of their start terms
  // (one through an alternative without a constant, for one).
  bool from_choice = false;
};

// The start OpenCog's search takes for `body` compiled as `pattern`, in
// `view` (whose incoming sets count, as OpenCog's do, the query's own atoms).
// Without a constant, the start is the clause whose type the space holds
// fewest atoms of (OpenCog then explores every atom of that type); nullopt
// when there is none (every clause evaluable, or of a type the space lacks).
std::optional<SearchStart> opencog_search_start(const AtomView& view, const Pattern& pattern, Handle body);

// The neighbourhoods grounding `g` belongs to: the indices of `start.choices`
// whose start term it grounds to an atom of `view` (paired with that atom).
std::vector<std::pair<int, Handle>> neighbourhoods(const AtomView& view, const Pattern& pattern,
                                                   const SearchStart& start, const Grounding& g);

// The atom of `view` that `term` (an atom of the query's body) stands for
// under `g`; undefined if `view` holds none.
Handle grounded_atom(const AtomView& view, const Pattern& pattern, const Grounding& g, Handle term);

}  // namespace atomplan::query
