#include "planner/search/state_space.h"

#include <algorithm>

namespace atomplan::planner {

GroundedSpace::GroundedSpace(const Task& task, GroundedTask& grounded, const ObjectSymmetries* symmetries,
                             std::vector<std::uint64_t> start)
    : task_(task), gt_(grounded), symmetries_(symmetries), start_(std::move(start)), states_(grounded.words(), symmetries) {}

void GroundedSpace::start() {
  if (states_.size() > 0) return;
  if (start_.empty()) start_ = gt_.pack(task_.initial);
  std::copy(start_.begin(), start_.end(), states_.scratch());
  states_.insert(0, 0);
}

std::vector<Transition> GroundedSpace::path(std::uint32_t id) const {
  if (symmetries_ == nullptr || symmetries_->empty()) return states_.path(id, gt_);
  std::vector<std::uint32_t> chain;  // the states after each step
  for (std::uint32_t s = id; s != 0; s = states_.parent(s)) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  const std::size_t words = gt_.words(), key_words = symmetries_->key_words();
  std::vector<std::uint64_t> at(states_.bits(0), states_.bits(0) + words), next(words), want(key_words), got(key_words);
  std::vector<std::uint32_t> applicable;
  std::vector<Transition> plan;
  auto leads_to_wanted = [&](std::uint32_t o) {
    if (!gt_.applicable(gt_.operators()[o], at.data())) return false;
    gt_.apply(o, at.data(), next.data());
    symmetries_->canonicalize(next.data(), got.data());
    return got == want;
  };
  for (std::uint32_t s : chain) {
    symmetries_->canonicalize(states_.bits(s), want.data());
    std::uint32_t o = states_.op(s);
    if (!leads_to_wanted(o)) {
      gt_.applicable_operators(at.data(), applicable);
      auto it = std::find_if(applicable.begin(), applicable.end(), leads_to_wanted);
      if (it == applicable.end()) return states_.path(id, gt_);  // cannot happen; the plan's replay would say so
      o = *it;
    }
    at.swap(next);
    plan.push_back(Transition{gt_.operators()[o].action, gt_.operators()[o].values});
  }
  return plan;
}

std::unique_ptr<StateSpace> GroundedSpace::fork(std::uint32_t id) {
  const std::uint64_t* b = states_.bits(id);
  return std::make_unique<GroundedSpace>(task_, gt_, symmetries_, std::vector<std::uint64_t>(b, b + gt_.words()));
}

void LiftedSpace::goal_atoms(const Task& task, std::vector<Handle>& pos, std::vector<Handle>& neg) {
  pos = task.goal.constant_clauses();
  neg.clear();
  for (const query::Check& c : task.goal.checks()) {
    if (c.kind != query::Check::Kind::kAbsent) continue;
    Handle h = task.goal.terms()[static_cast<std::size_t>(c.term)].atom;
    if (!task.kb->table().has_variables(h)) neg.push_back(h);
  }
}

GoalFacts LiftedSpace::goal_facts(const Task& task) {
  std::vector<Handle> pos, neg;
  goal_atoms(task, pos, neg);
  GoalFacts g;
  for (std::uint32_t i = 0; i < pos.size() + neg.size(); ++i) (i < pos.size() ? g.pos : g.neg).push_back(i);
  return g;
}

LiftedSpace::LiftedSpace(const Task& task, LiftedSuccessorGenerator& generator, const GroundedTask* relaxed,
                         std::optional<State> start)
    : LiftedSpace(task, generator, relaxed, std::move(start), nullptr) {}

LiftedSpace::LiftedSpace(const Task& task, LiftedSuccessorGenerator& generator, const GroundedTask* relaxed,
                         std::optional<State> start, std::shared_ptr<Operators> ops)
    : task_(task), gen_(generator), relaxed_(relaxed), start_(std::move(start)), ops_(std::move(ops)) {
  if (!ops_) {
    ops_ = std::make_shared<Operators>();
    if (relaxed_ != nullptr) {
      const std::vector<Operator>& all = relaxed_->operators();
      ops_->base = all.size();
      ops_->id.reserve(all.size());
      for (std::uint32_t o = 0; o < all.size(); ++o) ops_->id.try_emplace(std::make_pair(all[o].action, all[o].values), o);
    }
  }
  if (relaxed_ != nullptr) {
    words_ = relaxed_->words();
  } else {
    goal_atoms(task, goal_pos_, goal_neg_);
    words_ = std::max<std::size_t>(1, (goal_pos_.size() + goal_neg_.size() + 63) / 64);
  }
  facts_ = ChunkedVector<std::uint64_t, 12>(words_);
}

void LiftedSpace::start() {
  if (states_.size() > 0) return;
  if (!start_) start_ = task_.initial;
  states_.insert(*start_);
  links_.emplace_back(0, 0);
  store_facts(*start_);
}

void LiftedSpace::store_facts(const State& s) {
  std::uint64_t* out = facts_.push_back();
  std::fill(out, out + words_, 0);
  if (relaxed_ != nullptr) {
    const std::vector<std::uint64_t> bits = relaxed_->pack(s);
    std::copy(bits.begin(), bits.end(), out);
    return;
  }
  auto set_if_held = [&](Handle h, std::size_t bit) {
    if (std::binary_search(s.begin(), s.end(), h)) out[bit / 64] |= std::uint64_t{1} << (bit % 64);
  };
  for (std::size_t i = 0; i < goal_pos_.size(); ++i) set_if_held(goal_pos_[i], i);
  for (std::size_t i = 0; i < goal_neg_.size(); ++i) set_if_held(goal_neg_[i], goal_pos_.size() + i);
}

std::uint32_t LiftedSpace::number(const Transition& t) {
  auto [it, fresh] = ops_->id.try_emplace(std::make_pair(t.action, t.values),
                                          static_cast<std::uint32_t>(ops_->base + ops_->extra.size()));
  if (fresh) ops_->extra.push_back(t);
  return it->second;
}

Transition LiftedSpace::transition(std::uint32_t op) const {
  if (op < ops_->base) {
    const Operator& o = relaxed_->operators()[op];
    return Transition{o.action, o.values};
  }
  return ops_->extra[op - ops_->base];
}

int LiftedSpace::cost(std::uint32_t op, CostType type) const {
  if (op < ops_->base) return relaxed_->cost(op, type);
  if (type == CostType::kOne) return 1;
  const int c = task_.search_cost(ops_->extra[op - ops_->base]);
  return type == CostType::kPlusOne ? c + task_.cost_scale : c;
}

void LiftedSpace::applicable(std::uint32_t id, std::vector<std::uint32_t>& out) {
  if (expanded_ != id) {
    transitions_.clear();
    successors_.clear();
    gen_.expand(states_.get(id), transitions_, successors_);
    expanded_ops_.clear();
    for (const Transition& t : transitions_) expanded_ops_.push_back(number(t));
    expanded_ = id;
  }
  next_ = 0;
  out = expanded_ops_;
}

void LiftedSpace::generate(std::uint32_t id, std::uint32_t op) {
  if (expanded_ == id) {
    // The searches generate a state's successors in the order applicable()
    // gave them: look at the next one first.
    std::size_t k = next_ < expanded_ops_.size() && expanded_ops_[next_] == op
                        ? next_
                        : static_cast<std::size_t>(std::find(expanded_ops_.begin(), expanded_ops_.end(), op) -
                                                   expanded_ops_.begin());
    if (k < expanded_ops_.size()) {
      pending_ = successors_[k];
      next_ = k + 1;
      return;
    }
  }
  pending_ = gen_.apply(states_.get(id), transition(op));
}

std::pair<std::uint32_t, bool> LiftedSpace::insert_pending(std::uint32_t parent, std::uint32_t op) {
  auto r = states_.insert(pending_);
  if (r.second) {
    links_.emplace_back(parent, op);
    store_facts(pending_);
  }
  return r;
}

std::vector<Transition> LiftedSpace::path(std::uint32_t id) const {
  std::vector<Transition> plan;
  for (std::uint32_t s = id; s != 0; s = links_[s].first) plan.push_back(transition(links_[s].second));
  std::reverse(plan.begin(), plan.end());
  return plan;
}

std::unique_ptr<StateSpace> LiftedSpace::fork(std::uint32_t id) {
  return std::unique_ptr<StateSpace>(new LiftedSpace(task_, gen_, relaxed_, states_.get(id), ops_));
}

std::size_t LiftedSpace::bytes() const {
  return states_.bytes() + links_.capacity() * sizeof(links_[0]) + facts_.bytes() +
         ops_->extra.size() * sizeof(Transition);
}

}  // namespace atomplan::planner
