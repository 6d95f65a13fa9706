// --kb and --agent, and `atomplan lessons`: the persistent knowledge base on
// the command line.
#include <ctime>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#ifdef ATOMPLAN_HAVE_PERSIST
#include "persist/lessons.h"
#include "persist/store.h"
#endif

namespace atomplan::cli {

std::string KbOptions::agent_name() const {
#ifdef ATOMPLAN_HAVE_PERSIST
  return persist::agent_name(agent);
#else
  return agent.empty() ? "atomplan" : agent;
#endif
}

#ifdef ATOMPLAN_HAVE_PERSIST
void StoreDeleter::operator()(persist::Store* s) const { delete s; }

StorePtr open_kb(const KbOptions& o) {
  auto s = persist::Store::open(o.url);
  if (!s) {
    std::cerr << "atomplan: " << s.error().message << "\n";
    return nullptr;
  }
  return StorePtr(s.value().release());
}
#else
void StoreDeleter::operator()(persist::Store*) const {}

StorePtr open_kb(const KbOptions&) {
  std::cerr << "atomplan: --kb needs the persistent knowledge base, which this build leaves out (built with "
               "ATOMPLAN_WITH_PERSIST=ON?)\n";
  return nullptr;
}
#endif

#ifdef ATOMPLAN_HAVE_PERSIST
namespace {
std::string age(double seconds) {
  if (seconds < 120) return std::to_string(static_cast<long long>(seconds)) + " s ago";
  if (seconds < 7200) return std::to_string(static_cast<long long>(seconds / 60)) + " min ago";
  if (seconds < 172800) return std::to_string(static_cast<long long>(seconds / 3600)) + " h ago";
  return std::to_string(static_cast<long long>(seconds / 86400)) + " days ago";
}
}  // namespace
#endif

int run_lessons(const LessonsOptions& o) {
  auto store = open_kb(o.kb);
  if (!store) return kExitBadInput;
#ifdef ATOMPLAN_HAVE_PERSIST
  persist::Lessons lessons(*store, o.kb.agent_name());
  auto plans = lessons.plans();
  auto outcomes = lessons.outcomes();
  auto trouble = lessons.troublesome();
  for (const Error* e : {plans ? nullptr : &plans.error(), outcomes ? nullptr : &outcomes.error(),
                         trouble ? nullptr : &trouble.error()}) {
    if (e != nullptr) {
      std::cerr << "atomplan: " << e->message << "\n";
      return kExitBadInput;
    }
  }
  const double now = static_cast<double>(std::time(nullptr));
  if (o.json) {
    nlohmann::json jp = nlohmann::json::array(), jo = nlohmann::json::array();
    for (const persist::PlanLesson& p : plans.value()) {
      jp.push_back({{"task", p.task_key}, {"domain", p.domain}, {"goal", p.summary}, {"plan", p.steps},
                    {"learnt_at", p.learnt_at}, {"learnt_by", p.learnt_by}, {"uses", p.uses},
                    {"promise", p.promise}});
    }
    for (const persist::OutcomeCount& c : outcomes.value()) {
      jo.push_back({{"action", c.action}, {"object", c.object}, {"done", c.done}, {"failed_grasp", c.grasp_failed},
                    {"dropped", c.dropped}, {"failed", c.failed}});
    }
    std::cout << nlohmann::json{{"plans", jp}, {"outcomes", jo}, {"troublesome", trouble.value()}}.dump() << "\n";
    return kExitOk;
  }
  std::cout << plans->size() << " task" << (plans->size() == 1 ? "" : "s") << " solved:\n";
  for (const persist::PlanLesson& p : plans.value()) {
    std::cout << "- " << p.summary << " (task " << p.task_key.substr(0, 12) << ", learnt " << age(now - p.learnt_at)
              << " by " << p.learnt_by << ", reused " << p.uses << " times): " << p.steps.size() << " steps"
              << (p.promise == "none" ? "" : " (" + p.promise + ")") << "\n";
    for (const std::string& s : p.steps) std::cout << "    " << s << "\n";
  }
  std::cout << "Outcomes of executed steps:\n";
  if (outcomes->empty()) std::cout << "  none yet\n";
  for (const persist::OutcomeCount& c : outcomes.value()) {
    std::cout << "- " << c.action << " " << c.object << ": " << c.done << " done, " << c.grasp_failed
              << " failed grasps, " << c.dropped << " dropped, " << c.failed << " failed\n";
  }
  for (const std::string& t : trouble.value()) std::cout << "Troublesome: " << t << "\n";
#endif
  return kExitOk;
}

}  // namespace atomplan::cli
