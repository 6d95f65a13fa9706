// The served robot's knowledge base, conversation and planner (CoreImpl).
#include "service/core_impl.h"

#include <algorithm>

#include "facts/ordered.h"
#include "planner/task/causal_links.h"

namespace atomplan::service {

std::vector<FactData> to_data(const std::vector<Fact>& facts) {
  std::vector<FactData> r;
  for (const Fact& f : facts) r.push_back({f.predicate, f.args});
  return r;
}

Status CoreImpl::start() {
  auto scene = perception::Scene::load(o_.scene);
  if (!scene) return scene.error();
  scene_ = std::move(scene.value());
#ifdef ATOMPLAN_HAVE_PERSIST
  if (!o_.kb.empty()) {
    auto store = persist::Store::open(o_.kb);
    if (!store) return Error{"cannot open the knowledge base " + o_.kb + ": " + store.error().message};
    store_ = std::move(store.value());
  }
  belief_.emplace(store_.get(), dialogue_);
#else
  if (!o_.kb.empty()) return Error{"a knowledge base needs the persistent knowledge base, which this build leaves out"};
  belief_.emplace(nullptr, dialogue_);
#endif
  if (Status s = belief_->refresh(); !s) return s;
  names_ = domain_names();
  if (names_.empty()) return Error{"cannot read the domain " + o_.domain};
  dialogue_.set_domain_names(names_);
  return Ok{};
}

void CoreImpl::set_camera(double fx, double fy, double cx, double cy) {
  std::lock_guard<std::mutex> lock(camera_mutex_);
  camera_ = {fx, fy, cx, cy};
}

std::vector<FactData> CoreImpl::perceive(const ImageData& img, std::vector<std::string>& report) {
  const perception::Scene scene = current_scene();
  perception::GrayImage g{img.width, img.height, std::vector<std::uint8_t>(img.pixels.begin(), img.pixels.end())};
  perception::Percept p = perception::perceive(perception::detect_tags(g, scene), scene);
  report = p.report();
  return to_data(p.facts());
}

std::vector<TagData> CoreImpl::tags(const ImageData& img) {
  const perception::Scene scene = current_scene();
  perception::GrayImage g{img.width, img.height, std::vector<std::uint8_t>(img.pixels.begin(), img.pixels.end())};
  std::vector<TagData> r;
  for (const perception::Detection& d : perception::detect_tags(g, scene)) {
    auto it = scene.tags.find(d.id);
    const double size = d.distance > 0 ? scene.tag_size * scene.fx / d.distance : 0;
    r.push_back({d.id, it == scene.tags.end() ? "" : it->second, d.x, d.y, size});
  }
  return r;
}

bool CoreImpl::side_view(int& width, int& height, std::vector<unsigned char>& rgb) {
  std::unique_lock<std::recursive_mutex> lock(mutex_, std::try_to_lock);
  if (!lock) return false;  // during a run: not now
  auto w = world::World::from_facts(dialogue_.completed_facts());
  if (!w) return false;
  perception::order_as_seen(w.value(), current_scene());  // surfaces as the camera shows them
  auto img = pictures::render_state(w.value(), "what the robot believes");
  if (!img) return false;
  width = img->width;
  height = img->height;
  rgb = std::move(img->rgb);
  return true;
}

std::vector<std::string> CoreImpl::domain_names() {
  // The domain's names, which sentences may use besides the facts' own.
  atomspace::AtomSpace kb;
  atomese::Evaluator eval(kb, nullptr);
  std::vector<std::string> names;
  if (eval.load_file(o_.domain)) {
    for (atomspace::Handle h : kb.of_type(atomspace::types::kConceptNode)) names.emplace_back(kb.name(h));
  }
  return names;
}

TellData CoreImpl::tell(const std::string& text) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  struct {
    std::string text;
  } req{text};
  TellData res;
  explained_.facts = dialogue_.facts();
  if (auto why = language::explain(req.text, explained_)) {
    res.understood = true;
    res.replies.push_back(*why);
    res.facts = to_data(dialogue_.facts());
    res.goal = to_data(dialogue_.goal());
    return res;
  }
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
      explained_.last_refusal = r.contradiction ? r.reason : r.interpretation.error;
    }
  }
  res.facts = to_data(dialogue_.facts());
  res.goal = to_data(dialogue_.goal());
  return res;
}

TellData CoreImpl::set_goal(const std::string& text) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  TellData res;
  std::vector<Fact> goal;
  for (const auto& in : interpreter_.interpret_text(text, true)) {
    if (in.kind != language::SentenceKind::kGoal) {
      res.error = "I did not understand \"" + in.sentence + "\" as a goal" + (in.error.empty() ? "" : ": " + in.error);
      break;
    }
    goal.insert(goal.end(), in.facts.begin(), in.facts.end());
  }
  if (res.error.empty() && goal.empty()) res.error = "no goal in \"" + text + "\"";
  if (res.error.empty()) {
    std::string why;
    Status s = belief_->change([&] {
      facts::Belief b = dialogue_.state();
      b.goal.clear();
      for (const Fact& f : goal) b.goal.push_back({f, text});
      why = dialogue_.restore(b, true);
    });
    if (!why.empty()) res.error = "that goal contradicts itself: " + why;
    else if (!s) res.error = "the knowledge base refused it: " + s.error().message;
    else res.understood = true;
  }
  res.replies.push_back(res.understood ? "The goal is now: " + [&] {
    std::string g;
    for (const Fact& f : dialogue_.goal()) g += (g.empty() ? "" : ", ") + f.to_string();
    return g;
  }() + "." : res.error);
  res.facts = to_data(dialogue_.facts());
  res.goal = to_data(dialogue_.goal());
  return res;
}

bool CoreImpl::undo(std::string& why) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return belief_->undo(why);
}

void CoreImpl::reset() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  (void)belief_->change([&] { dialogue_.restore(facts::Belief{}, true); });
}

AskData CoreImpl::ask(const std::string& question) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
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

Result<std::vector<std::vector<Fact>>> CoreImpl::goal_of(const std::string& text) {
  std::string t = text;
  t.erase(0, t.find_first_not_of(" \t\n"));
  if (t.empty()) {
    if (dialogue_.goal().empty()) return Error{"no goal: tell one (\"Put SnapRing1 on the workbench.\") or give one"};
    return dialogue_.goal_steps();
  }
  if (t[0] == '(') {
    // An (And ...) of facts, facts, or a goal's DefineLink.
    std::string wrapped = t.rfind("(DefineLink", 0) == 0 || t.rfind("(Define", 0) == 0
                              ? t
                              : "(DefineLink (DefinedPredicateNode \"goal\") " + t + ")";
    auto file = facts::read_fact_text(wrapped, "goal");
    if (!file) return file.error();
    if (file->goal.empty()) return Error{"the goal holds no fact"};
    return std::vector<std::vector<Fact>>{file->goal};
  }
  const std::vector<language::Interpretation> said = interpreter_.interpret_text(t, true);
  for (const auto& in : said) {
    if (in.kind != language::SentenceKind::kGoal && in.kind != language::SentenceKind::kFact) {
      return Error{"I did not understand \"" + in.sentence + "\" as a goal" + (in.error.empty() ? "" : ": " + in.error)};
    }
  }
  std::string why;
  std::vector<std::vector<Fact>> goals = language::Dialogue::ordered_goal(said, why);
  if (!why.empty()) return Error{"that goal contradicts itself: " + why};
  if (goals.empty()) return Error{"no goal in \"" + text + "\""};
  return goals;
}

PlanData CoreImpl::plan(const std::string& goal_text, const std::string& search, double seconds) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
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
  // The console's rule for every front end: 0 is the default (30 s), at most
  // kMaxPlanSeconds; NaN, a negative or a larger number is a bad request.
  if (!(req.time_limit >= 0 && req.time_limit <= kMaxPlanSeconds)) {
    res.status = "bad request";
    res.reason_kinds.push_back("bad-request");
    res.reasons.push_back("the time limit must be from 0 (the default, 30 s) to " +
                          std::to_string(static_cast<int>(kMaxPlanSeconds)) + " seconds");
    return done();
  }
  if (Status s = belief_->refresh(); !s) {
    res.status = "bad input";
    res.reason_kinds.push_back("bad-input");
    res.reasons.push_back(s.error().message);
    return done();
  }
  auto goal = goal_of(req.goal);
  if (!goal) {
    res.status = "bad input";
    res.reason_kinds.push_back("bad-input");
    res.reasons.push_back(goal.error().to_string());
    return done();
  }
  planner::PlanRequest request;
  request.seconds = req.time_limit > 0 ? req.time_limit : 30;
  if (!req.search.empty()) (planner::is_alias(req.search) ? request.alias : request.search) = req.search;
  // An ordered goal: its steps in turn, each from where the one before ends.
  auto plan_one = [&](const planner::Task& task) {
#ifdef ATOMPLAN_HAVE_PERSIST
    if (store_) {
      std::optional<persist::Lessons::Recalled> recalled;
      persist::Lessons lessons(*store_, persist::agent_name(o_.agent));
      planner::PlanResult r = persist::plan_with_lessons(lessons, task, request, &recalled);
      res.from_memory = res.from_memory || recalled.has_value();
      return r;
    }
#endif
    return planner::plan(task, request);
  };
  auto parts = facts::plan_in_order(o_.domain, dialogue_.completed_facts(), goal.value(), plan_one);
  if (!parts) {
    res.status = "bad input";
    res.reason_kinds.push_back("bad-input");
    res.reasons.push_back(parts.error().to_string());
    return done();
  }
  const planner::PlanResult& last = parts->back().result;
  res.solved = last.solved();
  explained_.planned = true;
  explained_.plan.clear();
  explained_.goal.clear();
  for (const std::vector<Fact>& g : goal.value()) {
    for (const Fact& f : g) {
      if (std::find(explained_.goal.begin(), explained_.goal.end(), f) == explained_.goal.end()) explained_.goal.push_back(f);
    }
  }
  res.status = planner::to_string(last.status);
  for (const planner::Reason& why : last.reasons) {
    res.reason_kinds.push_back(planner::to_string(why.kind));
    res.reasons.push_back(why.message);
  }
  if (!res.solved) {
    std::string why;
    for (const std::string& r : res.reasons) why += (why.empty() ? "" : "; ") + r;
    explained_.last_refusal = why.empty() ? "no plan was found" : why;
  }
  if (!res.solved && goal->size() > 1) {
    // No step of an ordered goal is given unless all of it is planned.
    std::string list;
    for (const Fact& f : parts->back().goal) list += (list.empty() ? "" : ", ") + f.to_string();
    res.reasons.insert(res.reasons.begin(), "part " + std::to_string(parts->size()) + " of " +
                                                std::to_string(goal->size()) + " of the goal (" + list + ") has no plan");
    res.reason_kinds.insert(res.reason_kinds.begin(), res.reason_kinds.empty() ? "unsolvable" : res.reason_kinds.front());
    return done();
  }
  for (const facts::StepPlan& part : parts.value()) {
    const planner::Task& tk = *part.task;
    const auto fixed = facts::fixed_objects_in(*tk.kb);
    const std::vector<std::string> why =
        res.solved ? planner::why_steps(tk, part.result.plan, res.steps.size() + 1) : std::vector<std::string>{};
    for (std::size_t i = 0; i < part.result.plan.size(); ++i) {
      const planner::Transition& t = part.result.plan[i];
      const planner::Action& a = tk.actions[static_cast<std::size_t>(t.action)];
      StepData step;
      step.action = a.name;
      for (atomspace::Handle h : tk.step_args(a, t.values)) step.args.emplace_back(tk.kb->name(h));
      step.atomese = tk.step_text(a, t.values);
      step.english = facts::step_sentence(step.action, step.args, fixed);
      if (res.solved) explained_.plan.push_back({step.action, step.args, why[i]});
      res.steps.push_back(std::move(step));
    }
  }
  return done();
}

StateData CoreImpl::state() {
  // During a run (which holds the lock) the last state read is the answer:
  // readers do not wait for the run.
  std::unique_lock<std::recursive_mutex> lock(mutex_, std::try_to_lock);
  std::lock_guard<std::mutex> snap(snapshot_mutex_);
  if (!lock) return snapshot_;
  (void)belief_->refresh();
  snapshot_.atomese = dialogue_.to_atomese();
  snapshot_.facts = to_data(dialogue_.facts());
  snapshot_.goal = to_data(dialogue_.goal());
  return snapshot_;
}

SetStateData CoreImpl::set_state(const std::string& atomese) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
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

perception::Scene CoreImpl::current_scene() {
  std::lock_guard<std::mutex> lock(camera_mutex_);
  perception::Scene s = scene_;
  if (camera_) {
    s.fx = camera_->fx;
    s.fy = camera_->fy;
    s.cx = camera_->cx;
    s.cy = camera_->cy;
  }
  return s;
}

std::unique_ptr<Core> Core::create(const Config& config, std::string& error) {
  Config c = config;
  c.domain = data_file(c.domain);
  c.scene = data_file(c.scene);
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

std::vector<RegistryEntry> searches() {
  std::vector<RegistryEntry> r;
  for (const planner::SearchInfo& s : planner::list_searches()) r.push_back({s.name, s.syntax, s.description});
  return r;
}

std::vector<RegistryEntry> heuristics() {
  std::vector<RegistryEntry> r;
  for (const planner::HeuristicInfo& h : planner::list_heuristics()) r.push_back({h.name, h.name + "()", h.description});
  return r;
}

std::vector<RegistryEntry> aliases() {
  std::vector<RegistryEntry> r;
  for (const planner::AliasInfo& a : planner::list_aliases()) r.push_back({a.name, a.search, a.purpose});
  return r;
}

}  // namespace atomplan::service
