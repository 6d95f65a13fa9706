#include "world/world.h"

#include <algorithm>
#include <set>

namespace atomplan::world {

std::optional<World::Place> World::find(const std::string& object) const {
  for (const auto& [surface, stacks] : piles) {
    for (std::size_t s = 0; s < stacks.size(); ++s) {
      for (std::size_t l = 0; l < stacks[s].size(); ++l) {
        if (stacks[s][l] == object) return Place{surface, s, l};
      }
    }
  }
  return std::nullopt;
}

std::vector<std::string> World::objects() const {
  std::vector<std::string> out;
  for (const auto& [surface, stacks] : piles) {
    for (const auto& st : stacks) out.insert(out.end(), st.begin(), st.end());
  }
  if (held) out.push_back(*held);
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::string> World::below(const std::string& object) const {
  auto p = find(object);
  if (!p) return std::nullopt;
  if (p->level == 0) return p->surface;
  return piles.at(p->surface)[p->stack][p->level - 1];
}

std::vector<Fact> World::facts() const {
  std::vector<Fact> f;
  for (const std::string& s : surfaces) f.push_back({"is-a", {s, "fixed-object"}});
  for (const std::string& o : objects()) f.push_back({"is-a", {o, "object"}});
  for (const auto& [surface, stacks] : piles) {
    for (const auto& st : stacks) {
      for (std::size_t l = 0; l < st.size(); ++l) f.push_back({"on", {st[l], l == 0 ? surface : st[l - 1]}});
      if (!st.empty()) f.push_back({"clear", {st.back()}});
    }
  }
  if (held) {
    f.push_back({"in-hand", {*held}});
  } else {
    f.push_back({"hand-free", {}});
  }
  return f;
}

Result<World> World::from_facts(const std::vector<Fact>& facts) {
  World w;
  std::map<std::string, std::string> on;  // object -> below
  for (const Fact& f : facts) {
    if (f.predicate == "is-a" && f.args[1] == "fixed-object") w.surfaces.push_back(f.args[0]);
    if (f.predicate == "in-hand") {
      if (w.held) return Error{"two objects in the hand: " + *w.held + " and " + f.args[0]};
      w.held = f.args[0];
    }
    if (f.predicate == "on") {
      auto [it, fresh] = on.emplace(f.args[0], f.args[1]);
      if (!fresh && it->second != f.args[1]) return Error{f.args[0] + " is on both " + it->second + " and " + f.args[1]};
    }
  }
  std::sort(w.surfaces.begin(), w.surfaces.end());
  w.surfaces.erase(std::unique(w.surfaces.begin(), w.surfaces.end()), w.surfaces.end());
  auto is_surface = [&](const std::string& s) { return std::find(w.surfaces.begin(), w.surfaces.end(), s) != w.surfaces.end(); };
  // Build stacks from the objects that rest directly on surfaces, upwards.
  std::map<std::string, std::string> above;
  for (const auto& [x, y] : on) {
    if (!is_surface(y)) {
      if (!above.emplace(y, x).second) return Error{"two objects on " + y};
    }
  }
  std::size_t placed = 0;
  for (const auto& [x, y] : on) {
    if (!is_surface(y)) continue;
    std::vector<std::string> stack{x};
    for (auto it = above.find(x); it != above.end(); it = above.find(it->second)) {
      stack.push_back(it->second);
      if (stack.size() > on.size()) return Error{"a cycle of on through " + x};
    }
    placed += stack.size();
    w.piles[y].push_back(std::move(stack));
  }
  if (placed != on.size()) return Error{"some objects rest on nothing that stands on a surface (a cycle, or an unknown support)"};
  return w;
}

Status World::apply(const std::string& action, const std::vector<std::string>& args) {
  if (args.size() != 2) return Error{action + " takes two arguments"};
  const std::string& x = args[0];
  const std::string& y = args[1];
  auto top_of = [&](const std::string& o) -> std::optional<Place> {
    auto p = find(o);
    if (!p || p->level + 1 != piles[p->surface][p->stack].size()) return std::nullopt;
    return p;
  };
  auto is_surface = [&](const std::string& s) { return std::find(surfaces.begin(), surfaces.end(), s) != surfaces.end(); };
  if (action == "pickup" || action == "unstack") {
    if (held) return Error{"the gripper already holds " + *held};
    auto p = top_of(x);
    if (!p) return Error{x + " is not clear, or not there"};
    if (below(x) != y) return Error{x + " is not on " + y};
    if ((action == "pickup") != is_surface(y)) return Error{y + (action == "pickup" ? " is not a fixed surface" : " is a fixed surface")};
    auto& stacks = piles[p->surface];
    stacks[p->stack].pop_back();
    if (stacks[p->stack].empty()) stacks.erase(stacks.begin() + static_cast<long>(p->stack));
    held = x;
    return Ok{};
  }
  if (action == "place" || action == "stack") {
    if (held != x) return Error{"the gripper does not hold " + x};
    if (action == "place") {
      if (!is_surface(y)) return Error{y + " is not a fixed surface"};
      piles[y].push_back({x});
    } else {
      auto p = top_of(y);
      if (!p) return Error{y + " is not clear, or not there"};
      piles[p->surface][p->stack].push_back(x);
    }
    held.reset();
    return Ok{};
  }
  return Error{"unknown action " + action};
}

}  // namespace atomplan::world
