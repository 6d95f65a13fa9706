// `atomplan parse`, `atomplan shell`, and English problems for `atomplan plan`.
#include <editline/readline.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "cli/commands.h"
#include "facts/ordered.h"
#include "language/dialogue.h"
#include "language/explain.h"
#include "language/english.h"
#include "language/link_parser.h"
#include "language/shared_belief.h"
#include "planner/task/task.h"
#include "query/executor.h"

namespace atomplan::cli {
namespace {

namespace types = atomspace::types;
using language::Dialogue;
using language::Fact;

Result<std::string> read_text(const std::string& path) {
  if (path == "-") {
    std::stringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(path);
  if (!in) return Error{"cannot read " + path};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A domain loaded into a fresh knowledge base, with its top-level atoms.
struct Domain {
  std::shared_ptr<atomspace::AtomSpace> kb = std::make_shared<atomspace::AtomSpace>();
  std::vector<atomspace::Handle> top;
  std::vector<std::string> concept_names() const {
    std::vector<std::string> names;
    for (atomspace::Handle h : kb->of_type(types::kConceptNode)) names.emplace_back(kb->name(h));
    return names;
  }
};

Result<Domain> load_domain(const std::string& path) {
  Domain d;
  atomese::Evaluator eval(*d.kb, query::cog_execute());
  eval.set_top_level_sink([&](atomspace::Handle h) { d.top.push_back(h); });
  if (Status s = eval.load_file(path); !s) return s.error();
  return d;
}

// The domain plus the dialogue's facts (completed) and goal, as a task.
Result<std::shared_ptr<planner::Task>> dialogue_task(const std::string& domain, const Dialogue& dialogue) {
  if (dialogue.goal().empty()) return Error{"no goal yet: say what you want, e.g. \"Put SnapRing1 on the workbench.\""};
  return language::fact_task(domain, dialogue.completed_facts(), dialogue.goal());
}

std::unique_ptr<language::LinkParser> open_parser(int& exit_code) {
  auto p = language::LinkParser::open();
  if (!p) {
    std::cerr << "atomplan: " << p.error().message << "\n";
    exit_code = kExitBadInput;
    return nullptr;
  }
  return std::move(p.value());
}

nlohmann::json fact_json(const Fact& f) {
  nlohmann::json j = nlohmann::json::array({f.predicate});
  for (const std::string& a : f.args) j.push_back(a);
  return j;
}

}  // namespace

Result<std::shared_ptr<planner::Task>> english_task(const std::string& domain, const std::string& facts,
                                                    const std::string& goal, int& exit_code) {
  exit_code = kExitBadInput;
  auto d = load_domain(domain);
  if (!d) {
    std::cerr << "atomplan: " << d.error().to_string() << "\n";
    return d.error();
  }
  auto parser = open_parser(exit_code);
  if (!parser) return Error{"no parser"};
  language::Interpreter interpreter(*parser);
  Dialogue dialogue(interpreter);
  dialogue.set_domain_names(d->concept_names());
  auto facts_text = read_text(facts);
  if (!facts_text) {
    std::cerr << "atomplan: " << facts_text.error().message << "\n";
    return facts_text.error();
  }
  std::string goal_text = goal;
  if (std::filesystem::is_regular_file(goal)) {
    auto t = read_text(goal);
    if (!t) return t.error();
    goal_text = t.value();
  }
  for (auto [text, as_goal, name] : {std::tuple{facts_text.value(), false, facts}, std::tuple{goal_text, true, goal}}) {
    int n = 0;
    for (const std::string& sentence : language::split_sentences(text)) {  // a file: the first refusal ends it
      const Dialogue::Reply r = dialogue.tell(sentence, as_goal);
      ++n;
      const auto kind = r.interpretation.kind;
      if (!r.understood || r.contradiction || kind == language::SentenceKind::kQuestion) {
        std::string why = kind == language::SentenceKind::kQuestion ? "a question is not a fact or a goal" : r.text;
        std::cerr << "atomplan: " << (as_goal ? "goal" : "facts") << ", sentence " << n << " (\""
                  << r.interpretation.sentence << "\"): " << why << "\n";
        return Error{why};
      }
    }
  }
  auto task = dialogue_task(domain, dialogue);
  if (!task) std::cerr << "atomplan: " << task.error().to_string() << "\n";
  return task;
}

int run_parse(const ParseOptions& o) {
  std::string text = o.text;
  if (text == "-") text = read_text("-").value();
  int code = kExitOk;
  auto parser = open_parser(code);
  if (!parser) return code;
  language::Interpreter interpreter(*parser);
  // Through a conversation of its own, so that the input is checked as the
  // shell checks it: a sentence that contradicts itself or an earlier one is
  // refused with the reason.
  Dialogue dialogue(interpreter);
  atomspace::AtomSpace kb;
  for (const std::string& sentence : language::split_sentences(text)) {
    const Dialogue::Reply reply = dialogue.tell(sentence);
    language::Interpretation in = reply.interpretation;
    if (reply.contradiction) {
      in.kind = language::SentenceKind::kUnknown;
      in.facts.clear();
      in.error = "it contradicts what the input says: " + reply.reason;
    }
    std::vector<std::string> atoms;
    for (const Fact& f : in.facts) atoms.push_back(atomese::write_compact(kb, language::fact_atom(kb, f)));
    if (in.question) atoms.push_back(language::question_atomese(*in.question));
    if (in.kind == language::SentenceKind::kUnknown) code = kExitNotUnderstood;
    if (o.json) {
      nlohmann::json facts = nlohmann::json::array();
      for (const Fact& f : in.facts) facts.push_back(fact_json(f));
      nlohmann::json j{{"sentence", in.sentence},
                       {"kind", language::to_string(in.kind)},
                       {"facts", facts},
                       {"atoms", atoms},
                       {"error", in.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.error)},
                       {"notes", in.notes}};
      if (in.suggestion) j["did_you_mean"] = {{"word", in.suggestion->word}, {"instead", in.suggestion->instead}};
      std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
      continue;
    }
    std::cout << language::to_string(in.kind) << ": " << in.sentence << "\n";
    if (in.kind == language::SentenceKind::kUnknown) {
      std::cout << "  I did not understand it: " << language::with_full_stop(in.error) << "\n";
    }
    for (const std::string& n : in.notes) std::cout << "  (" << n << ".)\n";
    for (const std::string& a : atoms) std::cout << "  " << a << "\n";
  }
  return code;
}

namespace {

// The shell: a line at a time, a command (help, show, goal, reset, undo,
// save, load, plan, quit) or sentences told, each change committed to the
// knowledge base (with --kb) before the answer.
class Shell {
 public:
  Shell(const ShellOptions& o, Dialogue& dialogue, language::SharedBelief& belief, persist::Store* store)
      : o_(o), dialogue_(dialogue), belief_(belief), store_(store) {}

  // One line; false once it says quit.
  bool line(const std::string& line) {
    std::string cmd = line;
    while (!cmd.empty() && std::isspace(static_cast<unsigned char>(cmd.back()))) cmd.pop_back();
    cmd.erase(0, cmd.find_first_not_of(" \t"));
    if (cmd.empty() || cmd[0] == '#') return true;
    const std::string word = cmd.substr(0, cmd.find(' '));
    const std::string arg = cmd.size() > word.size() ? cmd.substr(cmd.find_first_not_of(' ', word.size())) : "";
    if (word == "quit" || word == "exit") return false;
    if (word == "help") {
      help();
    } else if (word == "show") {
      if (fresh()) std::cout << dialogue_.to_atomese();
    } else if (word == "goal" && arg.empty()) {
      show_goal();
    } else if (word == "goal" || word == "reset") {
      new_goal(word == "reset", arg);
    } else if (word == "undo") {
      undo();
    } else if (word == "save") {
      save(arg);
    } else if (word == "load") {
      load(arg);
    } else if (word == "plan") {
      plan();
    } else {
      tell(cmd);
    }
    std::cout.flush();
    return true;
  }

 private:
  // Reads what other shells and robots said since; false (and a message)
  // when the store cannot be read.
  bool fresh() {
    Status s = belief_.refresh();
    if (!s) std::cout << "I cannot read the knowledge base: " << s.error().message << "\n";
    return s.ok();
  }

  static void help() {
    std::cout << "Say facts (\"SnapRing1 is on SnapRing2.\"), goals (\"Put SnapRing1 on the workbench.\"),\n"
                 "corrections (\"SnapRing1 is not on SnapRing2.\") and questions (\"Where is SnapRing1?\").\n"
                 "A new goal that contradicts the goal changes it.\n"
                 "Commands: plan, show (the facts), goal (show it), goal SENTENCES (a new goal),\n"
                 "goal clear, reset (forget every fact and the goal), undo, save FILE, load FILE, quit.\n";
  }

  void show_goal() {
    if (!fresh()) return;
    if (dialogue_.goal().empty()) std::cout << "No goal yet.\n";
    for (const Fact& f : dialogue_.goal()) std::cout << f.to_string() << "\n";
  }

  void new_goal(bool reset, const std::string& arg) {
    // goal clear, goal SENTENCES (the goal they state, in place of the
    // old one: all of it or nothing), reset: as one change, undoable.
    const bool clear = reset || arg == "clear";
    std::vector<Dialogue::Reply> replies;
    std::string refused;
    Status s = belief_.change([&] {
      dialogue_.replace(reset ? std::vector<Fact>{} : dialogue_.facts(), {});
      if (clear) return;
      replies = dialogue_.tell_text(arg, true);
      for (const Dialogue::Reply& r : replies) {
        if (refused.empty() &&
            (!r.understood || r.contradiction || r.interpretation.kind != language::SentenceKind::kGoal)) {
          refused = r.text.empty() ? "\"" + r.interpretation.sentence + "\" is not a goal" : r.text;
        }
      }
      // All or nothing: a refused input left the goal as replace() made it,
      // which is taken back too.
      if (!refused.empty() || dialogue_.goal().empty()) dialogue_.undo();
    });
    if (!s) {
      std::cout << "I could not keep that: " << s.error().message << ". Nothing changed.\n";
    } else if (reset) {
      std::cout << "Everything forgotten: no facts, no goal.\n";
    } else if (clear) {
      std::cout << "No goal now.\n";
    } else if (!refused.empty() || dialogue_.goal().empty()) {
      std::cout << "Not a new goal: " << (refused.empty() ? "no goal in \"" + arg + "\"" : refused)
                << " The goal is unchanged.\n";
    } else {
      std::string list;
      for (const Fact& f : dialogue_.goal()) list += (list.empty() ? "" : ", ") + f.to_string();
      std::cout << "New goal: " << list << ".\n";
    }
  }

  void undo() {
    std::string why;
    const facts::Belief before = dialogue_.state();
    if (belief_.undo(why)) {
      const std::string what = Dialogue::describe_change(before, dialogue_.state());
      std::cout << (what.empty() ? std::string("Undone.") : "Undone: " + what + ".") << "\n";
    } else {
      std::cout << (why.empty() ? "Nothing to undo.\n" : "Cannot undo: " + why + ". Nothing changed.\n");
    }
  }

  void save(const std::string& arg) {
    std::ofstream out(arg);
    out << dialogue_.to_atomese(true);
    std::cout << (out && !arg.empty() ? "Saved to " + arg + ".\n" : "Cannot write '" + arg + "'.\n");
  }

  void load(const std::string& arg) {
    auto file = language::read_fact_file(arg);
    if (!file) {
      std::cout << "Cannot load: " << file.error().to_string() << "\n";
      return;
    }
    std::vector<Fact> facts = std::move(file->facts), goal = std::move(file->goal);
    std::string why;
    Status s = belief_.change([&] { why = dialogue_.replace(std::move(facts), std::move(goal)); });
    if (!why.empty()) {
      std::cout << "Cannot load " << arg << ": it contradicts itself: " << why << ". Nothing changed.\n";
      return;
    }
    if (!s) {
      std::cout << "Cannot load " << arg << ": the knowledge base refused it: " << s.error().message
                << ". Nothing changed.\n";
      return;
    }
    std::cout << "Loaded " << dialogue_.facts().size() << " facts and a goal of " << dialogue_.goal().size()
              << " facts from " << arg << ".\n";
  }

  // The goal planned, its steps in turn when it was given in order (each
  // from where the one before ends, numbered on).
  void plan() {
    if (!fresh()) return;
    const std::vector<std::vector<Fact>> goals = dialogue_.goal_steps();
    if (goals.empty()) {
      std::cout << "Cannot plan: no goal yet: say what you want, e.g. \"Put SnapRing1 on the workbench.\"\n";
      return;
    }
    PlanOptions po;
    po.quiet = true;
    po.memory_note = true;  // with a knowledge base, say whether the plan came from memory
    po.english = true;
    po.domain = o_.domain;
    po.kb = o_.kb;
    po.store = store_;
    last_plan_ = PlanOutcome{};
    planned_ = true;
    std::vector<Fact> now = dialogue_.completed_facts();
    for (std::size_t k = 0; k < goals.size(); ++k) {
      auto task = facts::fact_task(o_.domain, now, goals[k]);  // a clean knowledge base for each plan
      if (!task) {
        std::cout << "Cannot plan: " << task.error().message << "\n";
        return;
      }
      if (goals.size() > 1) {
        std::string list;
        for (const Fact& f : goals[k]) list += (list.empty() ? "" : ", ") + f.to_string();
        std::cout << "Part " << k + 1 << " of " << goals.size() << " of the goal: " << list << ".\n";
      }
      PlanOutcome part;
      po.outcome = &part;
      po.first_step = last_plan_.steps.size() + 1;
      std::cout.flush();
      const int rc = plan_task(*task.value(), po, false, 0);
      last_plan_.steps.insert(last_plan_.steps.end(), part.steps.begin(), part.steps.end());
      last_plan_.why.insert(last_plan_.why.end(), part.why.begin(), part.why.end());
      if (rc != kExitOk) {
        last_plan_.solved = false;
        std::cout << "No plan (exit code " << rc << "; see the message above).\n";
        std::string why;
        for (const std::string& r : part.reasons) why += (why.empty() ? "" : "; ") + r;
        last_refusal_ = why.empty() ? "no plan was found" : why;
        last_plan_.reasons = std::move(part.reasons);
        return;
      }
      now = facts::facts_after(*task.value(), now, part.plan);
    }
    last_plan_.solved = true;
  }

  // "Why?", "Why did you unstack SnapRing1?": the plan's causal links;
  // "Why not?": what blocked the last refusal or plan.
  bool explain(const std::string& cmd) {
    language::ExplanationContext c;
    c.planned = planned_;
    for (std::size_t i = 0; i < last_plan_.steps.size(); ++i) {
      const auto& [action, args] = last_plan_.steps[i];
      c.plan.push_back({action, args, i < last_plan_.why.size() ? last_plan_.why[i] : std::string()});
    }
    if (!last_plan_.solved) c.plan.clear();
    c.goal = every_goal_fact();
    c.facts = dialogue_.facts();
    c.last_refusal = last_refusal_;
    auto answer = language::explain(cmd, c);
    if (answer) std::cout << *answer << "\n";
    return answer.has_value();
  }

  // The facts of every part of the goal (an ordered goal's steps too).
  std::vector<Fact> every_goal_fact() const {
    std::vector<Fact> all;
    for (const std::vector<Fact>& g : dialogue_.goal_steps()) {
      for (const Fact& f : g) {
        if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
      }
    }
    return all;
  }

  void tell(const std::string& cmd) {
    if (explain(cmd)) return;
    // Committed (with --kb) before the answer.
    std::vector<Dialogue::Reply> replies;
    Status s = belief_.change([&] { replies = dialogue_.tell_text(cmd); });
    if (!s) {
      std::cout << "I could not keep that: " << s.error().message << ". Nothing changed.\n";
    } else {
      for (const Dialogue::Reply& r : replies) {
        std::cout << r.text << "\n";
        if (r.contradiction) last_refusal_ = r.reason;
        else if (!r.understood) last_refusal_ = r.interpretation.error;
      }
    }
  }

  const ShellOptions& o_;
  Dialogue& dialogue_;
  language::SharedBelief& belief_;
  persist::Store* store_;
  PlanOutcome last_plan_;
  bool planned_ = false;
  std::string last_refusal_;  // why the last sentence or plan was refused
};

}  // namespace

int run_shell(const ShellOptions& options) {
  ShellOptions o = options;
  o.domain = data_file(o.domain);
  auto d = load_domain(o.domain);
  if (!d) {
    std::cerr << "atomplan: " << d.error().to_string() << "\n";
    return kExitBadInput;
  }
  int code = kExitOk;
  auto parser = open_parser(code);
  if (!parser) return code;
  language::Interpreter interpreter(*parser);
  Dialogue dialogue(interpreter);
  dialogue.set_domain_names(d->concept_names());
  StorePtr store;
  if (!o.kb.url.empty()) {
    store = open_kb(o.kb);
    if (!store) return kExitBadInput;
  }
  language::SharedBelief belief(store.get(), dialogue);
  if (Status s = belief.refresh(); !s) {
    std::cerr << "atomplan: " << s.error().message << "\n";
    return kExitBadInput;
  }
  const bool tty = isatty(STDIN_FILENO) != 0;
  if (tty) std::cout << "atomplan shell: tell me facts and goals in English; `help` lists the commands.\n";
  if (tty && belief.shared()) {
    std::cout << "The knowledge base " << o.kb.url << " holds " << dialogue.facts().size() << " facts and a goal of "
              << dialogue.goal().size() << " facts.\n";
  }
  auto next_line = [&](std::string& line) {
    if (tty) {
      char* l = readline("> ");
      if (!l) return false;
      line = l;
      if (*l) add_history(l);
      std::free(l);
      return true;
    }
    return static_cast<bool>(std::getline(std::cin, line));
  };
  Shell shell(o, dialogue, belief, store.get());
  std::string line;
  while (next_line(line) && shell.line(line)) {
  }
  return kExitOk;
}

}  // namespace atomplan::cli
