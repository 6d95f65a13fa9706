#include "language/dialogue.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "atomese/writer.h"
#include "language/words.h"

namespace atomplan::language {
namespace {

bool is_kind(const std::vector<Fact>& facts, const std::string& x, const std::string& kind) {
  return std::find(facts.begin(), facts.end(), Fact{"is-a", {x, kind}}) != facts.end();
}

std::string quote(const std::string& s) { return "\"" + s + "\""; }

// The facts with what follows from them under the closed world (dialogue.h).
std::vector<Fact> complete(const std::vector<Fact>& facts) {
  std::vector<Fact> all = facts;
  auto add = [&](Fact f) {
    if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(std::move(f));
  };
  add({"is-a", {"robot", "robot"}});
  bool holding = false;
  for (const Fact& f : facts) holding = holding || f.predicate == "in-hand";
  if (!holding) add({"hand-free", {}});
  for (const Fact& f : facts) {
    if (f.predicate != "is-a" || f.args[1] != "object") continue;
    const std::string& x = f.args[0];
    bool covered = std::any_of(facts.begin(), facts.end(), [&](const Fact& g) {
      return (g.predicate == "on" && g.args[1] == x) || (g.predicate == "in-hand" && g.args[0] == x);
    });
    if (!covered) add({"clear", {x}});
  }
  return all;
}


}  // namespace

Dialogue::Dialogue(Interpreter& interpreter) : interpreter_(interpreter) { refresh_names(); }

void Dialogue::set_domain_names(std::vector<std::string> names) {
  domain_names_ = std::move(names);
  refresh_names();
}

void Dialogue::refresh_names() {
  std::set<std::string> names(domain_names_.begin(), domain_names_.end());
  for (const auto* list : {&facts_, &goal_}) {
    for (const Fact& f : *list) names.insert(f.args.begin(), f.args.end());
  }
  names.insert({"object", "fixed-object", "robot", "workbench"});
  interpreter_.set_known_names(std::vector<std::string>(names.begin(), names.end()));
}

bool Dialogue::holds(const std::vector<Fact>& facts, const Fact& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}

std::string Dialogue::conflict(const Fact& f, const std::vector<Fact>& facts,
                               const std::vector<std::string>& said) {
  auto earlier = [&](std::size_t i) { return " (you said: \"" + said[i] + "\")"; };
  const std::string& x = f.args.empty() ? std::string() : f.args[0];
  if (f.predicate == "on" && x == f.args[1]) return x + " cannot be on itself";
  for (std::size_t i = 0; i < facts.size(); ++i) {
    const Fact& g = facts[i];
    if (g == f) continue;
    if (f.predicate == "on") {
      const std::string& y = f.args[1];
      if (g.predicate == "on" && g.args[0] == x) return x + " is already on " + g.args[1] + earlier(i);
      if (g.predicate == "in-hand" && (g.args[0] == x || g.args[0] == y)) {
        return "the robot is holding " + g.args[0] + earlier(i);
      }
      if (g.predicate == "on" && g.args[1] == y && is_kind(facts, y, "object")) {
        return g.args[0] + " is already on " + y + earlier(i);
      }
      if (g.predicate == "clear" && g.args[0] == y && is_kind(facts, y, "object")) {
        return y + " is clear" + earlier(i);
      }
      if (g == Fact{"is-a", {x, "fixed-object"}}) return x + " is a fixed object, which rests on nothing" + earlier(i);
    }
    if (f.predicate == "in-hand") {
      if (g.predicate == "in-hand") return "the robot is already holding " + g.args[0] + earlier(i);
      if (g.predicate == "hand-free") return "the gripper is empty" + earlier(i);
      if (g.predicate == "on" && (g.args[0] == x || g.args[1] == x)) return g.args[0] + " is on " + g.args[1] + earlier(i);
      if (g == Fact{"is-a", {x, "fixed-object"}}) return x + " is a fixed object, which cannot be held" + earlier(i);
    }
    if (f.predicate == "hand-free" && g.predicate == "in-hand") return "the robot is holding " + g.args[0] + earlier(i);
    if (f.predicate == "clear" && g.predicate == "on" && g.args[1] == x) {
      return g.args[0] + " is on " + x + earlier(i);
    }
    if (f.predicate == "is-a") {
      const std::string& k = f.args[1];
      if (k == "fixed-object" && g == Fact{"is-a", {x, "object"}}) return x + " is a movable object" + earlier(i);
      if (k == "object" && g == Fact{"is-a", {x, "fixed-object"}}) return x + " is a fixed object" + earlier(i);
      if (k == "fixed-object" && g.predicate == "in-hand" && g.args[0] == x) return "the robot is holding " + x + earlier(i);
      if (k == "fixed-object" && g.predicate == "on" && g.args[0] == x) return x + " is on " + g.args[1] + earlier(i);
    }
  }
  if (f.predicate == "on") {  // a cycle through the new fact
    std::string at = f.args[1];
    for (std::size_t steps = 0; steps <= facts.size(); ++steps) {
      auto it = std::find_if(facts.begin(), facts.end(),
                             [&](const Fact& g) { return g.predicate == "on" && g.args[0] == at; });
      if (it == facts.end()) break;
      at = it->args[1];
      if (at == x) return "that would make a cycle: " + f.args[1] + " rests on " + x + earlier(it - facts.begin());
    }
  }
  return "";
}

std::string Dialogue::join(std::vector<Fact>& facts, std::vector<std::string>& said, const Fact& f,
                           const std::string& sentence, bool give_way, std::vector<Fact>& replaced) {
  std::string why = conflict(f, facts, said);
  if (!why.empty() && give_way) {
    // A goal the operator changes: the goal facts it contradicts one by one
    // (SnapRing1 on the workbench, not on SnapRing2 any more) give way; what
    // it contradicts only with several is still refused.
    std::vector<Fact> kept, gone;
    std::vector<std::string> kept_said;
    for (std::size_t i = 0; i < facts.size(); ++i) {
      const bool clash = !conflict(f, {facts[i]}, {said[i]}).empty();
      (clash ? gone : kept).push_back(facts[i]);
      if (!clash) kept_said.push_back(said[i]);
    }
    if (conflict(f, kept, kept_said).empty()) {
      facts = std::move(kept);
      said = std::move(kept_said);
      replaced.insert(replaced.end(), gone.begin(), gone.end());
      why.clear();
    }
  }
  if (!why.empty()) return why;
  facts.push_back(f);
  said.push_back(sentence);
  return "";
}

std::vector<std::vector<Fact>> Dialogue::goal_steps() const {
  std::vector<std::vector<Fact>> steps = waypoints_;
  if (!goal_.empty()) steps.push_back(goal_);
  return steps;
}

std::vector<std::vector<Fact>> Dialogue::ordered_goal(const std::vector<Interpretation>& sentences, std::string& why) {
  std::vector<std::vector<Fact>> steps(1);
  std::vector<std::string> said;
  std::vector<Fact> replaced;
  for (const Interpretation& in : sentences) {
    std::size_t step = 0, left = in.steps.empty() ? in.facts.size() : in.steps[0];
    if (in.continues && !steps.back().empty()) steps.push_back(steps.back());
    for (const Fact& f : in.facts) {
      while (left == 0 && step + 1 < in.steps.size()) {
        left = in.steps[++step];
        if (!steps.back().empty()) steps.push_back(steps.back());
      }
      --left;
      if (holds(steps.back(), f)) continue;
      why = join(steps.back(), said, f, in.sentence, true, replaced);
      if (!why.empty()) return {};
    }
    said.resize(steps.back().size(), in.sentence);
  }
  if (steps.back().empty()) steps.pop_back();
  return steps;
}

facts::Belief Dialogue::state() const {
  facts::Belief b;
  for (std::size_t i = 0; i < facts_.size(); ++i) b.facts.push_back({facts_[i], said_[i]});
  for (std::size_t i = 0; i < goal_.size(); ++i) b.goal.push_back({goal_[i], goal_said_[i]});
  return b;
}

std::string Dialogue::restore(const facts::Belief& belief, bool undoable) {
  std::vector<Fact> facts, goal;
  std::vector<std::string> said, goal_said;
  for (const auto& [list, out, out_said] : {std::tuple{&belief.facts, &facts, &said},
                                            std::tuple{&belief.goal, &goal, &goal_said}}) {
    for (const facts::SaidFact& f : *list) {
      if (holds(*out, f.fact)) continue;
      if (std::string why = conflict(f.fact, *out, *out_said); !why.empty()) return why;
      out->push_back(f.fact);
      out_said->push_back(f.sentence);
    }
  }
  if (undoable) remember();
  if (goal != goal_) waypoints_.clear();  // the order belongs to the goal it was said with
  facts_ = std::move(facts);
  goal_ = std::move(goal);
  said_ = std::move(said);
  goal_said_ = std::move(goal_said);
  refresh_names();
  return "";
}

void Dialogue::remember() { history_.push_back(Change{facts_, goal_, said_, goal_said_, waypoints_}); }

bool Dialogue::undo() {
  if (history_.empty()) return false;
  Change c = std::move(history_.back());
  history_.pop_back();
  facts_ = std::move(c.facts);
  goal_ = std::move(c.goal);
  said_ = std::move(c.said);
  goal_said_ = std::move(c.goal_said);
  waypoints_ = std::move(c.waypoints);
  refresh_names();
  return true;
}

namespace {

// `sentence` with each whole word `word` written `instead`.
std::string replace_word(const std::string& sentence, const std::string& word, const std::string& instead) {
  std::string out;
  std::size_t i = 0;
  auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; };
  while (i < sentence.size()) {
    const bool starts = sentence.compare(i, word.size(), word) == 0 && (i == 0 || !part(sentence[i - 1])) &&
                        (i + word.size() == sentence.size() || !part(sentence[i + word.size()]));
    if (starts) {
      out += instead;
      i += word.size();
    } else {
      out += sentence[i++];
    }
  }
  return out;
}

}  // namespace

std::optional<Dialogue::Reply> Dialogue::confirm(const std::string& sentence) {
  if (!pending_) return std::nullopt;
  Pending p = std::move(*pending_);
  pending_.reset();
  const std::string k = key(sentence);
  const bool yes = k == "yes" || k == "y" || k == "yeah" || k == "yep" || k == "right" || k == "correct" ||
                   k == "yesplease" || k == "yesidid" || k == "thatsright" || k == "sure" || k == "ok" || k == "okay";
  const bool no = k == "no" || k == "n" || k == "nope" || k == "noidid" || k == "noitsnew" || k == "noitisnew";
  if (yes) {
    Reply r = interpret_and_apply(replace_word(p.sentence, p.suggestion.word, p.suggestion.instead), p.as_goal);
    r.text = "(" + p.suggestion.instead + ") " + r.text;
    return r;
  }
  if (no && p.suggestion.name) {
    interpreter_.accept_new_name(p.suggestion.word);
    Reply r = interpret_and_apply(p.sentence, p.as_goal);
    r.text = "(" + p.suggestion.word + " is a new object) " + r.text;
    return r;
  }
  if (no) {
    Reply r;
    r.interpretation.sentence = sentence;
    r.understood = true;
    r.text = "Then I cannot use '" + p.suggestion.word + "': I know on, in, on top of and under.";
    return r;
  }
  return std::nullopt;  // another sentence: the question lapses
}

Dialogue::Reply Dialogue::tell(const std::string& sentence, bool as_goal) {
  if (auto r = confirm(sentence)) return *r;
  return interpret_and_apply(sentence, as_goal);
}

Dialogue::Reply Dialogue::interpret_and_apply(const std::string& sentence, bool as_goal) {
  Reply r;
  r.interpretation = interpreter_.interpret(sentence, as_goal);
  const Interpretation& in = r.interpretation;
  std::string notes;
  for (const std::string& n : in.notes) notes += " (" + n + ".)";
  switch (in.kind) {
    case SentenceKind::kUnknown:
      if (in.suggestion) {
        pending_ = Pending{sentence, as_goal, *in.suggestion};
        r.text = with_full_stop(in.error) + " (yes or no)";
        return r;
      }
      r.text = "I did not understand \"" + sentence + "\": " + with_full_stop(in.error);
      return r;
    case SentenceKind::kQuestion:
      r.understood = true;
      r.text = answer(*in.question, knowledge());
      return r;
    case SentenceKind::kRetraction: {
      r.understood = true;
      std::vector<Fact> kept;
      std::vector<std::string> kept_said;
      for (std::size_t i = 0; i < facts_.size(); ++i) {
        if (!holds(in.facts, facts_[i])) kept.push_back(facts_[i]), kept_said.push_back(said_[i]);
      }
      if (kept.size() == facts_.size()) {
        r.text = "I did not know that; nothing changed.";
        return r;
      }
      remember();
      facts_ = std::move(kept);
      said_ = std::move(kept_said);
      r.changed = true;
      r.text = "Noted: no longer " + in.facts[0].to_string() + ".";
      refresh_names();
      return r;
    }
    case SentenceKind::kFact:
    case SentenceKind::kGoal: {
      r.understood = true;
      const bool goal = in.kind == SentenceKind::kGoal;
      std::vector<Fact> next = goal ? goal_ : facts_;
      std::vector<std::string> next_said = goal ? goal_said_ : said_;
      std::vector<std::vector<Fact>> waypoints = waypoints_;
      std::size_t added = 0;
      std::vector<Fact> replaced;  // goal facts the new ones take the place of
      // An ordered request: the goal so far is reached first, then each step
      // in turn (a step's facts give way to the ones of a later step).
      std::vector<std::size_t> starts;  // where each later step begins in in.facts
      for (std::size_t i = 0, at = 0; i < in.steps.size(); at += in.steps[i++]) {
        if (i > 0) starts.push_back(at);
      }
      if (goal && in.continues && !next.empty()) starts.insert(starts.begin(), 0);
      for (std::size_t i = 0; i < in.facts.size(); ++i) {
        const Fact& f = in.facts[i];
        if (std::find(starts.begin(), starts.end(), i) != starts.end() && !next.empty()) {
          if (waypoints.empty() || waypoints.back() != next) waypoints.push_back(next);
        }
        if (holds(next, f)) continue;
        if (goal) {
          // A goal against what the objects are (a fixed object moved) can
          // never hold, whatever the plan.
          std::vector<Fact> kinds;
          std::vector<std::string> kinds_said;
          for (std::size_t k = 0; k < facts_.size(); ++k) {
            if (facts_[k].predicate == "is-a") kinds.push_back(facts_[k]), kinds_said.push_back(said_[k]);
          }
          if (std::string never = conflict(f, kinds, kinds_said); !never.empty()) {
            r.contradiction = true;
            r.reason = f.to_string() + " can never hold: " + never;
            r.text = "That goal can never hold: " + never + ". Nothing changed.";
            return r;
          }
        }
        std::string why = join(next, next_said, f, sentence, goal || in.correction, replaced);
        if (!why.empty()) {
          r.contradiction = true;
          r.reason = why;
          r.text = "That contradicts what I know: " + why + ". Nothing changed.";
          return r;
        }
        ++added;
      }
      const bool ordered = waypoints != waypoints_;
      if (added == 0 && !ordered) {
        r.text = goal ? "That is already part of the goal." : "I know.";
        return r;
      }
      remember();
      (goal ? goal_ : facts_) = std::move(next);
      (goal ? goal_said_ : said_) = std::move(next_said);
      if (goal) waypoints_ = std::move(waypoints);
      r.changed = true;
      std::string list, instead;
      for (std::size_t i = 0; i < in.facts.size(); ++i) {
        const bool later = std::find(starts.begin(), starts.end(), i) != starts.end();
        list += (list.empty() ? "" : later ? "; then " : ", ") + in.facts[i].to_string();
      }
      for (const Fact& f : replaced) instead += (instead.empty() ? "" : ", ") + f.to_string();
      const bool after = !starts.empty() && starts.front() == 0;  // "Then ...": after the goal so far
      const std::string what = after ? "Goal, after what comes before it: "
                               : ordered ? "Goal, in this order: "
                               : goal    ? "Goal: "
                                         : "Noted: ";
      r.text = replaced.empty() || ordered
                   ? what + list + "."
                   : (goal ? "Goal changed: " : "Corrected: ") + list + " instead of " + instead + ".";
      r.text += notes;
      refresh_names();
      return r;
    }
  }
  return r;
}

std::vector<Dialogue::Reply> Dialogue::tell_text(const std::string& text, bool as_goal) {
  const std::vector<std::string> sentences = split_sentences(text);
  if (sentences.size() == 1) return {tell(sentences[0], as_goal)};
  // One input, one decision: every sentence is taken, or none.
  const Change before{facts_, goal_, said_, goal_said_, waypoints_};
  const std::size_t history = history_.size();
  std::vector<Reply> out;
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    Reply r = tell(sentences[i], as_goal);
    if (!r.understood || r.contradiction) {
      facts_ = before.facts, goal_ = before.goal, said_ = before.said, goal_said_ = before.goal_said;
      waypoints_ = before.waypoints;
      history_.resize(history);
      refresh_names();
      r.changed = false;
      r.text = "Sentence " + std::to_string(i + 1) + " of " + std::to_string(sentences.size()) + ": " + r.text +
               (r.contradiction ? "" : " Nothing of what you said changed.");
      return {r};
    }
    out.push_back(std::move(r));
  }
  // Undo takes the whole input back.
  if (history_.size() > history + 1) history_.resize(history + 1);
  return out;
}

std::string Dialogue::describe_change(const facts::Belief& from, const facts::Belief& to) {
  std::string out;
  auto list = [&](const std::vector<facts::SaidFact>& a, const std::vector<facts::SaidFact>& b, const char* before,
                  const char* after) {
    std::string s;
    for (const facts::SaidFact& f : a) {
      const bool kept = std::any_of(b.begin(), b.end(), [&](const facts::SaidFact& g) { return g.fact == f.fact; });
      if (!kept) s += (s.empty() ? "" : ", ") + f.fact.to_string();
    }
    if (!s.empty()) out += (out.empty() ? "" : "; ") + std::string(before) + s + after;
  };
  list(from.goal, to.goal, "the goal ", "");
  list(from.facts, to.facts, "", "");
  list(to.goal, from.goal, "the goal ", " is back");
  list(to.facts, from.facts, "", " is back");
  return out;
}

std::vector<Fact> Dialogue::completed_facts() const { return complete(facts_); }

std::shared_ptr<atomspace::AtomSpace> Dialogue::knowledge() const {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  for (const Fact& f : completed_facts()) fact_atom(*kb, f);
  return kb;
}

std::string Dialogue::to_atomese(bool completed) const {
  atomspace::AtomSpace kb;
  std::string s = ";; The operator's facts and goal, written by atomplan shell.\n";
  if (completed) {
    s += ";; With what follows under the closed world (clear, hand-free, the robot): `atomplan plan DOMAIN\n"
         ";; FILE` plans from it, and the shell's `load` takes back the facts the closed world does not give.\n";
  }
  for (const Fact& f : completed ? completed_facts() : facts_) s += atomese::write_atom(kb, fact_atom(kb, f)) + "\n";
  if (!goal_.empty()) {
    s += "(DefineLink\n  (DefinedPredicateNode " + quote("goal") + ")\n  (AndLink";
    for (const Fact& f : goal_) s += "\n    " + atomese::write_compact(kb, fact_atom(kb, f));
    s += "))\n";
  }
  return s;
}

std::string Dialogue::replace(std::vector<Fact> facts, std::vector<Fact> goal) {
  // What the closed world gives by itself (a file that `save` wrote holds it)
  // is not taken as told: it follows from the rest.
  {
    std::vector<Fact> told;
    for (const Fact& f : facts) {
      if (f.predicate != "clear" && f.predicate != "hand-free" && !(f == Fact{"is-a", {"robot", "robot"}})) {
        told.push_back(f);
      }
    }
    const std::vector<Fact> given = complete(told);
    std::erase_if(facts, [&](const Fact& f) { return !holds(told, f) && holds(given, f); });
  }
  std::vector<Fact> checked;
  std::vector<std::string> checked_said;
  for (const Fact& f : facts) {
    if (holds(checked, f)) continue;
    if (std::string why = conflict(f, checked, checked_said); !why.empty()) return why;
    checked.push_back(f);
    checked_said.push_back("loaded from a file");
  }
  facts = std::move(checked);
  remember();
  facts_ = std::move(facts);
  goal_ = std::move(goal);
  waypoints_.clear();
  said_.assign(facts_.size(), "loaded from a file");
  goal_said_.assign(goal_.size(), "loaded from a file");
  refresh_names();
  return {};
}

}  // namespace atomplan::language
