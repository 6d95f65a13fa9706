// The operator's facts and goal of a conversation (dialogue.h), kept in a
// knowledge base (persist/store.h) and shared with every shell, robot and
// node on it: what the shell and the service use. Without a store it is the
// conversation alone.
#pragma once

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "facts/fact.h"
#include "language/dialogue.h"
#include "atomplan/result.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/belief.h"
#include "persist/store.h"
#endif

namespace atomplan::persist {
class Store;
}

namespace atomplan::language {

// The shell's facts and goal kept in a knowledge base (--kb), shared with
// every other shell and robot on it. Each change runs in a write
// transaction: the newest stored belief first (what others said since),
// then the change, checked as sentences are, then written and committed;
// only then is the operator answered. A failure leaves the dialogue and
// the store as they were. Undo takes back this shell's own last change,
// not what others said meanwhile.
class SharedBelief {
 public:
  SharedBelief(persist::Store* store, Dialogue& dialogue) : store_(store), dialogue_(dialogue) {}
  bool shared() const { return store_ != nullptr; }

  // Takes what the store holds now; the error says why it cannot.
  Status refresh() {
#ifdef ATOMPLAN_HAVE_PERSIST
    if (store_ == nullptr) return Ok{};
    persist::Store::Transaction t(*store_, false);
    auto version = persist::belief_version(*store_);
    if (!version) return version.error();
    if (version.value() == seen_) return Ok{};  // nobody changed it since
    auto b = persist::read_belief(*store_);
    if (!b) return b.error();
    seen_ = version.value();
    if (b.value() == dialogue_.state()) return Ok{};
    if (std::string why = dialogue_.restore(b.value()); !why.empty()) {
      return Error{"the knowledge base's facts contradict each other: " + why};
    }
#endif
    return Ok{};
  }

  // Runs `change` on the dialogue as one committed step; the error says why
  // nothing changed.
  template <typename F>
  Status change(F&& change) {
    if (store_ == nullptr) {
      change();
      return Ok{};
    }
#ifdef ATOMPLAN_HAVE_PERSIST
    persist::Store::Transaction t(*store_, true);
    if (!t.status()) return t.status();
    if (Status s = refresh(); !s) return s;
    const facts::Belief before = dialogue_.state();
    change();
    const facts::Belief after = dialogue_.state();
    if (after == before) return Ok{};
    Status s = persist::write_belief(*store_, before, after);
    auto version = s ? persist::belief_version(*store_) : Result<std::int64_t>(s.error());
    if (version) s = t.commit();
    if (!s || !version) {
      dialogue_.restore(before);
      seen_ = -1;
      return s ? Status(version.error()) : s;
    }
    seen_ = version.value();
    mine_.emplace_back(before, after);
#endif
    return Ok{};
  }

  // This shell's last change taken back; false when there is none.
  bool undo(std::string& why) {
    if (store_ == nullptr) return dialogue_.undo();
    if (mine_.empty()) return false;
    const facts::Belief before = mine_.back().first;
    const facts::Belief after = mine_.back().second;
    bool undone = false;
    Status s = change([&] {
      facts::Belief now = dialogue_.state();
      struct Lists {
        std::vector<facts::SaidFact>* now;
        const std::vector<facts::SaidFact>* before;
        const std::vector<facts::SaidFact>* after;
      };
      for (const Lists& l :
           {Lists{&now.facts, &before.facts, &after.facts}, Lists{&now.goal, &before.goal, &after.goal}}) {
        auto in = [](const std::vector<facts::SaidFact>& list, const facts::SaidFact& f) {
          return std::any_of(list.begin(), list.end(), [&](const facts::SaidFact& g) { return g.fact == f.fact; });
        };
        std::erase_if(*l.now, [&](const facts::SaidFact& f) { return in(*l.after, f) && !in(*l.before, f); });
        for (const facts::SaidFact& f : *l.before) {
          if (!in(*l.after, f) && !in(*l.now, f)) l.now->push_back(f);
        }
      }
      why = dialogue_.restore(now);
      undone = why.empty();
    });
    if (!s) why = s.error().message;
    if (!undone) return false;
    mine_.pop_back();  // the change() above recorded the undo itself
    mine_.pop_back();
    return true;
  }

 private:
  persist::Store* store_;
  Dialogue& dialogue_;
  std::int64_t seen_ = -1;  // the belief_version() the dialogue holds
  std::vector<std::pair<facts::Belief, facts::Belief>> mine_;
};

}  // namespace atomplan::language
