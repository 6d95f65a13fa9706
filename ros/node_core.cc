// The work of atomplan_node (node_core.h), in C++20.
#include "node_core.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "cli/commands.h"
#include "cli/shared_belief.h"
#include "facts/fact.h"
#include "language/dialogue.h"
#include "language/english.h"
#include "language/link_parser.h"
#include "planner/planner.h"
#include "planner/search_factory.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/lessons.h"
#include "persist/store.h"
#endif

namespace atomplan::rosnode {
namespace {

using facts::Fact;

std::vector<FactData> to_data(const std::vector<Fact>& facts) {
  std::vector<FactData> r;
  for (const Fact& f : facts) r.push_back({f.predicate, f.args});
  return r;
}

class CoreImpl final : public Core {
 public:
  CoreImpl(Config o, std::unique_ptr<language::LinkParser> parser)
      : o_(std::move(o)), parser_(std::move(parser)), interpreter_(*parser_), dialogue_(interpreter_) {
    kb_.url = o_.kb;
    kb_.agent = o_.agent;
  }

  Status start() {
    if (!kb_.url.empty()) {
      store_ = cli::open_kb(kb_);
      if (!store_) return Error{"cannot open the knowledge base " + kb_.url};
    }
    belief_.emplace(store_.get(), dialogue_);
    if (Status s = belief_->refresh(); !s) return s;
    names_ = domain_names();
    if (names_.empty()) return Error{"cannot read the domain " + o_.domain};
    dialogue_.set_domain_names(names_);
    return Ok{};
  }

  std::string belief() override {
    std::lock_guard lock(mutex_);
    return dialogue_.to_atomese();
  }

  std::vector<std::string> domain_names() {
    // The domain's names, which sentences may use besides the facts' own.
    atomspace::AtomSpace kb;
    atomese::Evaluator eval(kb, nullptr);
    std::vector<std::string> names;
    if (eval.load_file(o_.domain)) {
      for (atomspace::Handle h : kb.of_type(atomspace::types::kConceptNode)) names.emplace_back(kb.name(h));
    }
    return names;
  }

  TellData tell(const std::string& text) override {
    std::lock_guard lock(mutex_);
    struct {
      std::string text;
    } req{text};
    TellData res;
    std::vector<language::Dialogue::Reply> replies;
    Status s = belief_->change([&] { replies = dialogue_.tell_text(req.text); });
    res.understood = s.ok() && !replies.empty();
    if (!s) res.error = "the knowledge base refused it: " + s.error().message;
    if (replies.empty() && s) res.error = "no sentence in \"" + req.text + "\"";
    for (const auto& r : replies) {
      res.replies.push_back(r.text);
      if (!r.understood || r.contradiction) {
        res.understood = false;
        if (res.error.empty()) res.error = r.text;
      }
    }
    res.facts = to_data(dialogue_.facts());
    res.goal = to_data(dialogue_.goal());
    return res;
  }

  AskData ask(const std::string& question) override {
    std::lock_guard lock(mutex_);
    struct {
      std::string question;
    } req{question};
    AskData res;
    if (Status s = belief_->refresh(); !s) {
      res.error = s.error().message;
      return res;
    }
    language::Interpretation in = interpreter_.interpret(req.question, false);
    if (in.kind != language::SentenceKind::kQuestion || !in.question) {
      res.error = in.kind == language::SentenceKind::kUnknown
                      ? "I did not understand \"" + req.question + "\": " + in.error
                      : "\"" + req.question + "\" is not a question";
      return res;
    }
    res.understood = true;
    res.answer = language::answer(*in.question, dialogue_.knowledge());
    return res;
  }

  // The goal of a plan request: English, Atomese, or the stored one.
  Result<std::vector<Fact>> goal_of(const std::string& text) {
    std::string t = text;
    t.erase(0, t.find_first_not_of(" \t\n"));
    if (t.empty()) {
      if (dialogue_.goal().empty()) return Error{"no goal: tell one (\"Put SnapRing1 on the workbench.\") or give one"};
      return dialogue_.goal();
    }
    if (t[0] == '(') {
      // An (And ...) of facts, facts, or a goal's DefineLink.
      std::string wrapped = t.rfind("(DefineLink", 0) == 0 || t.rfind("(Define", 0) == 0
                                ? t
                                : "(DefineLink (DefinedPredicateNode \"goal\") " + t + ")";
      auto file = facts::read_fact_text(wrapped, "goal");
      if (!file) return file.error();
      if (file->goal.empty()) return Error{"the goal holds no fact"};
      return file->goal;
    }
    std::vector<Fact> goal;
    for (const auto& in : interpreter_.interpret_text(t, true)) {
      if (in.kind != language::SentenceKind::kGoal && in.kind != language::SentenceKind::kFact) {
        return Error{"I did not understand \"" + in.sentence + "\" as a goal" + (in.error.empty() ? "" : ": " + in.error)};
      }
      goal.insert(goal.end(), in.facts.begin(), in.facts.end());
    }
    if (goal.empty()) return Error{"no goal in \"" + text + "\""};
    return goal;
  }

  PlanData plan(const std::string& goal_text, const std::string& search, double seconds) override {
    std::lock_guard lock(mutex_);
    struct {
      std::string goal, search;
      double time_limit;
    } req{goal_text, search, seconds};
    PlanData res;
    const auto t0 = std::chrono::steady_clock::now();
    auto done = [&] {
      res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return res;
    };
    if (Status s = belief_->refresh(); !s) {
      res.status = "bad input";
      res.reasons.push_back(s.error().message);
      return done();
    }
    auto goal = goal_of(req.goal);
    if (!goal) {
      res.status = "bad input";
      res.reasons.push_back(goal.error().to_string());
      return done();
    }
    auto task = facts::fact_task(o_.domain, dialogue_.completed_facts(), goal.value());
    if (!task) {
      res.status = "bad input";
      res.reasons.push_back(task.error().to_string());
      return done();
    }
    planner::PlanRequest request;
    request.seconds = req.time_limit > 0 ? req.time_limit : 30;
    if (!req.search.empty()) {
      bool alias = false;
      for (const auto& a : planner::search_aliases()) alias = alias || a.name == req.search;
      (alias ? request.alias : request.search) = req.search;
    }
    planner::PlanResult r;
#ifdef ATOMPLAN_HAVE_PERSIST
    std::optional<persist::Lessons::Recalled> recalled;
    if (store_) {
      persist::Lessons lessons(*store_, kb_.agent_name());
      r = persist::plan_with_lessons(lessons, *task.value(), request, &recalled);
    } else {
      r = planner::plan(*task.value(), request);
    }
    res.from_memory = recalled.has_value();
#else
    r = planner::plan(*task.value(), request);
#endif
    res.solved = r.solved();
    res.status = planner::to_string(r.status);
    for (const planner::Reason& why : r.reasons) res.reasons.push_back(why.message);
    const planner::Task& tk = *task.value();
    for (const planner::Transition& t : r.plan) {
      const planner::Action& a = tk.actions[static_cast<std::size_t>(t.action)];
      StepData step;
      step.action = a.name;
      for (atomspace::Handle h : tk.step_args(a, t.values)) step.args.emplace_back(tk.kb->name(h));
      step.atomese = tk.step_text(a, t.values);
      res.steps.push_back(std::move(step));
    }
    return done();
  }

  StateData state() override {
    std::lock_guard lock(mutex_);
    (void)belief_->refresh();
    StateData res;
    res.atomese = dialogue_.to_atomese();
    res.facts = to_data(dialogue_.facts());
    res.goal = to_data(dialogue_.goal());
    return res;
  }

  SetStateData set_state(const std::string& atomese) override {
    std::lock_guard lock(mutex_);
    SetStateData res;
    auto file = facts::read_fact_text(atomese, "state");
    if (!file) {
      res.error = file.error().to_string();
      return res;
    }
    std::string why;
    Status s = belief_->change([&] { why = dialogue_.replace(file->facts, file->goal); });
    if (!why.empty()) {
      res.error = "the state contradicts itself: " + why;
    } else if (!s) {
      res.error = "the knowledge base refused it: " + s.error().message;
    } else {
      res.ok = true;
    }
    return res;
  }

 private:
  Config o_;
  cli::KbOptions kb_;
  std::unique_ptr<language::LinkParser> parser_;
  language::Interpreter interpreter_;
  language::Dialogue dialogue_;
  cli::StorePtr store_;
  std::optional<cli::SharedBelief> belief_;
  std::vector<std::string> names_;
  std::mutex mutex_;
};

}  // namespace

std::unique_ptr<Core> Core::create(const Config& config, std::string& error) {
  Config c = config;
  c.domain = cli::data_file(c.domain);
  auto parser = language::LinkParser::open();
  if (!parser) {
    error = parser.error().message;
    return nullptr;
  }
  auto core = std::make_unique<CoreImpl>(c, std::move(parser.value()));
  if (Status s = core->start(); !s) {
    error = s.error().message;
    return nullptr;
  }
  return core;
}

}  // namespace atomplan::rosnode

