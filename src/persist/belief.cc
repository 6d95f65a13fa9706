#include "persist/belief.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace atomplan::persist {

using atomspace::AtomSpace;
using atomspace::Handle;
namespace types = atomspace::types;

namespace {

constexpr const char* kMarker[2] = {"atomplan:belief", "atomplan:goal"};
constexpr const char* kSaid = "atomplan:said";

Handle member(AtomSpace& space, const facts::Fact& f, bool goal) {
  Handle fact = facts::fact_atom(space, f);
  Handle marker = space.add_node(types::kConceptNode, kMarker[goal ? 1 : 0]);
  return space.add_link(types::kMemberLink, {fact, marker});
}

}  // namespace

Result<facts::Belief> read_belief(Store& store) {
  AtomSpace space;
  facts::Belief b;
  Store::Transaction t(store, false);
  if (!t.status()) return t.status().error();
  Handle said = space.add_node(types::kPredicateNode, kSaid);
  for (int goal = 0; goal < 2; ++goal) {
    Handle marker = space.add_node(types::kConceptNode, kMarker[goal]);
    auto n = store.fetch_incoming_set(space, marker, types::kMemberLink);
    if (!n) return n.error();
    // Creation order: the order the facts were told in.
    std::vector<Handle> links = space.incoming_by_type(marker, types::kMemberLink);
    std::sort(links.begin(), links.end());
    for (Handle l : links) {
      Handle atom = space.outgoing(l)[0];
      auto f = facts::atom_fact(space, atom);
      if (!f) {
        return Error{"the knowledge base " + store.url() + " has bad content: a " + kMarker[goal] +
                     " member is not a fact of the domain's vocabulary; nothing was read"};
      }
      atomspace::Value v = space.value(l, said);
      std::string sentence = v.kind == atomspace::Value::Kind::kStringValue && !v.strings.empty() ? v.strings[0] : "";
      (goal ? b.goal : b.facts).push_back({*f, sentence});
    }
  }
  if (Status s = t.commit(); !s) return s.error();
  return b;
}

Status write_belief(Store& store, const facts::Belief& before, const facts::Belief& after) {
  AtomSpace space;
  Handle said = space.add_node(types::kPredicateNode, kSaid);
  Store::Transaction t(store, true);
  if (!t.status()) return t.status();
  for (int goal = 0; goal < 2; ++goal) {
    const auto& old = goal ? before.goal : before.facts;
    const auto& now = goal ? after.goal : after.facts;
    auto has = [](const std::vector<facts::SaidFact>& list, const facts::Fact& f) {
      return std::any_of(list.begin(), list.end(), [&](const facts::SaidFact& s) { return s.fact == f; });
    };
    for (const facts::SaidFact& f : old) {
      if (has(now, f.fact)) continue;
      Handle m = member(space, f.fact, goal != 0);
      if (auto r = store.remove(space, m, true); !r) return r.error();
    }
    for (const facts::SaidFact& f : now) {
      if (has(old, f.fact)) continue;
      Handle m = member(space, f.fact, goal != 0);
      space.set_value(m, said, atomspace::Value::string_value({f.sentence}));
      if (Status s = store.store_atom(space, m); !s) return s;
    }
  }
  auto bump = store.database().prepare(
      "INSERT INTO atomplan_meta(key, value) VALUES ('belief_version', '1') ON CONFLICT (key) DO UPDATE SET "
      "value = CAST(CAST(atomplan_meta.value AS INTEGER) + 1 AS TEXT)");
  if (!bump) return bump.error();
  if (Status s = bump.value()->run({}); !s) return s;
  return t.commit();
}

Result<std::int64_t> belief_version(Store& store) {
  auto q = store.database().prepare("SELECT value FROM atomplan_meta WHERE key = 'belief_version'");
  if (!q) return q.error();
  std::int64_t v = 0;
  bool number = true;
  std::string text;
  if (Status s = q.value()->run({}, [&](const Row& r) {
        text = std::string(r.text(0));
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        number = ec == std::errc() && end == text.data() + text.size() && v >= 0;
      });
      !s) {
    return s.error();
  }
  if (!number) {
    std::string shown;  // printable, and short
    for (char c : text.substr(0, 40)) shown += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return Error{"the knowledge base " + store.url() + " has bad content: its belief_version \"" + shown +
                 "\" is not a count; nothing was read"};
  }
  return v;
}

}  // namespace atomplan::persist
