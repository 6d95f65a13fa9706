// `atomplan serve`: the operator's console in the browser and a JSON API,
// over the robot as a service (service/service.h) on the simulated workcell.
// docs/console.md documents the API.
#include <httplib.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <functional>
#include <map>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "atomplan/planner.h"
#include "cli/commands.h"
#include "perception/camera.h"
#include "pictures/pictures.h"
#include "service/service.h"

namespace atomplan::cli {
namespace {

// Debian's cpp-httplib is compiled with a listen backlog of 5: when 50
// clients connect at once the kernel's accept queue overflows, and a few of
// them (a handful in 5,000 under load) saw their connection reset. Calling
// listen() again on the bound socket widens the queue (Linux adjusts the
// backlog of a listening socket), up to the system's somaxconn.
class WideServer : public httplib::Server {
 public:
  void widen_backlog(int backlog = 1024) { ::listen(svr_sock_, backlog); }
};

using nlohmann::json;
namespace fs = std::filesystem;

json facts_json(const std::vector<service::FactData>& facts) {
  json j = json::array();
  for (const auto& f : facts) {
    json one = json::array({f.predicate});
    for (const auto& a : f.args) one.push_back(a);
    j.push_back(one);
  }
  return j;
}

json step_json(const service::StepData& s) {
  return {{"action", s.action}, {"args", s.args}, {"atomese", s.atomese}, {"english", s.english}};
}

// Events for the page (Server-Sent Events): each has an id; a client that
// reconnects gets what it missed (the last 1,000).
class Events {
 public:
  void push(json e) {
    std::lock_guard lock(m_);
    e["id"] = ++last_;
    e["time"] = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    log_.push_back(std::move(e));
    if (log_.size() > 1000) log_.pop_front();
    cv_.notify_all();
  }
  // Events after `after`, waiting up to `wait` for one.
  std::vector<json> since(long long after, std::chrono::milliseconds wait) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, wait, [&] { return last_ > after || stopping_; });
    std::vector<json> r;
    for (const json& e : log_) {
      if (e["id"].get<long long>() > after) r.push_back(e);
    }
    return r;
  }
  void stop() {
    std::lock_guard lock(m_);
    stopping_ = true;
    cv_.notify_all();
  }
  bool stopping() {
    std::lock_guard lock(m_);
    return stopping_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<json> log_;
  long long last_ = 0;
  bool stopping_ = false;
};

// The execution's world for `serve`: the simulated workcell, and the
// operator on the page (a question is an event; the answer comes by POST).
class WebExecution final : public service::ExecutionIO {
 public:
  WebExecution(service::Workcell& cell, Events& events) : cell_(cell), events_(events) {}
  ArmResult arm(const std::string& action, const std::vector<std::string>& args) override {
    std::lock_guard lock(cell_m_);
    return cell_.execute(action, args);
  }
  std::string holding() override {
    std::lock_guard lock(cell_m_);
    return cell_.holding();
  }
  bool image(service::ImageData& out) override {
    std::lock_guard lock(cell_m_);
    out = cell_.image();
    last_image_ = out;
    if (frames_.size() < 500) frames_.push_back(out);  // the run's storyboard
    return out.width > 0;
  }
  // The images of the current (or last) run, one per look.
  std::size_t frame_count() {
    std::lock_guard lock(cell_m_);
    return frames_.size();
  }
  std::optional<service::ImageData> frame(std::size_t i) {
    std::lock_guard lock(cell_m_);
    if (i >= frames_.size()) return std::nullopt;
    return frames_[i];
  }
  void new_run() {
    std::lock_guard lock(cell_m_);
    frames_.clear();
  }
  std::optional<service::ImageData> last_image() {
    std::lock_guard lock(cell_m_);
    if (last_image_.width == 0) last_image_ = cell_.image();
    return last_image_;
  }
  std::string ask_operator(const std::string& question) override {
    std::unique_lock lock(m_);
    pending_ = question;  // already so since its "question" feedback (below)
    // The question reaches the page as the loop's feedback ("question").
    cv_.wait_for(lock, std::chrono::minutes(10), [&] { return answer_.has_value() || cancel_; });
    pending_.reset();
    std::string a = answer_.value_or("");
    answer_.reset();
    return a;
  }
  // Gives the robot the answer to its open question (false when none is
  // open); `announce` runs first, under the lock the asking thread waits on,
  // so that what it announces (the `answer` event) comes before anything
  // the robot does next (its next question).
  bool answer(const std::string& a, const std::function<void()>& announce) {
    std::lock_guard lock(m_);
    if (!pending_) return false;
    announce();
    answer_ = a;
    cv_.notify_all();
    return true;
  }
  std::optional<std::string> pending() {
    std::lock_guard lock(m_);
    return pending_;
  }
  void feedback(const std::string& event, const std::string& text, const service::StepData& step, bool ok) override {
    if (event == "question") {
      // Open before the page hears of it: an answer as fast as the event is taken.
      std::lock_guard lock(m_);
      pending_ = text;
      answer_.reset();
    }
    json e{{"event", event}, {"text", text}, {"ok", ok}};
    if (!step.action.empty()) e["step"] = step_json(step);
    events_.push(std::move(e));
  }
  bool cancelled() override {
    std::lock_guard lock(m_);
    return cancel_;
  }
  void set_cancel(bool c) {
    std::lock_guard lock(m_);
    cancel_ = c;
    cv_.notify_all();
  }

 private:
  service::Workcell& cell_;
  Events& events_;
  std::mutex cell_m_, m_;
  std::condition_variable cv_;
  service::ImageData last_image_;
  std::vector<service::ImageData> frames_;
  std::optional<std::string> pending_, answer_;
  bool cancel_ = false;
};

// The PNG of a camera image, encoded in memory (empty when it fails).
std::string png_of(const service::ImageData& img) {
  perception::GrayImage g{img.width, img.height, std::vector<std::uint8_t>(img.pixels.begin(), img.pixels.end())};
  auto png = perception::encode_png(g);
  return png ? std::move(png.value()) : std::string();
}

// What an event keeps of an operator's text: every event is kept for pages
// that join later, so a long input is cut (at a character's start) and said
// to be.
constexpr std::size_t kEventTextBytes = 500;
std::string excerpt(const std::string& text) {
  if (text.size() <= kEventTextBytes) return text;
  std::size_t cut = kEventTextBytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + " ... (" + std::to_string(text.size()) + " bytes)";
}
std::vector<std::string> excerpts(const std::vector<std::string>& texts) {
  std::vector<std::string> out;
  std::size_t bytes = 0;
  for (const std::string& t : texts) {
    if (bytes > 4 * kEventTextBytes) {
      out.push_back("... (" + std::to_string(texts.size() - out.size()) + " more replies)");
      break;
    }
    out.push_back(excerpt(t));
    bytes += out.back().size();
  }
  return out;
}

// The console's server: the page's files and the JSON API over one robot
// (service::Core) on the simulated workcell, with the event stream the page
// follows. Routes by group: the conversation, a run, the pictures, events.
class Console {
 public:
  Console(std::unique_ptr<service::Core> core, std::unique_ptr<service::Workcell> cell)
      : core_(std::move(core)), cell_(std::move(cell)), execution_(*cell_, events_) {
    svr_.set_payload_max_length(64 * 1024);
    // Enough workers that many clients at once wait for the knowledge base (one
    // request at a time), not for a worker: an accepted connection that waits
    // in the queue too long is dropped by the library.
    svr_.new_task_queue = [] { return new httplib::ThreadPool(64); };
  }

  // Serves `web` and the API on host:port until SIGINT or SIGTERM.
  int serve(const std::string& host, int port, const std::string& listen, const std::string& web) {
    listen_host_ = host;
    svr_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (std::optional<Refusal> no = refused_by_rules(req)) {
        send(res, no->status, {{"error", no->why}});
        return httplib::Server::HandlerResponse::Handled;
      }
      // A POST without a body and without a Content-Length (curl -X POST
      // .../api/cancel), which the library refuses: its route, with no body.
      if (req.method == "POST" && !req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) {
        if (auto it = posts_.find(req.path); it != posts_.end()) {
          it->second(req, res);
          return httplib::Server::HandlerResponse::Handled;
        }
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    conversation_routes();
    run_routes();
    picture_routes();
    event_route();
    registry_route();
    svr_.set_mount_point("/", web);
    svr_.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (res.status == 413) return send(res, 413, {{"error", "the request is too large (64 KB at most)"}});
      if (req.path.rfind("/api/", 0) == 0 && res.body.empty()) {
        send(res, res.status, {{"error", "no such request: " + req.method + " " + req.path}});
      }
    });
    return listen_until_stopped(host, port, listen);
  }

 private:
  static void send(httplib::Response& res, int status, const json& body) {
    res.status = status;
    res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
  }
  // A POST route, kept for the bodyless requests too (the pre-routing handler).
  void post(const std::string& path, httplib::Server::Handler handler) {
    posts_[path] = handler;
    svr_.Post(path, std::move(handler));
  }

  // The server's rules for a robot that moves (docs/console.md): the Host must
  // name this server (a name that is not an address, other than localhost
  // and the --listen host, is DNS rebinding); a request from a page of
  // another origin is refused; a POST's body is JSON, sent as
  // application/json (a "simple" cross-site request cannot be), and not
  // compressed (the size limit holds on what is read). Nullopt when allowed.
  struct Refusal {
    int status;  // 403 (who asks), 415 (how the body is sent)
    std::string why;
  };
  std::optional<Refusal> refused_by_rules(const httplib::Request& req) const {
    const std::string host = req.get_header_value("Host");
    std::string name = host;
    if (!name.empty() && name[0] == '[') {
      name = name.substr(0, name.find(']') + 1);
    } else if (auto colon = name.rfind(':'); colon != std::string::npos) {
      name = name.substr(0, colon);
    }
    const bool address = !name.empty() && (name[0] == '[' || std::all_of(name.begin(), name.end(), [](char c) {
                                             return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
                                           }));
    if (!address && name != "localhost" && name != listen_host_) {
      return Refusal{403, "this server answers requests addressed to it by its address or localhost, not to '" +
                              host.substr(0, 100) + "'"};
    }
    const std::string origin = req.get_header_value("Origin");
    if (!origin.empty() && origin != "http://" + host) {
      return Refusal{403, "a request from another origin (" + origin.substr(0, 100) +
                              ") is refused: the console's page is served from http://" + host + "/"};
    }
    if (req.method == "POST") {
      const std::string encoding = req.get_header_value("Content-Encoding");
      if (!encoding.empty() && encoding != "identity") {
        return Refusal{
            415, "a compressed body (Content-Encoding: " + encoding.substr(0, 40) + ") is refused: send it as is"};
      }
      const bool body = req.has_header("Transfer-Encoding") ||
                        (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0");
      const std::string type = req.get_header_value("Content-Type");
      if (body && type.rfind("application/json", 0) != 0) {
        return Refusal{415, "a request body must be JSON sent as Content-Type: application/json, not '" +
                                type.substr(0, 60) + "'"};
      }
    }
    return std::nullopt;
  }

  // The request's JSON object, with only `allowed` fields; a 400 otherwise.
  static std::optional<json> body(const httplib::Request& req, httplib::Response& res,
                                  const std::set<std::string>& allowed) {
    json j = req.body.empty() ? json::object() : json::parse(req.body, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      send(res, 400, {{"error", "the body must be a JSON object"}});
      return std::nullopt;
    }
    for (const auto& [k, v] : j.items()) {
      if (!allowed.contains(k)) {
        send(res, 400, {{"error", "unknown field '" + k + "'"}});
        return std::nullopt;
      }
      if (k == "time_limit" ? !v.is_number() : !v.is_string()) {
        send(res, 400, {{"error", "field '" + k + "' must be a " + (k == "time_limit" ? "number" : "string")}});
        return std::nullopt;
      }
    }
    return j;
  }
  static std::string field(const json& j, const char* k) {
    return j.contains(k) ? j[k].get<std::string>() : std::string();
  }
  static json tell_json(const service::TellData& d) {
    return json{{"understood", d.understood},
                {"replies", d.replies},
                {"facts", facts_json(d.facts)},
                {"goal", facts_json(d.goal)},
                {"error", d.error}};
  }
  void belief_event() {
    service::StateData s = core_->state();
    events_.push({{"event", "belief"}, {"facts", facts_json(s.facts)}, {"goal", facts_json(s.goal)}});
  }
  bool busy(httplib::Response& res) {
    if (!running_) return false;
    send(res, 409, {{"error", "the robot is executing a plan: cancel it or wait for its end"}});
    return true;
  }

  // tell, goal, ask, plan, undo, reset.
  void conversation_routes() {
    post("/api/tell", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"sentence"});
      if (!j) return;
      if (busy(res)) return;
      const std::string sentence = field(*j, "sentence");
      if (sentence.empty()) return send(res, 400, {{"error", "no sentence"}});
      service::TellData d = core_->tell(sentence);
      events_.push({{"event", "told"}, {"text", excerpt(sentence)}, {"replies", excerpts(d.replies)},
                    {"understood", d.understood}});
      if (d.understood) belief_event();
      send(res, d.understood ? 200 : 422, tell_json(d));
    });
    post("/api/goal", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"goal"});
      if (!j) return;
      if (busy(res)) return;
      service::TellData d = core_->set_goal(field(*j, "goal"));
      if (d.understood) belief_event();
      send(res, d.understood ? 200 : 422, tell_json(d));
    });
    post("/api/ask", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"question"});
      if (!j) return;
      if (busy(res)) return;
      service::AskData d = core_->ask(field(*j, "question"));
      send(res, d.understood ? 200 : 422, {{"answer", d.answer}, {"error", d.error}});
    });
    post("/api/plan", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"goal", "search", "time_limit"});
      if (!j) return;
      if (busy(res)) return;
      const double seconds = j->contains("time_limit") ? (*j)["time_limit"].get<double>() : 0;
      if (!(seconds >= 0 && seconds <= service::kMaxPlanSeconds)) {
        return send(res, 400, {{"error", "time_limit must be from 0 to 600"}});
      }
      service::PlanData d = core_->plan(field(*j, "goal"), field(*j, "search"), seconds);
      json steps = json::array();
      for (const auto& s : d.steps) steps.push_back(step_json(s));
      json out{{"solved", d.solved},
               {"status", d.status},
               {"steps", steps},
               {"reasons", d.reasons},
               {"reason_kinds", d.reason_kinds},
               {"from_memory", d.from_memory},
               {"seconds", d.seconds}};
      if (d.solved) events_.push({{"event", "plan"}, {"steps", steps}});
      const bool bad = d.status == "bad input" || d.status == "bad request";
      send(res, d.solved ? 200 : bad ? 400 : 422, out);
    });
    post("/api/undo", [this](const httplib::Request& req, httplib::Response& res) {
      if (!body(req, res, {})) return;
      if (busy(res)) return;
      std::string why;
      if (!core_->undo(why)) return send(res, 409, {{"error", why.empty() ? "nothing to undo" : why}});
      belief_event();
      send(res, 200, {{"ok", true}});
    });
    post("/api/reset", [this](const httplib::Request& req, httplib::Response& res) {
      if (!body(req, res, {})) return;
      if (busy(res)) return;
      core_->reset();
      belief_event();
      send(res, 200, {{"ok", true}});
    });
  }

  // execute, answer, cancel.
  void run_routes() {
    post("/api/execute", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"goal"});
      if (!j) return;
      std::lock_guard lock(run_m_);
      if (busy(res)) return;
      if (runner_.joinable()) runner_.join();
      running_ = true;
      execution_.set_cancel(false);
      execution_.new_run();
      const std::string goal = field(*j, "goal");
      events_.push({{"event", "run-start"}, {"text", excerpt(goal)}});
      runner_ = std::thread([this, goal] {
        service::ExecuteData d = core_->execute(goal, execution_);
        events_.push(
            {{"event", "run-end"}, {"reached", d.reached}, {"why", d.why}, {"steps", d.steps}, {"replans", d.replans}});
        belief_event();
        running_ = false;
      });
      send(res, 202, {{"started", true}});
    });
    post("/api/answer", [this](const httplib::Request& req, httplib::Response& res) {
      auto j = body(req, res, {"answer"});
      if (!j) return;
      const std::string a = field(*j, "answer");
      if (!execution_.answer(a, [&] { events_.push({{"event", "answer"}, {"text", excerpt(a)}}); })) {
        return send(res, 409, {{"error", "the robot has asked nothing"}});
      }
      send(res, 200, {{"ok", true}});
    });
    post("/api/cancel", [this](const httplib::Request& req, httplib::Response& res) {
      if (!body(req, res, {})) return;
      if (!running_) return send(res, 409, {{"error", "nothing is running"}});
      execution_.set_cancel(true);
      send(res, 200, {{"ok", true}});
    });
  }

  // The belief, the camera, the storyboard's frames, the side view.
  void picture_routes() {
    svr_.Get("/api/belief", [this](const httplib::Request&, httplib::Response& res) {
      service::StateData s = core_->state();
      send(res, 200,
           {{"facts", facts_json(s.facts)},
            {"goal", facts_json(s.goal)},
            {"atomese", s.atomese},
            {"running", running_.load()},
            {"question", execution_.pending().value_or("")}});
    });
    svr_.Get("/api/camera.png", [this](const httplib::Request&, httplib::Response& res) {
      auto img = execution_.last_image();
      std::string png = img ? png_of(*img) : "";
      if (png.empty()) return send(res, 500, {{"error", "no camera image"}});
      res.set_content(png, "image/png");
    });
    svr_.Get("/api/camera", [this](const httplib::Request&, httplib::Response& res) {
      auto img = execution_.last_image();
      std::vector<std::string> report;
      json facts = img ? facts_json(core_->perceive(*img, report)) : json::array();
      json tags = json::array();
      if (img) {
        for (const service::TagData& t : core_->tags(*img)) {
          tags.push_back({{"id", t.id}, {"name", t.name}, {"x", t.x}, {"y", t.y}, {"size", t.size}});
        }
      }
      send(res, 200,
           {{"facts", facts},
            {"report", report},
            {"tags", tags},
            {"width", img ? img->width : 0},
            {"height", img ? img->height : 0}});
    });
    svr_.Get("/api/frames", [this](const httplib::Request&, httplib::Response& res) {
      send(res, 200, {{"count", execution_.frame_count()}});
    });
    svr_.Get(R"(/api/frames/(\d+)\.png)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string n = req.matches[1].str();
      std::size_t k = 0;
      const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), k);
      auto img = ec == std::errc() && end == n.data() + n.size() ? execution_.frame(k) : std::nullopt;
      if (!img) return send(res, 404, {{"error", "no such frame"}});
      res.set_content(png_of(*img), "image/png");
    });
    svr_.Get("/api/side_view.png", [this](const httplib::Request&, httplib::Response& res) {
      int w = 0, h = 0;
      std::vector<unsigned char> rgb;
      if (!core_->side_view(w, h, rgb)) return send(res, 404, {{"error", "the belief is not a world of stacks yet"}});
      pictures::RgbImage image{w, h, std::move(rgb)};
      auto png = pictures::encode_png(image);
      if (!png) return send(res, 500, {{"error", "cannot draw the side view: " + png.error().message}});
      res.set_content(png.value(), "image/png");
    });
  }

  // The event stream (Server-Sent Events), resumed after Last-Event-ID.
  void event_route() {
    svr_.Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
      // Each stream holds a worker for as long as it is open: a few at most,
      // so that the API keeps workers of its own.
      if (streams_.fetch_add(1) >= kMaxEventStreams) {
        streams_.fetch_sub(1);
        return send(res, 503, {{"error", "too many event streams are open (" + std::to_string(kMaxEventStreams) +
                                             "): close one"}});
      }
      long long after = 0;
      if (req.has_header("Last-Event-ID")) after = std::atoll(req.get_header_value("Last-Event-ID").c_str());
      if (req.has_param("after")) after = std::atoll(req.get_param_value("after").c_str());
      res.set_header("Cache-Control", "no-cache");
      res.set_chunked_content_provider("text/event-stream", [this, after](size_t, httplib::DataSink& sink) mutable {
        if (events_.stopping()) return false;
        for (const json& e : events_.since(after, std::chrono::milliseconds(1000))) {
          after = e["id"].get<long long>();
          // The kind as the `event:` field too: addEventListener("step-end", ...) receives it.
          std::string msg = "id: " + std::to_string(after) + "\nevent: " + e["event"].get<std::string>() +
                            "\ndata: " + e.dump() + "\n\n";
          if (!sink.write(msg.data(), msg.size())) return false;
        }
        if (!sink.is_writable()) return false;
        const std::string ping = ": ping\n\n";  // finds closed connections
        return sink.write(ping.data(), ping.size());
      }, [this](bool) { streams_.fetch_sub(1); });
    });
  }

  // The searches, heuristics and aliases a plan request may name (the
  // registry, as `plan --help` lists it).
  void registry_route() {
    svr_.Get("/api/searches", [](const httplib::Request&, httplib::Response& res) {
      json searches = json::array(), heuristics = json::array(), aliases = json::array();
      for (const planner::SearchInfo& s : planner::list_searches()) {
        searches.push_back({{"name", s.name},
                            {"syntax", s.syntax},
                            {"description", s.description},
                            {"optimal", s.properties.optimal},
                            {"anytime", s.properties.anytime},
                            {"takes_heuristic", s.properties.takes_heuristic}});
      }
      for (const planner::HeuristicInfo& h : planner::list_heuristics()) {
        heuristics.push_back(
            {{"name", h.name}, {"description", h.description}, {"admissible", h.properties.admissible}});
      }
      for (const planner::AliasInfo& a : planner::list_aliases()) {
        aliases.push_back({{"name", a.name}, {"search", a.search}, {"purpose", a.purpose}});
      }
      send(res, 200, {{"searches", searches}, {"heuristics", heuristics}, {"aliases", aliases}});
    });
  }

  int listen_until_stopped(const std::string& host, int port, const std::string& listen) {
    // cpp-httplib's default sets SO_REUSEPORT, with which a second server
    // binds the same port and the two split the requests: SO_REUSEADDR only
    // (a restart need not wait for TIME_WAIT), so the second one is refused.
    svr_.set_socket_options([](socket_t sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    });
    // Each answer leaves at once (no Nagle delay against the client's delayed ACK).
    svr_.set_tcp_nodelay(true);
    // Port 0: the one the system picks, which the address printed below gives.
    const int bound = port == 0 ? svr_.bind_to_any_port(host) : (svr_.bind_to_port(host, port) ? port : -1);
    if (bound <= 0) {
      std::cerr << "atomplan: cannot listen on " << listen << " (in use, or not an address of this machine)\n";
      return kExitBadInput;
    }
    const bool loopback = host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
    if (!loopback) {
      std::cerr << "atomplan: warning: " << host << " is not a loopback address: anyone who can reach it may "
                << "drive the robot (the console has no log-in)\n";
    }
    const std::string address =
        (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" + std::to_string(bound);
    svr_.widen_backlog();
    // SIGINT and SIGTERM, taken by one thread (blocked in all the others, which
    // start after this): the event streams end, a run is cancelled, the server stops.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    std::thread stopper([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      if (sig == 0) return;
      events_.stop();
      execution_.set_cancel(true);
      svr_.stop();
    });
    std::cout << "atomplan serve: http://" << address << "/ (the API under /api/; Ctrl-C stops)" << std::endl;
    svr_.listen_after_bind();
    events_.stop();
    execution_.set_cancel(true);
    if (runner_.joinable()) runner_.join();
    if (stopper.joinable()) {
      pthread_kill(stopper.native_handle(), SIGTERM);  // a stop that did not come by signal
      stopper.join();
    }
    return kExitOk;
  }

  std::unique_ptr<service::Core> core_;
  std::unique_ptr<service::Workcell> cell_;
  Events events_;
  WebExecution execution_;
  std::mutex run_m_;
  std::thread runner_;
  std::atomic<bool> running_{false};
  std::string listen_host_;  // --listen's host, a name the Host header may give
  std::map<std::string, httplib::Server::Handler> posts_;
  static constexpr int kMaxEventStreams = 16;  // of the 64 workers
  std::atomic<int> streams_{0};
  WideServer svr_;
};

}  // namespace

int run_serve(const ServeOptions& options) {
  ServeOptions o = options;
  // HOST:PORT, the port all digits (0: one the system picks); an IPv6 host in brackets, [::1]:8080.
  const auto colon = o.listen.rfind(':');
  int port = -1;
  if (colon != std::string::npos && colon + 1 < o.listen.size()) {
    const char* first = o.listen.data() + colon + 1;
    const char* last = o.listen.data() + o.listen.size();
    const auto [end, ec] = std::from_chars(first, last, port);
    if (ec != std::errc() || end != last || *first == '+' || *first == '-') port = -1;
  }
  std::string host = colon == std::string::npos ? std::string() : o.listen.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (colon == std::string::npos || port < 0 || port > 65535 || host.empty() ||
      host.find_first_of(" \t[]") != std::string::npos) {
    std::cerr << "atomplan: --listen wants HOST:PORT, e.g. 127.0.0.1:8080 or [::1]:8080, not '" << o.listen << "'\n";
    return kExitBadInput;
  }
  o.web = data_file(o.web);
  if (!fs::is_regular_file(fs::path(o.web) / "index.html")) {
    std::cerr << "atomplan: no index.html in " << o.web << " (--web)\n";
    return kExitBadInput;
  }
  std::string error;
  service::Config config;
  config.domain = o.domain;
  config.scene = o.example + "/scene.scm";
  config.kb = o.kb.url;
  config.agent = o.kb.agent;
  auto core = service::Core::create(config, error);
  if (!core) {
    std::cerr << "atomplan: " << error << "\n";
    return kExitBadInput;
  }
  auto cell = service::Workcell::create(o.example, o.fault_rate, o.seed, error);
  if (!cell) {
    std::cerr << "atomplan: " << error << "\n";
    return kExitBadInput;
  }
  Console console(std::move(core), std::move(cell));
  return console.serve(host, port, o.listen, o.web);
}

}  // namespace atomplan::cli
