// FlatOperators: a grounded task's operator lists as flat arrays, with the
// inverse lists from facts to the operators that need or add them (internal
// to the relaxation heuristics).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounding/grounded_task.h"

namespace atomplan::planner {

// The operators' lists as flat arrays (for locality), with the inverse
// lists from facts to the operators that need or add them.
//
// A conditional effect is a relaxed operator of its own, after the task's
// operators: the step's preconditions and the effect's, its adds; parent
// maps every relaxed operator to the task's operator it belongs to.
struct FlatOperators {
  std::vector<std::uint32_t> pre_begin, pre, add_begin, add;
  std::vector<std::uint32_t> by_pre_begin, by_pre, by_add_begin, by_add;
  std::vector<std::uint32_t> no_pre;
  std::vector<std::uint32_t> parent;

  explicit FlatOperators(const GroundedTask& t) {
    const auto& ops = t.operators();
    const std::size_t nf = t.num_facts();
    auto flatten = [&](auto member, auto cond_member, std::vector<std::uint32_t>& begin,
                       std::vector<std::uint32_t>& data) {
      begin.assign(1, 0);
      for (const Operator& o : ops) {
        const std::vector<std::uint32_t>& v = o.*member;
        data.insert(data.end(), v.begin(), v.end());
        begin.push_back(static_cast<std::uint32_t>(data.size()));
      }
      for (const Operator& o : ops) {
        for (const CondEffect& e : o.cond) {
          if (cond_member == &CondEffect::pre) data.insert(data.end(), o.pre.begin(), o.pre.end());
          const std::vector<std::uint32_t>& v = e.*cond_member;
          data.insert(data.end(), v.begin(), v.end());
          begin.push_back(static_cast<std::uint32_t>(data.size()));
        }
      }
    };
    flatten(&Operator::pre, &CondEffect::pre, pre_begin, pre);
    flatten(&Operator::add, &CondEffect::add, add_begin, add);
    for (std::uint32_t o = 0; o < ops.size(); ++o) parent.push_back(o);
    for (std::uint32_t o = 0; o < ops.size(); ++o) {
      for (std::size_t k = 0; k < ops[o].cond.size(); ++k) parent.push_back(o);
    }
    auto invert = [&](const std::vector<std::uint32_t>& begin, const std::vector<std::uint32_t>& data,
                      std::vector<std::uint32_t>& inv_begin, std::vector<std::uint32_t>& inv) {
      inv_begin.assign(nf + 1, 0);
      for (std::uint32_t f : data) ++inv_begin[f + 1];
      for (std::size_t f = 0; f < nf; ++f) inv_begin[f + 1] += inv_begin[f];
      inv.resize(data.size());
      std::vector<std::uint32_t> at(inv_begin.begin(), inv_begin.end() - 1);
      for (std::uint32_t o = 0; o + 1 < begin.size(); ++o) {
        for (std::uint32_t i = begin[o]; i < begin[o + 1]; ++i) inv[at[data[i]]++] = o;
      }
    };
    invert(pre_begin, pre, by_pre_begin, by_pre);
    invert(add_begin, add, by_add_begin, by_add);
    for (std::uint32_t o = 0; o < size(); ++o) {
      if (pre_begin[o] == pre_begin[o + 1]) no_pre.push_back(o);
    }
  }
  std::size_t size() const { return pre_begin.size() - 1; }
};

}  // namespace atomplan::planner
