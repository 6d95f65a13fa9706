#include "query/matcher.h"

#include <algorithm>
#include <span>
#include <optional>
#include <charconv>
#include <deque>
#include <limits>

#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>
#include <absl/functional/function_ref.h>

namespace atomplan::query {

namespace {

namespace types = atomspace::types;
using Cont = absl::FunctionRef<bool()>;

bool number_of(const AtomView& v, Handle h, double& out) {
  if (!h || v.type(h) != types::kNumberNode) return false;
  std::string_view s = v.name(h);
  auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc();
}

}  // namespace

// The state of one search; reused across runs by Matcher.
class Search {
 public:
  explicit Search(const Pattern& p)
      : p_(p),
        terms_(p.terms()),
        val_(p.variables().size()),
        glob_(p.variables().size()),
        glob_bound_(p.variables().size(), 0),
        clause_done_(p.clauses().size(), 0),
        check_done_at_(p.checks().size(), -1),
        alt_taken_(p.clauses().size(), 0),
        record_alternatives_(std::any_of(p.clauses().begin(), p.clauses().end(),
                                         [](const Clause& c) { return c.alternatives.size() > 1; })) {}

  bool run(const AtomView& view, std::span<const Handle> prebound, const GroundingSink& sink) {
    v_ = &view;
    tab_ = &view.table();
    sink_ = &sink;
    seen_.clear();
    std::fill(val_.begin(), val_.end(), Handle());
    for (Handle c : p_.constant_clauses()) {
      if (!v_->contains(c)) return true;
    }
    if (!prebound.empty()) {
      for (std::size_t i = 0; i < val_.size() && i < prebound.size(); ++i) {
        if (!prebound[i]) continue;
        if (!type_ok(static_cast<int>(i), prebound[i])) return true;
        val_[i] = prebound[i];
      }
    }
    // The checks decidable before any clause (constants, prebound variables)
    // are marked at depth 0 and unmarked whatever their outcome, so that the
    // next run of this reused search decides them again.
    bool r = run_ready_checks() ? solve() : true;
    unmark_checks();
    return r;
  }

 private:
  // ------------------------------------------------------------ variables
  bool bound(int var) const {
    return val_[static_cast<std::size_t>(var)].valid() || glob_bound_[static_cast<std::size_t>(var)];
  }
  bool all_bound(const std::vector<int>& vars) const {
    return std::all_of(vars.begin(), vars.end(), [&](int x) { return bound(x); });
  }
  bool type_ok(int var, Handle a) const {
    const Variable& vr = p_.variables()[static_cast<std::size_t>(var)];
    // Never ground a variable by a variable of its own part of the pattern
    // (OpenCog's rule that keeps a query from matching its own body; it
    // grounds each connected part on its own, with that part's variables).
    const Type t = tab_->type(a);
    if (t == types::kVariableNode || t == types::kGlobNode) {
      const int own = p_.variable_index(a);
      if (own >= 0 && p_.same_part(var, own)) return false;
    }
    if (!vr.typed) return true;
    return std::find(vr.types.begin(), vr.types.end(), t) != vr.types.end();
  }

  // ------------------------------------------------------------ unification
  bool match(int ti, Handle a, Cont k) {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (t.simple) {
      // One way to match at most: unify directly, then continue once.
      const std::size_t mark = trail_.size();
      bool r = unify(t, a) ? k() : true;
      undo(mark);
      return r;
    }
    switch (t.kind) {
      case Term::Kind::kConst: return t.atom == a ? k() : true;
      case Term::Kind::kVar: {
        Handle& slot = val_[static_cast<std::size_t>(t.var)];
        if (slot) return slot == a ? k() : true;
        if (p_.variables()[static_cast<std::size_t>(t.var)].glob || !type_ok(t.var, a)) return true;
        slot = a;
        bool r = k();
        slot = Handle();
        return r;
      }
      case Term::Kind::kChoice:
        for (int alt : t.children) {
          if (!match(alt, a, k)) return false;
        }
        return true;
      case Term::Kind::kLink: {
        // A link term never matches the pattern's own atom (OpenCog: a query
        // does not find its own body).
        if (tab_->type(a) != t.type || tab_->is_node(a) || a == t.atom) return true;
        auto out = tab_->outgoing(a);
        if (t.unordered && !t.has_glob) {
          if (out.size() != t.children.size()) return true;
          Used used(out.size(), 0);
          return match_unordered(t, 0, out, used, k);
        }
        if (!t.has_glob && out.size() != t.children.size()) return true;
        return match_seq(t, 0, out, 0, k);
      }
    }
    return true;
  }

  // Matches a simple term (see Term::simple); bindings go on trail_.
  bool unify(const Term& t, Handle a) {
    switch (t.kind) {
      case Term::Kind::kConst: return t.atom == a;
      case Term::Kind::kVar: {
        Handle& slot = val_[static_cast<std::size_t>(t.var)];
        if (slot) return slot == a;
        if (!type_ok(t.var, a)) return false;
        slot = a;
        trail_.push_back(t.var);
        return true;
      }
      case Term::Kind::kLink: {
        if (tab_->type(a) != t.type || tab_->is_node(a) || a == t.atom) return false;
        auto out = tab_->outgoing(a);
        if (out.size() != t.children.size()) return false;
        for (std::size_t i = 0; i < out.size(); ++i) {
          if (!unify(terms_[static_cast<std::size_t>(t.children[i])], out[i])) return false;
        }
        return true;
      }
      case Term::Kind::kChoice: return false;  // never simple
    }
    return false;
  }
  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      val_[static_cast<std::size_t>(trail_.back())] = Handle();
      trail_.pop_back();
    }
  }

  bool match_seq(const Term& t, std::size_t ci, std::span<const Handle> out, std::size_t oi, Cont k) {
    if (ci == t.children.size()) return oi == out.size() ? k() : true;
    int c = t.children[ci];
    const Term& ct = terms_[static_cast<std::size_t>(c)];
    if (ct.kind == Term::Kind::kVar && p_.variables()[static_cast<std::size_t>(ct.var)].glob) {
      return match_glob(t, ci, ct.var, out, oi, k);
    }
    if (oi >= out.size()) return true;
    return match(c, out[oi], [&]() { return match_seq(t, ci + 1, out, oi + 1, k); });
  }

  bool match_glob(const Term& t, std::size_t ci, int g, std::span<const Handle> out, std::size_t oi, Cont k) {
    auto gi = static_cast<std::size_t>(g);
    if (glob_bound_[gi]) {
      const auto& seq = glob_[gi];
      if (oi + seq.size() > out.size() || !std::equal(seq.begin(), seq.end(), out.begin() + static_cast<long>(oi))) {
        return true;
      }
      return match_seq(t, ci + 1, out, oi + seq.size(), k);
    }
    std::size_t rest = t.children.size() - ci - 1;  // each later child takes at least one atom
    if (out.size() < oi + 1 + rest) return true;
    for (std::size_t len = 1; oi + len + rest <= out.size(); ++len) {
      if (!type_ok(g, out[oi + len - 1])) break;
      glob_[gi].assign(out.begin() + static_cast<long>(oi), out.begin() + static_cast<long>(oi + len));
      glob_bound_[gi] = 1;
      bool r = match_seq(t, ci + 1, out, oi + len, k);
      glob_bound_[gi] = 0;
      glob_[gi].clear();
      if (!r) return false;
    }
    return true;
  }

  using Used = absl::InlinedVector<char, 8>;
  bool match_unordered(const Term& t, std::size_t j, std::span<const Handle> out, Used& used, Cont k) {
    if (j == t.children.size()) return k();
    for (std::size_t s = 0; s < out.size(); ++s) {
      if (used[s]) continue;
      bool repeat = false;  // an equal atom in an earlier free slot was tried already
      for (std::size_t s2 = 0; s2 < s && !repeat; ++s2) repeat = !used[s2] && out[s2] == out[s];
      if (repeat) continue;
      used[s] = 1;
      bool r = match(t.children[j], out[s], [&]() { return match_unordered(t, j + 1, out, used, k); });
      used[s] = 0;
      if (!r) return false;
    }
    return true;
  }

  // ------------------------------------------------------------ candidates
  static constexpr std::size_t kScan = std::numeric_limits<std::size_t>::max();

  // The cost and the anchor (or kScan) for searching term `ti` now.
  std::pair<std::size_t, std::size_t> best_anchor(int ti, const std::vector<Anchor>& anchors) const {
    std::size_t best = kScan, best_cost = kScan;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
      const Term& leaf = terms_[static_cast<std::size_t>(anchors[i].leaf)];
      Handle h = leaf.kind == Term::Kind::kConst ? leaf.atom : val_[static_cast<std::size_t>(leaf.var)];
      if (!h) continue;
      std::size_t cost = anchors[i].path.empty() ? 1 : tab_->incoming_count(h);
      if (best == kScan || cost < best_cost) {
        best = i;
        best_cost = cost;
      }
    }
    // Only a clause with nothing to anchor on is answered by scanning a type.
    if (best == kScan) best_cost = scan_cost(ti);
    return {best_cost, best};
  }

  std::size_t scan_cost(int ti) const {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (t.kind == Term::Kind::kVar) {
      const Variable& vr = p_.variables()[static_cast<std::size_t>(t.var)];
      if (!vr.typed) return tab_->size();
      std::size_t n = 0;
      for (Type ty : vr.types) n += tab_->of_exact_type(ty).size();
      return n;
    }
    if (t.kind == Term::Kind::kChoice) return tab_->size();
    return tab_->of_exact_type(t.type).size();
  }

  // Every atom of the view a variable may take (its types, or any atom), in handle order.
  void atoms_for(int var, std::vector<Handle>& out) const {
    const Variable& vr = p_.variables()[static_cast<std::size_t>(var)];
    if (vr.typed) {
      for (Type ty : vr.types) v_->for_each_of_type(ty, [&](Handle h) { out.push_back(h); });
      if (vr.types.size() > 1) std::sort(out.begin(), out.end());
      return;
    }
    for (std::uint32_t h = 0; h < tab_->size(); ++h) {
      if (v_->contains(Handle(h))) out.emplace_back(h);
    }
  }

  void candidates(int ti, const std::vector<Anchor>& anchors, std::size_t anchor, std::vector<Handle>& out) const {
    out.clear();
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (anchor == kScan) {
      if (t.kind == Term::Kind::kConst) {
        if (v_->contains(t.atom)) out.push_back(t.atom);
      } else if (t.kind == Term::Kind::kVar) {
        atoms_for(t.var, out);
      } else if (t.kind == Term::Kind::kLink) {
        v_->for_each_of_type(t.type, [&](Handle h) { out.push_back(h); });
      }
      return;
    }
    const Anchor& a = anchors[anchor];
    const Term& leaf = terms_[static_cast<std::size_t>(a.leaf)];
    Handle start = leaf.kind == Term::Kind::kConst ? leaf.atom : val_[static_cast<std::size_t>(leaf.var)];
    if (a.path.empty()) {
      if (v_->contains(start)) out.push_back(start);
      return;
    }
    std::vector<Handle>& cur = scratch_cur_;
    std::vector<Handle>& next = scratch_next_;
    cur.assign(1, start);
    for (std::size_t i = a.path.size(); i-- > 0;) {
      const int lt = a.path[i].first, pos = a.path[i].second;  // not a structured binding: clang 14 cannot capture one
      const Term& lk = terms_[static_cast<std::size_t>(lt)];
      next.clear();
      for (Handle x : cur) {
        v_->for_each_incoming(x, [&](Handle l) {
          if (tab_->type(l) != lk.type) return;
          auto o = tab_->outgoing(l);
          if (o.size() != lk.children.size()) return;
          if (!lk.unordered && o[static_cast<std::size_t>(pos)] != x) return;
          next.push_back(l);
        });
      }
      if (lk.unordered || cur.size() > 1) {
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
      }
      std::swap(cur, next);
      if (cur.empty()) return;
    }
    out.assign(cur.begin(), cur.end());
  }

  // ------------------------------------------------------------ search
  using Anchors = absl::InlinedVector<std::size_t, 4>;
  bool solve() {
    std::size_t best = kScan, best_cost = kScan;
    Anchors best_anchors;
    bool ground_clause = false;  // every variable bound: one lookup by content
    for (std::size_t c = 0; c < p_.clauses().size(); ++c) {
      if (clause_done_[c]) continue;
      const Clause& cl = p_.clauses()[c];
      if (cl.alternatives.size() == 1 && all_bound(cl.vars)) {
        best = c;
        ground_clause = true;
        break;
      }
      std::size_t cost = 0;
      Anchors chosen;
      for (std::size_t a = 0; a < cl.alternatives.size(); ++a) {
        auto [ac, ai] = best_anchor(cl.alternatives[a], cl.anchors[a]);
        cost += ac;
        chosen.push_back(ai);
      }
      if (best == kScan || cost < best_cost) {
        best = c;
        best_cost = cost;
        best_anchors = std::move(chosen);
      }
    }
    if (best == kScan) return enumerate_implicit(0);

    const Clause& cl = p_.clauses()[best];
    clause_done_[best] = 1;
    ++depth_;
    bool keep_going = true;
    if (cand_bufs_.size() <= static_cast<std::size_t>(clause_level_)) cand_bufs_.resize(clause_level_ + 1);
    std::vector<Handle>& cands = cand_bufs_[static_cast<std::size_t>(clause_level_)];
    ++clause_level_;
    const bool choice = cl.alternatives.size() > 1;  // the branch taken is part of a reported grounding
    for (std::size_t a = 0; a < cl.alternatives.size() && keep_going; ++a) {
      if (choice) choice_path_.push_back(static_cast<int>(a));
      alt_taken_[best] = static_cast<int>(a);
      if (ground_clause) {
        cands.clear();
        if (Handle h = visible_substitute(cl.alternatives[a])) cands.push_back(h);
      } else {
        candidates(cl.alternatives[a], cl.anchors[a], best_anchors[a], cands);
      }
      for (Handle cand : cands) {
        keep_going = match(cl.alternatives[a], cand, [&]() { return after_binding([&]() { return solve(); }); });
        if (!keep_going) break;
      }
      if (choice) choice_path_.pop_back();
    }
    --clause_level_;
    --depth_;
    clause_done_[best] = 0;
    return keep_going;
  }

  // Runs the checks that just became decidable, then `k`.
  bool after_binding(Cont k) {
    ++depth_;
    bool r = run_ready_checks() ? k() : true;
    unmark_checks();
    --depth_;
    return r;
  }

  bool run_ready_checks() {
    for (std::size_t i = 0; i < p_.checks().size(); ++i) {
      const Check& ch = p_.checks()[i];
      if (check_done_at_[i] >= 0 || ch.kind == Check::Kind::kAlways || !all_bound(ch.vars)) continue;
      check_done_at_[i] = depth_;
      if (!check(ch)) return false;
    }
    return true;
  }

  void unmark_checks() {
    for (int& d : check_done_at_) {
      if (d == depth_) d = -1;
    }
  }

  bool check(const Check& ch) {
    if (ch.kind == Check::Kind::kAbsent) {
      if (exists(ch.term)) return false;
      // With a variable no clause grounds, OpenCog searches for the absent
      // clause (else it looks the grounded atom up), and may meet the query's
      // own atom on the way.
      return !(p_.truth_value_evaluation() && !all_bound(ch.vars) && reaches_own_atom(ch.term));
    }
    return evaluate(ch.term);
  }

  // OpenCog's search for a clause climbs from a grounded variable's value
  // through its incoming set, and takes the query's own atom for a match when
  // it meets it there (it compares an atom to itself as equal; only mandatory
  // clauses are then refused for grounding themselves). It meets it when the
  // link that holds the variable in the query holds the variable's value too,
  // as (Set $y $a G Tom) does for $y = Tom.
  bool reaches_own_atom(int ti) const {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (t.kind != Term::Kind::kLink) return false;
    auto own = tab_->outgoing(t.atom);
    for (int c : t.children) {
      const Term& ct = terms_[static_cast<std::size_t>(c)];
      if (ct.kind == Term::Kind::kVar) {
        Handle g = val_[static_cast<std::size_t>(ct.var)];
        if (g && std::find(own.begin(), own.end(), g) != own.end()) return true;
      } else if (reaches_own_atom(c)) {
        return true;
      }
    }
    return false;
  }

  bool enumerate_implicit(std::size_t i) {
    const auto& imp = p_.implicit_variables();
    while (i < imp.size() && bound(imp[i])) ++i;
    if (i == imp.size()) return report();
    int var = imp[i];
    std::vector<Handle> cands;
    atoms_for(var, cands);
    for (Handle c : cands) {
      if (!type_ok(var, c)) continue;
      val_[static_cast<std::size_t>(var)] = c;
      bool r = after_binding([&]() { return enumerate_implicit(i + 1); });
      val_[static_cast<std::size_t>(var)] = Handle();
      if (!r) return false;
    }
    return true;
  }

  bool report() {
    // Remaining checks: existential absents, and the always clauses.
    Grounding& g = grounding_;
    g.always_ok = true;
    for (std::size_t i = 0; i < p_.checks().size(); ++i) {
      const Check& ch = p_.checks()[i];
      if (ch.kind == Check::Kind::kAlways) {
        if (!evaluate(ch.term)) g.always_ok = false;
      } else if (check_done_at_[i] < 0 && !check(ch)) {
        return true;
      }
    }
    g.values.assign(val_.begin(), val_.end());
    if (p_.has_globs()) g.globs = glob_;
    if (record_alternatives_) g.alternatives = alt_taken_;
    if (p_.needs_dedup()) {
      // Choices, unordered links and globs can reach one grounding twice.
      std::vector<Handle> key = val_;
      for (const auto& seq : glob_) {
        key.insert(key.end(), seq.begin(), seq.end());
        key.push_back(Handle());
      }
      // OpenCog reports a grounding once per ChoiceLink branch that finds it.
      if (p_.truth_value_evaluation()) {
        for (int a : choice_path_) key.push_back(Handle(static_cast<std::uint32_t>(a)));
      }
      if (!seen_.insert(std::move(key)).second) return true;
    }
    return (*sink_)(g);
  }

  // ------------------------------------------------------------ evaluation
  // The atom a term denotes under the current grounding, if it exists.
  Handle substitute(int ti) const {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    switch (t.kind) {
      case Term::Kind::kConst: return t.atom;
      case Term::Kind::kVar: return val_[static_cast<std::size_t>(t.var)];
      case Term::Kind::kChoice: return Handle();
      case Term::Kind::kLink: break;
    }
    absl::InlinedVector<Handle, 8> out;
    for (int c : t.children) {
      const Term& ct = terms_[static_cast<std::size_t>(c)];
      if (ct.kind == Term::Kind::kVar && glob_bound_[static_cast<std::size_t>(ct.var)]) {
        const auto& seq = glob_[static_cast<std::size_t>(ct.var)];
        out.insert(out.end(), seq.begin(), seq.end());
        continue;
      }
      Handle h = substitute(c);
      if (!h) return Handle();
      out.push_back(h);
    }
    if (t.unordered) std::sort(out.begin(), out.end(), [&](Handle a, Handle b) { return tab_->compare(a, b) < 0; });
    return tab_->find_link(t.type, out);
  }

  // The atom a term with every variable bound denotes, if the view holds it.
  Handle visible_substitute(int ti) const {
    Handle h = substitute(ti);
    return h && v_->contains(h) ? h : Handle();
  }

  // Is there an atom in the view matching term `ti` (free variables existential)?
  bool exists(int ti) {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (all_bound(t.vars)) return visible_substitute(ti).valid();
    std::vector<Anchor> anchors = p_.anchors_of(ti);
    auto [cost, anchor] = best_anchor(ti, anchors);
    (void)cost;
    std::vector<Handle> cands;
    candidates(ti, anchors, anchor, cands);
    for (Handle c : cands) {
      if (!match(ti, c, []() { return false; })) return true;
    }
    return false;
  }

  // `connective`: the term is a member of an OrLink, NotLink or AndLink
  // being evaluated (where OpenCog reads plain atoms by truth value).
  bool evaluate(int ti, bool connective = false) {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    if (t.kind == Term::Kind::kConst) return evaluate_atom(t.atom);
    if (t.kind == Term::Kind::kChoice) {
      return std::any_of(t.children.begin(), t.children.end(), [&](int c) { return exists(c); });
    }
    if (t.kind == Term::Kind::kVar) {
      Handle h = val_[static_cast<std::size_t>(t.var)];
      return h && evaluate_atom(h);
    }
    switch (t.type) {
      case types::kPresentLink:
        return std::all_of(t.children.begin(), t.children.end(), [&](int c) { return exists(c); });
      case types::kAbsentLink:
        return std::none_of(t.children.begin(), t.children.end(), [&](int c) { return exists(c); });
      case types::kNotLink:
        return !std::all_of(t.children.begin(), t.children.end(), [&](int c) { return evaluate(c, true); });
      // The sequential forms evaluate their members in order and stop at the
      // first that decides, as OpenCog's do; nothing a query evaluates has an
      // effect, so they agree with OrLink and AndLink.
      case types::kOrLink:
      case types::kSequentialOrLink:
        return std::any_of(t.children.begin(), t.children.end(), [&](int c) { return evaluate(c, true); });
      case types::kAndLink:
      case types::kSequentialAndLink:
        return std::all_of(t.children.begin(), t.children.end(), [&](int c) { return evaluate(c, true); });
      case types::kEqualLink:
      case types::kIdenticalLink: {
        if (t.children.empty()) return true;
        Handle first = substitute(t.children[0]);
        if (!first) return false;
        return std::all_of(t.children.begin() + 1, t.children.end(), [&](int c) { return substitute(c) == first; });
      }
      case types::kGreaterThanLink: {
        if (t.children.size() != 2) return false;
        double a = 0, b = 0;
        return number_of(*v_, substitute(t.children[0]), a) && number_of(*v_, substitute(t.children[1]), b) && a > b;
      }
      default:
        if (connective && p_.truth_value_evaluation() && all_bound(t.vars)) return true_by_truth_value(ti);
        return exists(ti);
    }
  }

  // OpenCog's crisp evaluation of a plain atom under a connective (its
  // TermMatchMixin, then EvaluationLink::crisp_eval_scratch): an
  // EvaluationLink, InheritanceLink or ImplicationLink is true by its truth
  // value's strength, the default (stv 1 0) for an atom the space does not
  // hold; a MemberLink is set membership ((Member A (Set ... A ...)));
  // a SubsetLink, that one SetLink's members are all another's; any other
  // link cannot be evaluated, which OpenCog takes as false.
  bool true_by_truth_value(int ti) const {
    const Term& t = terms_[static_cast<std::size_t>(ti)];
    auto set_members = [&](int c) -> std::optional<std::span<const Handle>> {
      Handle h = substitute(c);
      if (!h || tab_->type(h) != types::kSetLink) return std::nullopt;
      return tab_->outgoing(h);
    };
    switch (t.type) {
      case types::kEvaluationLink:
      case types::kInheritanceLink:
      case types::kImplicationLink: break;
      case types::kMemberLink: {
        if (t.children.size() != 2) return false;
        Handle member = substitute(t.children[0]);
        auto set = set_members(t.children[1]);
        return member && set && std::find(set->begin(), set->end(), member) != set->end();
      }
      case types::kSubsetLink: {
        if (t.children.size() != 2) return false;
        auto sub = set_members(t.children[0]), super = set_members(t.children[1]);
        return sub && super && std::all_of(sub->begin(), sub->end(), [&](Handle m) {
          return std::find(super->begin(), super->end(), m) != super->end();
        });
      }
      default: return false;
    }
    Handle h = substitute(ti);
    const auto* space = dynamic_cast<const atomspace::AtomSpace*>(v_);
    if (const auto* held = dynamic_cast<const atomspace::HeldAtomView*>(v_)) space = &held->space();
    if (!h || !space || !v_->contains(h)) return true;
    return space->tv(h).strength >= 0.5;
  }

  bool evaluate_atom(Handle h) const {
    Type t = tab_->type(h);
    auto out = tab_->outgoing(h);
    switch (t) {
      case types::kTrueLink: return true;
      case types::kFalseLink: return false;
      case types::kNotLink: return !std::all_of(out.begin(), out.end(), [&](Handle o) { return evaluate_atom(o); });
      case types::kOrLink:
      case types::kSequentialOrLink: return std::any_of(out.begin(), out.end(), [&](Handle o) { return evaluate_atom(o); });
      case types::kAndLink:
      case types::kSequentialAndLink: return std::all_of(out.begin(), out.end(), [&](Handle o) { return evaluate_atom(o); });
      case types::kPresentLink: return std::all_of(out.begin(), out.end(), [&](Handle o) { return v_->contains(o); });
      case types::kAbsentLink: return std::none_of(out.begin(), out.end(), [&](Handle o) { return v_->contains(o); });
      case types::kEqualLink:
      case types::kIdenticalLink:
        return std::all_of(out.begin(), out.end(), [&](Handle o) { return o == out[0]; });
      case types::kGreaterThanLink: {
        double a = 0, b = 0;
        return out.size() == 2 && number_of(*v_, out[0], a) && number_of(*v_, out[1], b) && a > b;
      }
      default: return v_->contains(h);
    }
  }

  const AtomView* v_ = nullptr;
  const atomspace::AtomTable* tab_ = nullptr;
  const Pattern& p_;
  const std::vector<Term>& terms_;
  std::vector<Handle> val_;
  std::vector<std::vector<Handle>> glob_;
  std::vector<char> glob_bound_;
  std::vector<char> clause_done_;
  std::vector<int> check_done_at_;
  int depth_ = 0;
  int clause_level_ = 0;
  // One candidate list per clause level; a deque, so that a deeper level's
  // growth never moves the list an outer level is iterating over.
  std::deque<std::vector<Handle>> cand_bufs_;
  std::vector<int> trail_;                       // variables bound by unify(), to undo
  mutable std::vector<Handle> scratch_cur_, scratch_next_;  // candidates() work space
  Grounding grounding_;
  const GroundingSink* sink_ = nullptr;
  absl::flat_hash_set<std::vector<Handle>> seen_;
  std::vector<int> choice_path_;  // the alternative taken at each ChoiceLink clause level
  std::vector<int> alt_taken_;    // per clause: the alternative it was last grounded by
  bool record_alternatives_;      // some clause is a ChoiceLink: report alt_taken_
};

Matcher::Matcher(const Pattern& pattern) : search_(std::make_unique<Search>(pattern)) {}
Matcher::~Matcher() = default;
Matcher::Matcher(Matcher&&) noexcept = default;

bool Matcher::run(const AtomView& view, std::span<const Handle> prebound, const GroundingSink& sink) {
  return search_->run(view, prebound, sink);
}

bool Matcher::satisfiable(const AtomView& view, std::span<const Handle> prebound) {
  bool found = false;
  GroundingSink sink = [&](const Grounding&) {
    found = true;
    return false;
  };
  search_->run(view, prebound, sink);
  return found;
}

bool match(const AtomView& view, const Pattern& pattern, std::span<const Handle> prebound, const GroundingSink& sink) {
  Search s(pattern);
  return s.run(view, prebound, sink);
}

std::vector<Grounding> find_groundings(const AtomView& view, const Pattern& pattern, std::span<const Handle> prebound) {
  std::vector<Grounding> out;
  GroundingSink sink = [&](const Grounding& g) {
    out.push_back(g);
    return true;
  };
  match(view, pattern, prebound, sink);
  return out;
}

bool satisfiable(const AtomView& view, const Pattern& pattern, std::span<const Handle> prebound) {
  bool found = false;
  GroundingSink sink = [&](const Grounding&) {
    found = true;
    return false;
  };
  match(view, pattern, prebound, sink);
  return found;
}

}  // namespace atomplan::query
