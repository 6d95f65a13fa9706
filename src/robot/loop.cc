#include "robot/loop.h"

#include <algorithm>
#include <cctype>
#include <optional>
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

namespace {

// One run of the loop, phase by phase: look, ask about what the camera
// cannot see, then plan and execute until the goal holds, recovering from
// what the camera shows after a step that did not go as expected.
class LoopRun {
 public:
  LoopRun(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor, Human& op,
          language::Interpreter& interpreter, const std::function<Result<perception::Percept>()>& look,
          const std::function<world::World()>& truth, const LoopOptions& options)
      : scene_(scene), goal_(goal), executor_(executor), op_(op), look_(look), truth_(truth), options_(options),
        dialogue_(interpreter) {}

  LoopReport run() {
    r_.frames.push_back(frame());
    r_.frame_titles.push_back("the start");
    auto p = look_();
    if (!p) {
      r_.why = "the camera failed: " + p.error().message;
      return std::move(r_);
    }
    first_look_ = std::move(p.value());
    for (const std::string& line : first_look_.report()) say("camera", line);
    for (const std::string& n : options_.notes) say("robot", n);
    remember_what_was_told();
    ask_about_the_missing();
    if (cancelled()) return std::move(r_);
    perception::Belief belief =
        perception::complete_belief(first_look_, scene_, dialogue_.facts(), executor_.holding(), options_.insist);
    for (const std::string& n : belief.notes) say("robot", n);
    if (!belief.complete()) {
      r_.why = "I still do not know where these are: ";
      for (std::size_t i = 0; i < belief.unplaced.size(); ++i) r_.why += (i ? ", " : "") + belief.unplaced[i];
      return std::move(r_);
    }
    plan_and_act(belief.world);
    return std::move(r_);
  }

 private:
  void say(const std::string& who, const std::string& text) {
    r_.log.push_back(who + ": " + text);
    if (options_.on_log) options_.on_log(who, text);
  }

  bool cancelled() {
    if (stopped_) return true;
    if (!options_.cancelled || !options_.cancelled()) return false;
    stopped_ = true;
    r_.why = "cancelled";
    say("robot", "Cancelled: I stop here.");
    return true;
  }

  // The storyboard's frames: the true world, its surfaces as the camera shows them.
  world::World frame() {
    world::World w = truth_();
    perception::order_as_seen(w, scene_);
    return w;
  }

  void remember_what_was_told() {
    std::vector<std::string> names;
    for (const auto& [id, n] : scene_.tags) names.push_back(n);
    for (const Fact& k : scene_.kinds) names.push_back(k.args[0]);
    dialogue_.set_domain_names(names);
    if (options_.told.facts.empty()) return;
    if (std::string why = dialogue_.restore(options_.told); !why.empty()) {
      say("robot", "What I was told before contradicts itself (" + why + "); I ask again.");
    }
  }

  // An answer: what it does not change is said back, a fact the camera
  // contradicts is answered at once and dropped (unless the operator
  // insists), and the knowledge base keeps the rest.
  void hear(const std::string& answer, const perception::Percept& seen, std::vector<Fact>* hints) {
    const facts::Belief before = dialogue_.state();
    for (const auto& reply : dialogue_.tell_text(answer)) {
      if (!reply.changed) say("robot", reply.text);
      if (reply.interpretation.kind != language::SentenceKind::kFact) continue;
      for (const Fact& f : reply.interpretation.facts) {
        std::optional<std::string> otherwise = perception::seen_otherwise(seen, scene_, f);
        if (!otherwise || options_.insist) {
          if (hints != nullptr && f.predicate == "on") hints->push_back(f);
          continue;
        }
        say("robot", *otherwise + " I go by what I see.");
        facts::Belief now = dialogue_.state();
        std::erase_if(now.facts, [&](const facts::SaidFact& said) { return said.fact == f; });
        dialogue_.restore(now);
      }
    }
    if (options_.on_told && !(dialogue_.state() == before)) {
      if (Status s = options_.on_told(before, dialogue_.state()); !s) {
        say("robot", "I could not keep that in the knowledge base: " + s.error().message);
      }
    }
  }

  // Whether what is seen and what was said place `m`.
  bool settled(const std::string& m) {
    const perception::Belief b =
        perception::complete_belief(first_look_, scene_, dialogue_.facts(), executor_.holding(), options_.insist);
    return std::find(b.unplaced.begin(), b.unplaced.end(), m) == b.unplaced.end();
  }

  // The objects the camera cannot see, each asked about (again, once, when
  // the answer does not settle it) unless the operator said before where it is.
  void ask_about_the_missing() {
    for (const std::string& m : first_look_.missing) {
      const bool placed = std::any_of(dialogue_.facts().begin(), dialogue_.facts().end(), [&](const Fact& f) {
        return (f.predicate == "on" && f.args[0] == m) || (f.predicate == "in-hand" && f.args[0] == m);
      });
      if (placed) continue;
      for (int attempt = 0; attempt < 2; ++attempt) {
        if (cancelled()) return;  // no question after a cancel
        if (attempt > 0) say("robot", "That does not tell me where " + m + " is.");
        const std::string q = "Where is " + m + "?";
        say("robot", q);
        const std::string a = op_.answer(q);
        if (cancelled()) return;  // an answer a cancel cut short is no answer
        say("operator", a);
        if (dont_know(a)) {
          say("robot", "All right: I will work out where " + m +
                           " is from what I see and what you told me, and ask again if I cannot.");
          break;
        }
        hear(a, first_look_, nullptr);
        if (settled(m)) break;
      }
    }
  }

  // Plans from `world` and executes, replanning after each surprise, until
  // the goal holds or the run cannot go on (r_.why says why).
  void plan_and_act(world::World world) {
    while (true) {
      r_.belief = world.facts();
      if (goal_holds(world, goal_)) {
        r_.reached = true;
        say("robot", "The goal is reached.");
        return;
      }
      if (cancelled()) return;
      std::string note;
      auto plan = plan_steps(options_.domain, world.facts(), goal_, options_.planning, options_.planner, &note);
      if (!note.empty()) say("robot", note);
      if (!plan) {
        r_.why = "I cannot plan from what I believe: " + plan.error().message;
        return;
      }
      say("robot", "My plan has " + std::to_string(plan->size()) + " steps.");
      std::optional<bool> surprised = execute(plan.value(), world);
      if (!surprised) return;
      // A plan that ran as expected ends at the goal test above.
      if (*surprised && ++r_.replans > options_.max_replans) {
        r_.why = "I gave up after " + std::to_string(options_.max_replans) + " replans";
        return;
      }
    }
  }

  // Executes `plan` from `world` step by step, looking after each; true when
  // a step did not do what it should (`world` is then what the camera shows),
  // false when all did, nullopt when the run ends.
  std::optional<bool> execute(const std::vector<Command>& plan, world::World& world) {
    for (const Command& step : plan) {
      if (cancelled()) return std::nullopt;
      CommandResult res = executor_.execute(step);
      say("robot", step.to_string() + ": " + res.message);
      world::World expected = world;
      const bool applies = static_cast<bool>(expected.apply(step.action, step.args));
      auto seen = look_();
      if (!seen) {
        r_.why = "the camera failed: " + seen.error().message;
        return std::nullopt;
      }
      r_.frames.push_back(frame());
      r_.frame_titles.push_back(std::to_string(r_.frames.size() - 1) + ". " + step.to_string() +
                                (res.ok ? "" : " (failed)"));
      const bool as_expected =
          res.ok && applies && visible(expected) == visible(*seen) && expected.held == executor_.holding();
      if (options_.on_step) options_.on_step(step, res, as_expected);
      if (as_expected) {
        world = expected;
        r_.executed.push_back(step);
        continue;
      }
      say("robot", "What I see is not what I expected; I look again and plan anew.");
      if (res.ok) r_.executed.push_back(step);
      std::optional<world::World> now = recover(step, applies ? expected : world, *seen);
      if (!now) return std::nullopt;
      world = std::move(*now);
      return true;
    }
    return false;
  }

  // The world after a surprise: what was believed is now a hint, the camera
  // and the gripper decide, and the operator fills in what neither shows.
  std::optional<world::World> recover(const Command& step, const world::World& believed,
                                      const perception::Percept& seen) {
    std::vector<Fact> hints;
    for (const Fact& f : believed.facts()) {
      if (f.predicate == "on") hints.push_back(f);
    }
    perception::Belief nb = perception::complete_belief(seen, scene_, hints, executor_.holding());
    for (int round = 0; !nb.complete() && round < 2; ++round) {
      for (const std::string& n : nb.notes) say("robot", n);
      for (const std::string& u : nb.unplaced) {
        const std::string q =
            u.rfind("what is under ", 0) == 0 ? "What is under " + u.substr(14) + "?" : "Where is " + u + "?";
        if (cancelled()) return std::nullopt;
        say("robot", q);
        const std::string a = op_.answer(q);
        if (cancelled()) return std::nullopt;
        say("operator", a);
        hear(a, seen, &hints);
      }
      nb = perception::complete_belief(seen, scene_, hints, executor_.holding());
    }
    for (const std::string& n : nb.notes) say("robot", n);
    if (!nb.complete()) {
      r_.why = "after " + step.to_string() + " I no longer know where everything is";
      return std::nullopt;
    }
    return nb.world;
  }

  bool stopped_ = false;  // cancelled (said once)
  const perception::Scene& scene_;
  const std::vector<Fact>& goal_;
  Manipulator& executor_;
  Human& op_;
  const std::function<Result<perception::Percept>()>& look_;
  const std::function<world::World()>& truth_;
  const LoopOptions& options_;
  language::Dialogue dialogue_;
  perception::Percept first_look_;
  LoopReport r_;
};

}  // namespace

LoopReport run_loop(const perception::Scene& scene, const std::vector<Fact>& goal, Manipulator& executor,
                    Human& op, language::Interpreter& interpreter,
                    const std::function<Result<perception::Percept>()>& look,
                    const std::function<world::World()>& truth, const LoopOptions& options) {
  return LoopRun(scene, goal, executor, op, interpreter, look, truth, options).run();
}

}  // namespace atomplan::robot
