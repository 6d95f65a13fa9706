#include "query/executor.h"

#include <algorithm>
#include <limits>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>

#include "atomese/writer.h"
#include "query/opencog_start.h"
#include "query/put.h"

namespace atomplan::query {
namespace {

namespace types = atomspace::types;

bool is_decl(const AtomView& v, Handle h) {
  Type t = v.type(h);
  return t == types::kVariableList || t == types::kVariableSet || t == types::kTypedVariableLink ||
         t == types::kVariableNode || t == types::kGlobNode;
}

Error bad(const AtomView& v, const std::string& msg, Handle h) {
  return Error{msg + ": " + atomese::write_compact(v, h)};
}

using HandleBuffer = absl::InlinedVector<Handle, 8>;

Handle substitute(AtomSpace& space, const Pattern& p, const Grounding& g, Handle term, bool quoted,
                  HandleBuffer* splice);

// The variables a PutLink binds itself: its declaration's, or its
// LambdaLink's (they are not the pattern's, whatever their names).
std::vector<Handle> put_bound(const AtomSpace& space, Handle put) {
  std::vector<Handle> bound;
  auto declared = [&](auto&& self, Handle d) -> void {
    const Type dt = space.type(d);
    if (dt == types::kVariableNode || dt == types::kGlobNode) bound.push_back(d);
    if (dt == types::kTypedVariableLink) bound.push_back(space.outgoing(d)[0]);
    if (dt == types::kVariableList || dt == types::kVariableSet) {
      for (Handle o : space.outgoing(d)) self(self, o);
    }
  };
  auto out = space.outgoing(put);
  if (out.size() == 3) declared(declared, out[0]);
  if (out.size() >= 2 && space.type(out[out.size() - 2]) == types::kLambdaLink) {
    auto lo = space.outgoing(out[out.size() - 2]);
    if (lo.size() == 2) declared(declared, lo[0]);
  }
  return bound;
}

// A PutLink in a rewrite: OpenCog puts the grounding's values in place of
// its free variables, then reduces it (query/put.h). A PutLink that cannot
// be reduced stays as it was written, with the values in it.
Handle substitute_put(AtomSpace& space, const Pattern& p, const Grounding& g, Handle put) {
  absl::flat_hash_map<Handle, Handle> values;
  for (std::size_t i = 0; i < p.variables().size() && i < g.values.size(); ++i) {
    if (g.values[i]) values[p.variables()[i].atom] = g.values[i];
  }
  for (Handle b : put_bound(space, put)) values.erase(b);
  Handle written = substitute_free(space, put, values);
  Result<Handle> reduced = reduce_put(space, written);
  return add_made(space, reduced && reduced.value() ? reduced.value() : written);
}

// OpenCog's instantiation: the grounding's values put in place of the
// pattern's variables (a glob's sequence spliced into its link).
Handle substitute(AtomSpace& space, const Pattern& p, const Grounding& g, Handle term, bool quoted,
                  HandleBuffer* splice) {
  Type t = space.type(term);
  if (space.is_node(term)) {
    if (!quoted && (t == types::kVariableNode || t == types::kGlobNode)) {
      int i = p.variable_index(term);
      if (i >= 0) {
        auto vi = static_cast<std::size_t>(i);
        if (p.variables()[vi].glob && vi < g.globs.size()) {
          if (splice == nullptr) return term;
          splice->insert(splice->end(), g.globs[vi].begin(), g.globs[vi].end());
          return Handle();
        }
        if (g.values[vi]) return g.values[vi];
      }
    }
    return space.add(term);  // instantiated atoms are in the space, even ones a frame hides
  }
  if (t == types::kDeleteLink && !quoted) {
    // A rewrite's DeleteLink removes its grounded atoms (even one that was
    // closed from the start, as a PDDL translation writes them).
    // A copy: substituting adds links, which may move the table's outgoing storage.
    const HandleBuffer targets(space.outgoing(term).begin(), space.outgoing(term).end());
    for (Handle o : targets) {
      Handle target = substitute(space, p, g, o, quoted, nullptr);
      if (target) space.remove(target, true);
    }
    return Handle();
  }
  if (t == types::kPutLink && !quoted) return substitute_put(space, p, g, term);
  if (!space.table().has_variables(term)) return space.add(term);
  if (t == types::kQuoteLink) quoted = true;
  if (t == types::kUnquoteLink) quoted = false;
  HandleBuffer out;
  const HandleBuffer members(space.outgoing(term).begin(), space.outgoing(term).end());  // as above
  for (Handle o : members) {
    Handle r = substitute(space, p, g, o, quoted, &out);
    if (r) out.push_back(r);
    // A DeleteLink inside the rewrite did its deletion and leaves no member
    // behind: OpenCog builds the link without it ((List (Delete X)) gives
    // (List)).
  }
  return space.add_link(t, out);
}

// A grounding's values in the order of the variables: a glob's sequence as
// a ListLink; a variable that only occurs in an AbsentLink has no grounding,
// and, like OpenCog's instantiation, stands for itself.
HandleBuffer grounding_items(AtomSpace& space, const Pattern& p, const Grounding& g) {
  HandleBuffer items;
  for (std::size_t i = 0; i < p.variables().size(); ++i) {
    if (p.variables()[i].glob) {
      items.push_back(space.add_link(types::kListLink, g.globs[i]));
    } else {
      items.push_back(g.values[i] ? g.values[i] : p.variables()[i].atom);
    }
  }
  return items;
}

// The atom that stands for a grounding in a GetLink's result.
Handle grounding_atom(AtomSpace& space, const Pattern& p, const Grounding& g) {
  HandleBuffer items = grounding_items(space, p, g);
  if (items.size() == 1) return items[0];
  return space.add_link(types::kListLink, items);
}

// OpenCog's GetLink finds nothing for a pattern whose only clauses with
// variables are absent ones (its mandatory clauses, if any, are constants):
// no clause grounds the variables, and a satisfying set holds groundings
// only (a BindLink instantiates its rewrite with the variables as they are).
bool only_absent_variables(const Pattern& p) {
  if (!p.clauses().empty() || p.variables().empty()) return false;
  return std::any_of(p.checks().begin(), p.checks().end(),
                     [](const Check& c) { return c.kind == Check::Kind::kAbsent && !c.vars.empty(); });
}

// Drops the groundings of neighbourhoods in which an AlwaysLink failed. A
// neighbourhood is what OpenCog's search explores from one atom at its start
// (query/opencog_start.h); a grounding it reaches from several (through the
// alternatives of a ChoiceLink) is kept if one of them held. Where there is
// no start at all (no clause OpenCog would search), each grounding is judged
// on its own.
std::vector<Grounding> apply_always(const AtomView& v, const Pattern& p, std::vector<Grounding> gs,
                                    const std::optional<SearchStart>& start) {
  if (!p.has_always()) return gs;
  if (!start) {
    std::erase_if(gs, [](const Grounding& g) { return !g.always_ok; });
    return gs;
  }
  std::vector<std::vector<std::pair<int, Handle>>> where(gs.size());
  absl::flat_hash_map<std::pair<int, Handle>, bool> ok;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    where[i] = neighbourhoods(v, p, *start, gs[i]);
    for (const auto& n : where[i]) {
      auto [it, inserted] = ok.try_emplace(n, true);
      it->second = it->second && gs[i].always_ok;
    }
  }
  std::vector<Grounding> kept;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const bool keep = where[i].empty() ? gs[i].always_ok
                                       : std::any_of(where[i].begin(), where[i].end(), [&](const auto& n) { return ok[n]; });
    if (keep) kept.push_back(std::move(gs[i]));
  }
  return kept;
}

// Does `h` hold a DeleteLink that instantiating it would run?
bool deletes(const AtomView& v, Handle h, bool quoted = false) {
  const Type t = v.type(h);
  if (t == types::kDeleteLink && !quoted) return true;
  if (t == types::kQuoteLink) quoted = true;
  if (t == types::kUnquoteLink) quoted = false;
  return std::any_of(v.outgoing(h).begin(), v.outgoing(h).end(), [&](Handle o) { return deletes(v, o, quoted); });
}

// The groundings in the order OpenCog's search meets them, each with the atom
// its neighbourhood starts from (undefined where there is no start): the
// neighbourhoods in turn (a ChoiceLink's alternatives in order, the atoms of
// each in the order they were made, as OpenCog's incoming sets give them),
// and within one the matcher's order.
std::vector<std::pair<std::size_t, Handle>> in_search_order(const AtomView& v, const Pattern& p,
                                                            const std::vector<Grounding>& gs,
                                                            const std::optional<SearchStart>& start) {
  struct Keyed {
    int choice;
    Handle atom;
    std::size_t index;
  };
  std::vector<Keyed> keyed;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    std::vector<std::pair<int, Handle>> ns;
    if (start) ns = neighbourhoods(v, p, *start, gs[i]);
    keyed.push_back(ns.empty() ? Keyed{std::numeric_limits<int>::max(), Handle(), i} : Keyed{ns[0].first, ns[0].second, i});
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return a.choice != b.choice ? a.choice < b.choice : a.atom.id < b.atom.id;
  });
  std::vector<std::pair<std::size_t, Handle>> out;
  for (const Keyed& k : keyed) out.emplace_back(k.index, k.atom);
  return out;
}

// Does grounding `g` still hold in `space`, where a rewrite run for an
// earlier grounding may have deleted what it needs? OpenCog's search still
// holds `held`, the atom it is exploring from, and the groundings it
// remembers (`remembered`). `m` is a Matcher of `g`'s pattern.
bool still_holds(Matcher& m, const AtomSpace& space, const Pattern& p, const Grounding& g, Handle held,
                 const absl::flat_hash_set<Handle>& remembered) {
  if (p.has_globs()) return true;
  atomspace::HeldAtomView view(space, held, &remembered);
  return m.satisfiable(view, g.values);
}

// OpenCog remembers, for the whole search, how a clause of one variable was
// grounded for a value of it, and does not look again: what the clauses of
// one variable are in `space` under `g` is added to `remembered`.
void remember_clauses(const AtomSpace& space, const Pattern& p, const Grounding& g,
                      absl::flat_hash_set<Handle>& remembered) {
  for (const Clause& cl : p.clauses()) {
    if (cl.vars.size() != 1 || cl.alternatives.size() != 1) continue;
    Handle a = grounded_atom(space, p, g, p.terms()[static_cast<std::size_t>(cl.term)].atom);
    if (a) remembered.insert(a);
  }
}

}  // namespace

Result<QueryParts> split_query(const AtomView& v, Handle q) {
  auto out = v.outgoing(q);
  Type t = v.type(q);
  QueryParts parts;
  bool rewriting = t == types::kBindLink || t == types::kQueryLink;
  std::size_t min_size = rewriting ? 2 : 1;
  if (out.size() < min_size) return bad(v, "too few parts in", q);
  std::size_t i = 0;
  if (out.size() > min_size && is_decl(v, out[0])) parts.vardecl = out[i++];
  parts.body = out[i++];
  if (!rewriting && i != out.size()) return bad(v, "too many parts in", q);
  for (; i < out.size(); ++i) parts.rewrites.push_back(out[i]);
  return parts;
}

Handle instantiate(AtomSpace& space, const Pattern& pattern, const Grounding& g, Handle term) {
  HandleBuffer spliced;
  Handle r = substitute(space, pattern, g, term, false, &spliced);
  if (!r && !spliced.empty()) return space.add_link(types::kListLink, spliced);
  return r;
}

namespace {

// One execution of a Get, Bind, Query or Meet link: its groundings found in
// OpenCog's way, then turned into its result.
class QueryRun {
 public:
  QueryRun(AtomSpace& space, Type type, QueryParts parts, Pattern pattern)
      : space_(space), type_(type), parts_(std::move(parts)), pat_(std::move(pattern)), n_(pat_.variables().size()) {}

  Result<Value> run() {
    find();
    if (type_ == types::kMeetLink && n_ != 1) return meet_rows();
    std::vector<Handle> results = type_ == types::kGetLink || type_ == types::kMeetLink ? groundings() : rewrites();
    // Results are sets: each distinct atom once, in the order first found.
    // Distinct groundings of a GetLink are distinct atoms already. A MeetLink's
    // QueueValue holds a member per grounding OpenCog reports, one per
    // ChoiceLink branch that finds it (a QueryLink's results are a set).
    bool distinct = (type_ == types::kGetLink && !pat_.needs_dedup()) || type_ == types::kMeetLink;
    if (!distinct) {
      absl::flat_hash_set<Handle> seen;
      std::erase_if(results, [&](Handle r) { return !seen.insert(r).second; });
    }
    if (type_ == types::kQueryLink || type_ == types::kMeetLink) return Value::queue(std::move(results));
    return Value::of(space_.add_link(types::kSetLink, std::move(results)));
  }

 private:
  // The groundings: as Grounding objects where globs, AlwaysLinks, ChoiceLinks
  // or deleting rewrites need them, else kept flat (one value per variable
  // per grounding, no allocation per grounding). Nothing is added to the
  // space during the search.
  void find() {
    const bool finds_nothing = type_ == types::kGetLink && only_absent_variables(pat_);
    // OpenCog runs a rewrite as soon as it finds the grounding: a DeleteLink in
    // it acts on the search still going on.
    rewrite_deletes_ = std::any_of(parts_.rewrites.begin(), parts_.rewrites.end(),
                                   [&](Handle rw) { return deletes(space_, rw); });
    // Where OpenCog's search starts: what its AlwaysLinks, its order of
    // deleting rewrites and its ChoiceLinks turn on.
    const bool has_choice = std::any_of(pat_.clauses().begin(), pat_.clauses().end(),
                                        [](const Clause& cl) { return cl.alternatives.size() > 1; });
    if (pat_.has_always() || rewrite_deletes_ || has_choice) {
      start_ = opencog_search_start(space_, pat_, parts_.body);
    }
    if (pat_.has_always() || pat_.has_globs() || n_ == 0 || rewrite_deletes_ || has_choice) {
      std::vector<Grounding> found;
      if (!finds_nothing) found = find_groundings(space_, pat_);
      if (start_ && start_->from_choice) {
        // OpenCog searches from the ChoiceLink's alternatives alone.
        std::erase_if(found, [&](const Grounding& g) { return neighbourhoods(space_, pat_, *start_, g).empty(); });
      }
      gs_ = apply_always(space_, pat_, std::move(found), start_);
      count_ = gs_.size();
      return;
    }
    GroundingSink sink = [&](const Grounding& g) {
      flat_.insert(flat_.end(), g.values.begin(), g.values.end());
      return true;
    };
    if (!finds_nothing) match(space_, pat_, {}, sink);
    count_ = flat_.size() / n_;
  }

  const Grounding& grounding(std::size_t i) {
    if (!gs_.empty()) return gs_[i];
    cur_.values.assign(flat_.begin() + static_cast<long>(i * n_), flat_.begin() + static_cast<long>((i + 1) * n_));
    return cur_;
  }

  // OpenCog's MeetLink of several variables (or none): a LinkValue per grounding.
  Result<Value> meet_rows() {
    std::vector<std::vector<Handle>> rows;
    for (std::size_t i = 0; i < count_; ++i) {
      HandleBuffer items = grounding_items(space_, pat_, grounding(i));
      rows.emplace_back(items.begin(), items.end());  // a member per grounding OpenCog reports
    }
    return Value::queue_of_rows(std::move(rows));
  }

  std::vector<Handle> groundings() {
    std::vector<Handle> results;
    results.reserve(count_);
    for (std::size_t i = 0; i < count_; ++i) results.push_back(grounding_atom(space_, pat_, grounding(i)));
    return results;
  }

  // The rewrite instantiated per grounding; where it deletes, in OpenCog's
  // order, each grounding checked again on the space the earlier ones changed.
  std::vector<Handle> rewrites() {
    std::vector<Handle> results;
    results.reserve(count_);
    auto instantiate_all = [&](const Grounding& g) {
      for (Handle rw : parts_.rewrites) {
        Handle r = instantiate(space_, pat_, g, rw);
        if (r) results.push_back(r);
      }
    };
    if (!rewrite_deletes_) {
      for (std::size_t i = 0; i < count_; ++i) instantiate_all(grounding(i));
      return results;
    }
    absl::flat_hash_set<Handle> remembered;
    Matcher check(pat_);
    for (auto [i, held] : in_search_order(space_, pat_, gs_, start_)) {
      remember_clauses(space_, pat_, gs_[i], remembered);
      if (still_holds(check, space_, pat_, gs_[i], held, remembered)) instantiate_all(gs_[i]);
    }
    return results;
  }

  AtomSpace& space_;
  const Type type_;
  const QueryParts parts_;
  const Pattern pat_;
  const std::size_t n_;
  bool rewrite_deletes_ = false;
  std::optional<SearchStart> start_;
  std::vector<Grounding> gs_;
  std::vector<Handle> flat_;
  std::size_t count_ = 0;
  Grounding cur_;
};

}  // namespace

Result<Value> execute(AtomSpace& space, Handle h) {
  Type t = space.type(h);
  if (space.is_node(h)) {
    Handle def = space.definition(h);
    if (def) return execute(space, def);
    return Value::of(h);
  }
  if (t == types::kPutLink) {
    Result<Handle> r = reduce_put(space, h);
    if (!r) return r.error();
    return r.value() ? Value::of(add_made(space, r.value())) : Value::none();
  }
  if (t == types::kSatisfactionLink) return evaluate(space, h);
  if (t != types::kGetLink && t != types::kBindLink && t != types::kQueryLink && t != types::kMeetLink) {
    return Value::of(h);
  }
  Result<QueryParts> parts = split_query(space, h);
  if (!parts) return parts.error();
  Result<Pattern> pat = Pattern::compile_as_opencog(space, parts->vardecl, parts->body, parts->rewrites);
  if (!pat) return pat.error();
  return QueryRun(space, t, std::move(parts.value()), std::move(pat.value())).run();
}

CogExecute cog_execute() {
  return [](AtomSpace& space, Handle h, bool evaluate_it) { return evaluate_it ? evaluate(space, h) : execute(space, h); };
}

Result<Value> evaluate(AtomSpace& space, Handle h) {
  Type t = space.type(h);
  if (t == types::kSatisfactionLink || t == types::kGetLink) {
    Result<QueryParts> parts = split_query(space, h);
    if (!parts) return parts.error();
    Result<Pattern> pat = Pattern::compile(space, parts->vardecl, parts->body);
    if (!pat) return pat.error();
    bool sat = satisfiable(space, pat.value());
    return Value::truth(sat ? atomspace::TruthValue::true_tv() : atomspace::TruthValue::false_tv());
  }
  if (space.is_node(h)) {
    Handle def = space.definition(h);
    if (def) return evaluate(space, def);
    return Value::truth(space.tv(h));
  }
  // An evaluable link: wrap it as a closed query and ask whether it holds.
  Result<Pattern> pat = Pattern::compile(space, Handle(), h);
  if (!pat) return pat.error();
  bool holds = satisfiable(space, pat.value());
  return Value::truth(holds ? atomspace::TruthValue::true_tv() : atomspace::TruthValue::false_tv());
}

}  // namespace atomplan::query
