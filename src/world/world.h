// A world of stacks: fixed surfaces (the workbench, bins) that hold stacks of
// movable objects, and a gripper that holds at most one. It is the
// simulator's ground truth and what the camera renders; it converts to and
// from the planner's facts (on, clear, in-hand, hand-free, is-a).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "facts/fact.h"
#include "atomplan/result.h"

namespace atomplan::world {

using facts::Fact;

struct World {
  std::vector<std::string> surfaces;                       // fixed objects, in display order
  // Each surface holds several stacks, each bottom first.
  std::map<std::string, std::vector<std::vector<std::string>>> piles;
  std::optional<std::string> held;

  // Where an object is: its surface, stack index and level (0 = on the surface).
  struct Place {
    std::string surface;
    std::size_t stack = 0, level = 0;
  };
  std::optional<Place> find(const std::string& object) const;
  std::vector<std::string> objects() const;  // every object on a surface or held
  // What `object` rests on (an object or a surface), if it rests.
  std::optional<std::string> below(const std::string& object) const;

  // The planner's facts for this world (kinds included).
  std::vector<Fact> facts() const;
  // A world from facts; an error if they do not describe stacks (a cycle, an
  // object on two things, an object on nothing known).
  static Result<World> from_facts(const std::vector<Fact>& facts);

  // Applies a manipulation step (pickup X S, place X S, unstack X Y, stack X
  // Y); an error says which precondition fails, and nothing changes.
  Status apply(const std::string& action, const std::vector<std::string>& args);
  bool operator==(const World&) const = default;
};

}  // namespace atomplan::world
