#include "persist/lessons.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

#include <absl/container/flat_hash_map.h>
#include <nlohmann/json.hpp>

#include "atomese/writer.h"
#include "facts/fact.h"
#include "planner/search/registry.h"
#include "planner/task/validate.h"

namespace atomplan::persist {

using atomspace::Handle;
using planner::Task;
namespace types = atomspace::types;

namespace {

// FNV-1a, 64 bits, from a given basis: stable across processes and
// machines (unlike absl::Hash, which is seeded per process).
std::uint64_t fnv(std::string_view s, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The task's atoms as text, with each object written as `label(object)`; an
// unordered link's members sorted, so that the text does not depend on the
// objects' names through their order.
template <typename Label>
std::string render(const atomspace::AtomView& kb, Handle h, const Label& label) {
  if (kb.is_node(h)) {
    if (std::string l = label(h); !l.empty()) return l;
    return "(" + atomspace::type_name(kb.type(h)) + " " + atomese::quote_string(kb.name(h)) + ")";
  }
  std::vector<std::string> parts;
  std::vector<Handle> out(kb.outgoing(h).begin(), kb.outgoing(h).end());
  for (Handle o : out) parts.push_back(render(kb, o, label));
  if (atomspace::TypeRegistry::instance().is_unordered(kb.type(h))) std::sort(parts.begin(), parts.end());
  std::string s = "(" + atomspace::type_name(kb.type(h));
  for (const std::string& p : parts) s += " " + p;
  return s + ")";
}

void collect_nodes(const atomspace::AtomView& kb, Handle h, std::vector<Handle>& out) {
  if (kb.is_node(h)) {
    out.push_back(h);
    return;
  }
  for (Handle o : kb.outgoing(h)) collect_nodes(kb, o, out);
}

struct Form {
  TaskForm form;
  std::vector<Handle> objects;  // canonical order
  absl::flat_hash_map<Handle, std::size_t> index;
};

// A fact of the task's form: static, initial or of the goal, with the
// objects it holds (indices into the object list).
struct Item {
  Handle atom;
  char kind;  // s static, i initial, g goal
  std::vector<std::size_t> objects;
};

// The domain: every action as written, sorted; `in_actions` gets the nodes
// the actions name (constants, not objects).
std::string domain_text(const Task& task, std::vector<Handle>& in_actions) {
  const atomspace::AtomSpace& kb = *task.kb;
  std::vector<std::string> actions;
  for (const planner::Action& a : task.actions) {
    actions.push_back(a.name + " " + atomese::write_compact(kb, a.query));
    collect_nodes(kb, a.query, in_actions);
  }
  std::sort(actions.begin(), actions.end());
  std::sort(in_actions.begin(), in_actions.end());
  std::string domain;
  for (const std::string& a : actions) domain += a + "\n";
  return domain;
}

// The facts (static, initial, the goal's parts), each with its objects: the
// ConceptNodes the actions do not name, numbered in `objects`.
std::vector<Item> items_of(const Task& task, const std::vector<Handle>& in_actions, std::vector<Handle>& objects,
                           absl::flat_hash_map<Handle, std::size_t>& at) {
  const atomspace::AtomSpace& kb = *task.kb;
  std::vector<Item> items;
  for (Handle h : task.static_facts) items.push_back({h, 's', {}});
  for (Handle h : task.initial) items.push_back({h, 'i', {}});
  if (task.goal_atom) {
    if (kb.type(task.goal_atom) == types::kAndLink) {
      for (Handle h : kb.outgoing(task.goal_atom)) items.push_back({h, 'g', {}});
    } else {
      items.push_back({task.goal_atom, 'g', {}});
    }
  }
  auto constant = [&](Handle h) { return std::binary_search(in_actions.begin(), in_actions.end(), h); };
  for (Item& it : items) {
    std::vector<Handle> nodes;
    collect_nodes(kb, it.atom, nodes);
    for (Handle n : nodes) {
      if (kb.type(n) != types::kConceptNode || constant(n)) continue;
      auto [pos, fresh] = at.emplace(n, objects.size());
      if (fresh) objects.push_back(n);
      if (std::find(it.objects.begin(), it.objects.end(), pos->second) == it.objects.end()) {
        it.objects.push_back(pos->second);
      }
    }
  }
  return items;
}

// Colour refinement: an object's colour is its old colour and the facts it
// is in, each written with the object as @ and the others by colour, until
// the colours stop splitting (at most 8 rounds).
std::vector<std::uint64_t> colours(const atomspace::AtomSpace& kb, const std::vector<Item>& items,
                                   std::size_t n_objects, const absl::flat_hash_map<Handle, std::size_t>& at) {
  std::vector<std::uint64_t> colour(n_objects, 0);
  std::vector<std::vector<std::size_t>> facts_of(n_objects);
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (std::size_t o : items[i].objects) facts_of[o].push_back(i);
  }
  auto distinct = [](std::vector<std::uint64_t> c) {
    std::sort(c.begin(), c.end());
    return static_cast<std::size_t>(std::unique(c.begin(), c.end()) - c.begin());
  };
  std::size_t classes = distinct(colour);
  for (int round = 0; round < 8 && classes < n_objects; ++round) {
    std::vector<std::uint64_t> next(n_objects);
    for (std::size_t o = 0; o < n_objects; ++o) {
      std::vector<std::string> sig;
      for (std::size_t i : facts_of[o]) {
        sig.push_back(items[i].kind + render(kb, items[i].atom, [&](Handle h) -> std::string {
                        auto it = at.find(h);
                        if (it == at.end()) return "";
                        return it->second == o ? "@" : "#" + hex(colour[it->second]);
                      }));
      }
      std::sort(sig.begin(), sig.end());
      std::uint64_t h = fnv(hex(colour[o]));
      for (const std::string& s : sig) h = fnv(s, h ^ 0x9e3779b97f4a7c15ULL);
      next[o] = h;
    }
    std::size_t now = distinct(next);
    colour = std::move(next);
    if (now == classes) break;
    classes = now;
  }
  return colour;
}

// The goal as the operator would say it.
std::string goal_summary(const atomspace::AtomSpace& kb, const std::vector<Item>& items) {
  std::string summary;
  for (const Item& it : items) {
    if (it.kind != 'g') continue;
    auto fact = facts::atom_fact(kb, it.atom);
    summary += (summary.empty() ? "" : ", ") + (fact ? fact->to_string() : atomese::write_compact(kb, it.atom));
  }
  return summary;
}

Form make_form(const Task& task) {
  const atomspace::AtomSpace& kb = *task.kb;
  Form f;
  std::vector<Handle> in_actions;
  const std::string domain = domain_text(task, in_actions);
  f.form.domain = hex(fnv(domain));
  std::vector<Handle> objects;
  absl::flat_hash_map<Handle, std::size_t> at;
  const std::vector<Item> items = items_of(task, in_actions, objects, at);
  const std::vector<std::uint64_t> colour = colours(kb, items, objects.size(), at);
  // The objects in canonical order: by colour, then by name.
  std::vector<std::size_t> order(objects.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (colour[a] != colour[b]) return colour[a] < colour[b];
    return kb.name(objects[a]) < kb.name(objects[b]);
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    f.objects.push_back(objects[order[k]]);
    f.index.emplace(objects[order[k]], k);
    f.form.objects.emplace_back(kb.name(objects[order[k]]));
  }
  auto canonical = [&](Handle h) -> std::string {
    auto it = f.index.find(h);
    return it == f.index.end() ? "" : "#" + std::to_string(it->second);
  };
  std::vector<std::string> lines;
  for (const Item& it : items) lines.push_back(it.kind + render(kb, it.atom, canonical));
  std::sort(lines.begin(), lines.end());
  std::string text = domain;
  for (const std::string& l : lines) text += l + "\n";
  f.form.key = hex(fnv(text)) + hex(fnv(text, 0x84222325cbf29ce4ULL));
  f.form.summary = goal_summary(kb, items);
  return f;
}

Promise promise_from(const std::string& s) {
  return s == "cheapest" ? Promise::kCheapest : s == "shortest" ? Promise::kShortest : Promise::kNone;
}

// A remembered step as Atomese; nullopt when it is malformed (every field
// checked before it is read: the store's content is not trusted).
std::optional<std::string> step_text(const nlohmann::json& step, const std::vector<std::string>& names) {
  if (!step.is_object() || !step.contains("action") || !step["action"].is_string() || !step.contains("args") ||
      !step["args"].is_array()) {
    return std::nullopt;
  }
  std::string s = "(" + step["action"].get<std::string>();
  for (const auto& a : step["args"]) {
    if (a.is_number_unsigned()) {
      auto k = a.get<std::size_t>();
      s += " (ConceptNode " + atomese::quote_string(k < names.size() ? names[k] : "?") + ")";
    } else if (a.is_array() && a.size() == 2 && a[0].is_string() && a[1].is_string()) {
      s += " (" + a[0].get<std::string>() + " " + atomese::quote_string(a[1].get<std::string>()) + ")";
    } else {
      return std::nullopt;
    }
  }
  return s + ")";
}

// The stored plan: {"promise": P, "steps": [...]}, or the steps alone (a
// plan remembered without its promise, which promises nothing). Null when
// it is neither.
const nlohmann::json* stored_steps(const nlohmann::json& plan, Promise* promise) {
  *promise = Promise::kNone;
  if (plan.is_array()) return &plan;
  if (!plan.is_object() || !plan.contains("steps") || !plan["steps"].is_array()) return nullptr;
  if (plan.contains("promise") && plan["promise"].is_string()) {
    *promise = promise_from(plan["promise"].get<std::string>());
  }
  return &plan["steps"];
}

}  // namespace

TaskForm canonical_form(const Task& task) { return make_form(task).form; }

const char* to_string(Promise p) {
  switch (p) {
    case Promise::kNone: return "none";
    case Promise::kShortest: return "shortest";
    case Promise::kCheapest: return "cheapest";
  }
  return "none";
}

const char* describe(Promise p) {
  switch (p) {
    case Promise::kNone: return "no bound";
    case Promise::kShortest: return "the fewest steps";
    case Promise::kCheapest: return "the least cost";
  }
  return "no bound";
}

Promise promise_of(const std::string& search, bool is_alias) {
  std::string text = search;
  if (is_alias) {
    auto expanded = planner::expand_alias(search);
    if (!expanded) return Promise::kNone;
    text = expanded.value();
  }
  auto spec = planner::parse_search(text);
  if (!spec) return Promise::kNone;
  const planner::SearchEntry* e = planner::find_search(spec->algorithm);
  if (e == nullptr || !e->info.properties.optimal) return Promise::kNone;
  // Breadth-first searches count steps; A* counts what its cost type says.
  if (!e->info.properties.takes_heuristic || spec->cost == planner::CostType::kOne) return Promise::kShortest;
  return spec->cost == planner::CostType::kNormal ? Promise::kCheapest : Promise::kNone;
}

bool keeps(Promise remembered, Promise asked, bool has_costs) {
  if (asked == Promise::kNone || remembered == asked) return true;
  // Without action costs the fewest steps are the least cost.
  return !has_costs && remembered != Promise::kNone;
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kDone: return "done";
    case Outcome::kGraspFailed: return "failed grasp";
    case Outcome::kDropped: return "dropped";
    case Outcome::kFailed: return "failed";
  }
  return "failed";
}

Lessons::Lessons(Store& store, std::string agent) : store_(store), agent_(std::move(agent)) {}
Lessons::~Lessons() = default;

Result<Statement*> Lessons::statement(const char* sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end()) {
    auto p = store_.database().prepare(sql);
    if (!p) return p.error();
    it = statements_.emplace(sql, std::move(p.value())).first;
  }
  return it->second.get();
}

Result<std::optional<Lessons::Recalled>> Lessons::recall(const Task& task, std::string* stale) {
  Form f = make_form(task);
  auto q = statement(
      "SELECT plan, learnt_at, learnt_by, uses FROM lesson_plans WHERE task_key = $1");
  if (!q) return q.error();
  std::optional<std::string> plan_json;
  Recalled r;
  if (Status s = q.value()->run({f.form.key}, [&](const Row& row) {
        plan_json = std::string(row.text(0));
        r.age_seconds = now_seconds() - row.real(1);
        r.learnt_by = row.text(2);
        r.uses = row.integer(3);
      });
      !s) {
    return s.error();
  }
  if (!plan_json) return std::optional<Recalled>{};
  const nlohmann::json stored = nlohmann::json::parse(*plan_json, nullptr, false);
  const nlohmann::json* found = stored_steps(stored, &r.promise);
  const nlohmann::json empty = nlohmann::json::array();
  const nlohmann::json& plan = found != nullptr ? *found : empty;
  std::vector<planner::PlanStep> steps;
  bool ok = found != nullptr;
  for (std::size_t i = 0; ok && i < plan.size(); ++i) {
    const nlohmann::json& st = plan[i];
    ok = st.is_object() && st.contains("action") && st["action"].is_string() && st.contains("args") &&
         st["args"].is_array();
    if (!ok) break;
    planner::PlanStep step{st["action"].get<std::string>(), {}, static_cast<int>(i + 1)};
    for (const auto& a : st["args"]) {
      Handle h;
      if (a.is_number_integer() && a.get<std::size_t>() < f.objects.size()) {
        h = f.objects[a.get<std::size_t>()];
      } else if (a.is_array() && a.size() == 2 && a[0].is_string() && a[1].is_string()) {
        auto type = atomspace::TypeRegistry::instance().find(a[0].get<std::string>());
        if (type) h = task.kb->find_node(*type, a[1].get<std::string>());
      }
      if (!h) {
        ok = false;
        break;
      }
      step.args.push_back(h);
    }
    if (ok) steps.push_back(std::move(step));
  }
  if (!ok) {
    if (stale != nullptr) *stale = "the remembered plan is malformed";
    return std::optional<Recalled>{};
  }
  planner::ValidationReport v = planner::validate_plan(task, steps, &r.plan);
  if (!v.valid) {
    if (stale != nullptr) *stale = v.message;
    return std::optional<Recalled>{};
  }
  auto used = statement("UPDATE lesson_plans SET uses = uses + 1, used_at = $1 WHERE task_key = $2");
  if (!used) return used.error();
  if (Status s = used.value()->run({now_seconds(), f.form.key}); !s) return s.error();
  return std::optional<Recalled>(std::move(r));
}

Status Lessons::remember(const Task& task, const std::vector<planner::Transition>& plan, Promise promise) {
  Form f = make_form(task);
  nlohmann::json steps = nlohmann::json::array();
  for (const planner::Transition& t : plan) {
    const planner::Action& a = task.actions[static_cast<std::size_t>(t.action)];
    nlohmann::json args = nlohmann::json::array();
    for (Handle h : task.step_args(a, t.values)) {
      auto it = f.index.find(h);
      if (it != f.index.end()) {
        args.push_back(it->second);
      } else {
        args.push_back({atomspace::type_name(task.kb->type(h)), std::string(task.kb->name(h))});
      }
    }
    steps.push_back({{"action", a.name}, {"args", args}});
  }
  auto q = statement(
      "INSERT INTO lesson_plans(task_key, domain, summary, names, plan, length, learnt_at, learnt_by, uses) "
      "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, 0) ON CONFLICT (task_key) DO UPDATE SET summary = excluded.summary, "
      "names = excluded.names, plan = excluded.plan, length = excluded.length, learnt_at = excluded.learnt_at, "
      "learnt_by = excluded.learnt_by");
  if (!q) return q.error();
  const SqlValue params[] = {f.form.key,
                             f.form.domain,
                             f.form.summary,
                             nlohmann::json(f.form.objects).dump(),
                             nlohmann::json{{"promise", to_string(promise)}, {"steps", steps}}.dump(),
                             static_cast<std::int64_t>(plan.size()),
                             now_seconds(),
                             agent_};
  Store::Transaction t(store_, true);
  if (!t.status()) return t.status();
  if (Status s = q.value()->run(params); !s) return s;
  return t.commit();
}

Status Lessons::record(const std::string& action, const std::vector<std::string>& args, Outcome outcome,
                       const std::string& message) {
  auto q = statement(
      "INSERT INTO lesson_outcomes(at, agent, action, object, step, outcome, message) "
      "VALUES ($1, $2, $3, $4, $5, $6, $7)");
  if (!q) return q.error();
  std::string step = action;
  for (const std::string& a : args) step += " " + a;
  const SqlValue params[] = {now_seconds(), agent_, action, args.empty() ? std::string() : args[0],
                             step,          std::string(to_string(outcome)), message};
  Store::Transaction t(store_, true);
  if (!t.status()) return t.status();
  if (Status s = q.value()->run(params); !s) return s;
  return t.commit();
}

Result<std::vector<PlanLesson>> Lessons::plans() {
  auto q = statement(
      "SELECT task_key, domain, summary, names, plan, learnt_at, learnt_by, uses FROM lesson_plans "
      "ORDER BY learnt_at, task_key");
  if (!q) return q.error();
  std::vector<PlanLesson> r;
  std::string why;
  if (Status s = q.value()->run({}, [&](const Row& row) {
        PlanLesson p{std::string(row.text(0)), std::string(row.text(1)), std::string(row.text(2)), {}, {},
                     row.real(5),            std::string(row.text(6)), row.integer(7)};
        nlohmann::json names = nlohmann::json::parse(row.text(3), nullptr, false);
        nlohmann::json plan = nlohmann::json::parse(row.text(4), nullptr, false);
        std::vector<std::string> n;
        if (names.is_array()) {
          for (const auto& x : names) n.push_back(x.is_string() ? x.get<std::string>() : "?");
        }
        Promise promise = Promise::kNone;
        const nlohmann::json* steps = stored_steps(plan, &promise);
        if (steps == nullptr) {
          why = "the plan of task " + p.task_key + " is malformed";
          return;
        }
        p.promise = to_string(promise);
        for (const auto& st : *steps) {
          std::optional<std::string> text = step_text(st, n);
          if (!text) {
            why = "a step of task " + p.task_key + " is malformed";
            return;
          }
          p.steps.push_back(std::move(*text));
        }
        r.push_back(std::move(p));
      });
      !s) {
    return s.error();
  }
  if (!why.empty()) return Error{"the knowledge base " + store_.url() + " has bad content: " + why};
  return r;
}

Result<std::vector<OutcomeCount>> Lessons::outcomes() {
  auto q = statement(
      "SELECT action, object, outcome, count(*) FROM lesson_outcomes GROUP BY action, object, outcome "
      "ORDER BY object, action, outcome");
  if (!q) return q.error();
  std::map<std::pair<std::string, std::string>, OutcomeCount> by;
  if (Status s = q.value()->run({}, [&](const Row& row) {
        OutcomeCount& c = by[{std::string(row.text(1)), std::string(row.text(0))}];
        c.action = row.text(0);
        c.object = row.text(1);
        std::string_view o = row.text(2);
        long long n = row.integer(3);
        (o == "done" ? c.done : o == "failed grasp" ? c.grasp_failed : o == "dropped" ? c.dropped : c.failed) += n;
      });
      !s) {
    return s.error();
  }
  std::vector<OutcomeCount> r;
  for (auto& [k, c] : by) r.push_back(std::move(c));
  return r;
}

Result<std::vector<std::string>> Lessons::troublesome(long long min_faults, double rate) {
  auto counts = outcomes();
  if (!counts) return counts.error();
  std::map<std::string, OutcomeCount> per_object;
  for (const OutcomeCount& c : counts.value()) {
    OutcomeCount& o = per_object[c.object];
    o.object = c.object;
    o.done += c.done;
    o.grasp_failed += c.grasp_failed;
    o.dropped += c.dropped;
    o.failed += c.failed;
  }
  std::vector<std::string> r;
  for (const auto& [name, c] : per_object) {
    long long faults = c.grasp_failed + c.dropped;
    if (faults < min_faults || static_cast<double>(faults) < rate * static_cast<double>(c.total())) continue;
    auto count = [](long long n, const char* one, const char* many) {
      return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    r.push_back(name + ": " + count(c.grasp_failed, "failed grasp", "failed grasps") + " and " +
                count(c.dropped, "drop", "drops") + " in " + count(c.total(), "step", "steps"));
  }
  return r;
}

planner::PlanResult plan_with_lessons(Lessons& lessons, const Task& task, const planner::PlanRequest& request,
                                      std::optional<Lessons::Recalled>* recalled) {
  auto note = [&](const std::string& s) {
    if (request.on_note) request.on_note(s);
  };
  std::string stale;
  auto r = lessons.recall(task, &stale);
  const Promise asked = promise_of(request.alias.empty() ? request.search : request.alias, !request.alias.empty());
  if (r && r.value() && !keeps(r.value()->promise, asked, task.has_costs)) {
    note(std::string("lessons: the remembered plan promises ") + describe(r.value()->promise) + ", this search " +
         describe(asked) + "; planning");
  } else if (!r) {
    note("lessons: cannot read the knowledge base: " + r.error().message + "; planning");
  } else if (r.value()) {
    planner::PlanResult res;
    res.status = planner::PlanStatus::kSolved;
    res.plan = r.value()->plan;
    res.search = "memory";
    res.found_length = res.plan.size();
    if (recalled != nullptr) *recalled = std::move(r.value());
    return res;
  } else if (!stale.empty()) {
    note("lessons: the remembered plan no longer replays (" + stale + "); planning anew");
  }
  planner::PlanResult res = planner::plan(task, request);
  if (res.solved() && !res.best_so_far) {
    // Remembered with what the search that ran promises (an alias expanded).
    if (Status s = lessons.remember(task, res.plan, promise_of(res.search, false)); !s) {
      note("lessons: cannot remember the plan: " + s.error().message);
    }
  }
  return res;
}

std::string agent_name(const std::string& given) {
  if (!given.empty()) return given;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') return "atomplan";
  return host;
}

}  // namespace atomplan::persist
