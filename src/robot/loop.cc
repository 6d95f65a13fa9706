#include "robot/loop.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <tuple>

#include "planner/task/task.h"

namespace atomplan::robot {
namespace {


bool mentions(const std::string& sentence, const std::string& name) {
  for (std::size_t at = sentence.find(name); at != std::string::npos; at = sentence.find(name, at + 1)) {
    const std::size_t end = at + name.size();
    const bool left = at == 0 || !std::isalnum(static_cast<unsigned char>(sentence[at - 1]));
    const bool right = end == sentence.size() || !std::isalnum(static_cast<unsigned char>(sentence[end]));
    if (left && right) return true;
  }
  return false;
}

// What the camera would see of a world: (top, surface, level) per stack.
std::set<std::tuple<std::string, std::string, int>> visible(const world::World& w) {
  std::set<std::tuple<std::string, std::string, int>> v;
  for (const auto& [surface, stacks] : w.piles) {
    for (const auto& st : stacks) {
      if (!st.empty()) v.emplace(st.back(), surface, static_cast<int>(st.size()) - 1);
    }
  }
  return v;
}

std::set<std::tuple<std::string, std::string, int>> visible(const perception::Percept& p) {
  std::set<std::tuple<std::string, std::string, int>> v;
  for (const auto& s : p.seen) v.emplace(s.object, s.surface, s.level);
  return v;
}

bool goal_holds(const world::World& w, const std::vector<Fact>& goal) {
  std::vector<Fact> facts = w.facts();
  return std::all_of(goal.begin(), goal.end(),
                     [&](const Fact& g) { return std::find(facts.begin(), facts.end(), g) != facts.end(); });
}

}  // namespace

std::string ScriptedHuman::answer(const std::string& question) {
  used_.resize(sentences_.size(), false);
  // The object asked about: the question's last capitalised word.
  std::string name;
  for (std::size_t i = 0; i < question.size();) {
    std::size_t j = i;
    while (j < question.size() && std::isalnum(static_cast<unsigned char>(question[j]))) ++j;
    if (j > i && std::isupper(static_cast<unsigned char>(question[i])) && i > 0) name = question.substr(i, j - i);
    i = j + 1;
  }
  for (std::size_t i = 0; i < sentences_.size(); ++i) {
    if (!used_[i] && !name.empty() && mentions(sentences_[i], name)) {
      used_[i] = true;
      return sentences_[i];
    }
  }
  return "I do not know.";
}

namespace {
// "I don't know.", "I do not know", "no idea", "dunno": the operator cannot say.
bool dont_know(const std::string& answer) {
  std::string a;
  for (char c : answer) a += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* p : {"i don't know", "i do not know", "i dont know", "don't know", "no idea", "dunno", "not sure"}) {
    if (a.find(p) != std::string::npos) return true;
  }
  return false;
}
}  // namespace

Result<std::vector<Command>> plan_steps(const std::string& domain, const std::vector<Fact>& facts,
                                     const std::vector<Fact>& goal, const planner::PlanRequest& request,
                                     const Planner& planner, std::string* note) {
  std::vector<Fact> all = facts;
  all.push_back(Fact{"is-a", {"robot", "robot"}});
  auto task = language::fact_task(domain, all, goal);
  if (!task) return task.error();
  std::string said;
  const planner::PlanResult r = planner ? planner(*task.value(), request, said) : planner::plan(*task.value(), request);
  if (note != nullptr) *note = said;
  if (!r.solved()) {
    std::string why = "no plan: " + planner::to_string(r.status);
    for (const planner::Reason& reason : r.reasons) why += "; " + reason.message;
    return Error{why};
  }
  std::vector<Command> steps;
  for (const planner::Transition& t : r.plan) {
    const planner::Action& a = task.value()->actions[static_cast<std::size_t>(t.action)];
    Command s{a.name, {}};
    for (atomspace::Handle h : task.value()->step_args(a, t.values)) s.args.emplace_back(task.value()->kb->name(h));
    steps.push_back(std::move(s));
  }
  return steps;
}

LoopReport run_loop(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor,
                    Human& op, language::Interpreter& interpreter,
                    const std::function<Result<perception::Percept>()>& look,
                    const std::function<world::World()>& truth, const LoopOptions& options) {
  LoopReport r;
  auto say = [&](const std::string& who, const std::string& text) {
    r.log.push_back(who + ": " + text);
    if (options.on_log) options.on_log(who, text);
  };
  auto cancelled = [&] {
    if (!options.cancelled || !options.cancelled()) return false;
    r.why = "cancelled";
    say("robot", "Cancelled: I stop here.");
    return true;
  };
  // The storyboard's frames: the true world, its surfaces as the camera shows them.
  auto frame = [&] {
    world::World w = truth();
    perception::order_as_seen(w, scene);
    return w;
  };
  r.frames.push_back(frame());
  r.frame_titles.push_back("the start");
  auto p = look();
  if (!p) {
    r.why = "the camera failed: " + p.error().message;
    return r;
  }
  for (const std::string& line : p->report()) say("camera", line);
  for (const std::string& n : options.notes) say("robot", n);
  // Ask about what the camera cannot see.
  language::Dialogue dialogue(interpreter);
  std::vector<std::string> names;
  for (const auto& [id, n] : scene.tags) names.push_back(n);
  for (const Fact& k : scene.kinds) names.push_back(k.args[0]);
  dialogue.set_domain_names(names);
  if (!options.told.facts.empty()) {
    if (std::string why = dialogue.restore(options.told); !why.empty()) {
      say("robot", "What I was told before contradicts itself (" + why + "); I ask again.");
    }
  }
  // An answer: what it does not change is said back, a fact the camera
  // contradicts is answered at once and dropped (unless the operator
  // insists), and the knowledge base keeps the rest.
  auto hear = [&](const std::string& answer, const perception::Percept& seen, std::vector<Fact>* hints) {
    const facts::Belief before = dialogue.state();
    for (const auto& reply : dialogue.tell_text(answer)) {
      if (!reply.changed) say("robot", reply.text);
      if (reply.interpretation.kind != language::SentenceKind::kFact) continue;
      for (const Fact& f : reply.interpretation.facts) {
        std::optional<std::string> otherwise = perception::seen_otherwise(seen, scene, f);
        if (!otherwise || options.insist) {
          if (hints != nullptr && f.predicate == "on") hints->push_back(f);
          continue;
        }
        say("robot", *otherwise + " I go by what I see.");
        facts::Belief now = dialogue.state();
        std::erase_if(now.facts, [&](const facts::SaidFact& said) { return said.fact == f; });
        dialogue.restore(now);
      }
    }
    if (options.on_told && !(dialogue.state() == before)) {
      if (Status s = options.on_told(before, dialogue.state()); !s) {
        say("robot", "I could not keep that in the knowledge base: " + s.error().message);
      }
    }
  };
  // Whether what is seen and what was said place `m`.
  auto settled = [&](const std::string& m) {
    const perception::Belief b =
        perception::complete_belief(*p, scene, dialogue.facts(), executor.holding(), options.insist);
    return std::find(b.unplaced.begin(), b.unplaced.end(), m) == b.unplaced.end();
  };
  for (const std::string& m : p->missing) {
    // Not asked when the operator said before where it is.
    const bool placed = std::any_of(dialogue.facts().begin(), dialogue.facts().end(), [&](const Fact& f) {
      return (f.predicate == "on" && f.args[0] == m) || (f.predicate == "in-hand" && f.args[0] == m);
    });
    if (placed) continue;
    // Asked again, once, when the answer does not settle it.
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (attempt > 0) say("robot", "That does not tell me where " + m + " is.");
      const std::string q = "Where is " + m + "?";
      say("robot", q);
      const std::string a = op.answer(q);
      say("operator", a);
      if (dont_know(a)) {
        say("robot", "All right: I will work out where " + m +
                         " is from what I see and what you told me, and ask again if I cannot.");
        break;
      }
      hear(a, *p, nullptr);
      if (settled(m)) break;
    }
  }
  perception::Belief belief = perception::complete_belief(*p, scene, dialogue.facts(), executor.holding(), options.insist);
  for (const std::string& n : belief.notes) say("robot", n);
  if (!belief.complete()) {
    r.why = "I still do not know where these are: ";
    for (std::size_t i = 0; i < belief.unplaced.size(); ++i) r.why += (i ? ", " : "") + belief.unplaced[i];
    return r;
  }
  world::World world = belief.world;
  while (true) {
    r.belief = world.facts();
    if (goal_holds(world, goal)) {
      r.reached = true;
      say("robot", "The goal is reached.");
      return r;
    }
    if (cancelled()) return r;
    std::string note;
    auto plan = plan_steps(options.domain, world.facts(), goal, options.planning, options.planner, &note);
    if (!note.empty()) say("robot", note);
    if (!plan) {
      r.why = "I cannot plan from what I believe: " + plan.error().message;
      return r;
    }
    say("robot", "My plan has " + std::to_string(plan->size()) + " steps.");
    bool replan = false;
    for (const Command& step : plan.value()) {
      if (cancelled()) return r;
      CommandResult res = executor.execute(step);
      say("robot", step.to_string() + ": " + res.message);
      world::World expected = world;
      const bool applies = static_cast<bool>(expected.apply(step.action, step.args));
      auto seen = look();
      if (!seen) {
        r.why = "the camera failed: " + seen.error().message;
        return r;
      }
      r.frames.push_back(frame());
      r.frame_titles.push_back(std::to_string(r.frames.size() - 1) + ". " + step.to_string() + (res.ok ? "" : " (failed)"));
      const bool as_expected = res.ok && applies && visible(expected) == visible(*seen) && expected.held == executor.holding();
      if (options.on_step) options.on_step(step, res, as_expected);
      if (as_expected) {
        world = expected;
        r.executed.push_back(step);
        continue;
      }
      say("robot", "What I see is not what I expected; I look again and plan anew.");
      if (res.ok) r.executed.push_back(step);
      // What I believed is now a hint; the camera and the gripper decide.
      std::vector<Fact> hints;
      for (const Fact& f : (applies ? expected : world).facts()) {
        if (f.predicate == "on") hints.push_back(f);
      }
      perception::Belief nb = perception::complete_belief(*seen, scene, hints, executor.holding());
      for (int round = 0; !nb.complete() && round < 2; ++round) {
        for (const std::string& n : nb.notes) say("robot", n);
        for (const std::string& u : nb.unplaced) {
          const std::string q = u.rfind("what is under ", 0) == 0 ? "What is under " + u.substr(14) + "?" : "Where is " + u + "?";
          say("robot", q);
          const std::string a = op.answer(q);
          say("operator", a);
          hear(a, *seen, &hints);
        }
        nb = perception::complete_belief(*seen, scene, hints, executor.holding());
      }
      for (const std::string& n : nb.notes) say("robot", n);
      if (!nb.complete()) {
        r.why = "after " + step.to_string() + " I no longer know where everything is";
        return r;
      }
      world = nb.world;
      replan = true;
      break;
    }
    // A plan that ran as expected ends at the goal test above.
    if (replan && ++r.replans > options.max_replans) {
      r.why = "I gave up after " + std::to_string(options.max_replans) + " replans";
      return r;
    }
  }
}

}  // namespace atomplan::robot
