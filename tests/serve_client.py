#!/usr/bin/python3
"""A real HTTP client of `atomplan serve` (urllib): the API, its refusals, the
events, an execution with faults, and a load of 50 concurrent clients.
Prints a line per check; exits 1 if any fails.

    serve_client.py BASE_URL EXAMPLE_DIR
"""
import http.client
import json
import os
import sys
import threading
import time
import urllib.error
import urllib.request

BASE = sys.argv[1].rstrip("/")
EXAMPLE = sys.argv[2]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def call(method, path, body=None, raw=None, headers=None):
    data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
    req = urllib.request.Request(BASE + path, data=data, method=method,
                                 headers=headers if headers is not None else {"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status, json.loads(r.read() or b"{}")
    except urllib.error.HTTPError as e:
        text = e.read()
        try:
            return e.code, json.loads(text)
        except ValueError:
            return e.code, {"raw": text.decode(errors="replace")}


class EventReader(threading.Thread):
    """Follows /api/events (Server-Sent Events), keeping each event with the time it came."""

    def __init__(self):
        super().__init__(daemon=True)
        self.events = []
        self.kinds = []  # the streams' `event:` fields, in order
        self.lock = threading.Lock()
        self.start()

    def run(self):
        with urllib.request.urlopen(BASE + "/api/events", timeout=600) as r:
            for line in r:
                line = line.decode().rstrip("\n")
                if line.startswith("event: "):
                    with self.lock:
                        self.kinds.append(line[7:])
                if line.startswith("data: "):
                    with self.lock:
                        self.events.append((time.time(), json.loads(line[6:])))

    def wait_for(self, pred, timeout):
        end = time.time() + timeout
        while time.time() < end:
            with self.lock:
                for t, e in self.events:
                    if pred(e):
                        return e
            time.sleep(0.02)
        return None


def main():
    events = EventReader()
    facts = open(os.path.join(EXAMPLE, "facts.txt")).read()
    goal = open(os.path.join(EXAMPLE, "goal.txt")).read()
    # The registry the plan requests name: the public lists, as plan --help gives them.
    st, b = call("GET", "/api/searches")
    check("the searches listed", st == 200 and [s["name"] for s in b["searches"]][:3] == ["bfs", "paper", "astar"]
          and any(a["name"] == "optimal" and a["search"] == "astar(lmcut())" for a in b["aliases"])
          and any(h["name"] == "lmcut" and h["admissible"] for h in b["heuristics"]), b)
    st, b = call("POST", "/api/tell", {"sentence": facts})
    check("tell the paper's facts", st == 200 and b["understood"], b)
    check("events: the belief changed", events.wait_for(lambda e: e["event"] == "belief" and any(f == ["on", "SnapRing1", "SnapRing2"] for f in e["facts"]), 5) is not None)
    with events.lock:
        check("events: each with its kind in the `event:` field", "told" in events.kinds and "belief" in events.kinds
              and len(events.kinds) == len(events.events), (events.kinds[:5], len(events.events)))
    before = call("GET", "/api/belief")[1]
    # Refusals: a 4xx with a message, and nothing changed.
    for name, raw, code, words in [
        ("bad JSON", b"{not json", 400, "JSON object"),
        ("unknown field", json.dumps({"sentense": "x"}).encode(), 400, "unknown field 'sentense'"),
        ("a field of the wrong type", json.dumps({"sentence": 3}).encode(), 400, "must be a string"),
        ("a sentence not understood", json.dumps({"sentence": "Flurble the wug."}).encode(), 422, "did not understand"),
        ("a contradiction", json.dumps({"sentence": "SnapRing1 is on the YellowBin."}).encode(), 422, "contradicts"),
        ("a request too large", json.dumps({"sentence": "x" * 100000}).encode(), 413, "too large"),
    ]:
        st, b = call("POST", "/api/tell", raw=raw)
        check("refused: " + name, st == code and words in json.dumps(b), (st, b))
    check("refusals changed nothing", call("GET", "/api/belief")[1]["facts"] == before["facts"])
    # What an event keeps of a long input is bounded (every page that joins later receives it).
    call("POST", "/api/tell", {"sentence": "Flurble " * 8000})
    told = events.wait_for(lambda e: e["event"] == "told" and "bytes)" in e["text"], 5)
    check("events: a long input kept as an excerpt", told is not None and len(json.dumps(told)) < 3000,
          len(json.dumps(told)) if told else None)
    # The server's rules: what a page of another site, or a rebound DNS name, can send is refused.
    goal_before = call("GET", "/api/belief")[1]["goal"]
    for name, path, headers, code in [
        ("a text/plain POST (no CORS preflight)", "/api/goal", {"Content-Type": "text/plain"}, 415),
        ("a POST from another origin", "/api/goal", {"Content-Type": "application/json", "Origin": "http://evil.example"}, 403),
        ("a form POST", "/api/execute", {"Content-Type": "application/x-www-form-urlencoded"}, 415),
        ("a gzip body", "/api/goal", {"Content-Type": "application/json", "Content-Encoding": "gzip"}, 415),
    ]:
        st, b = call("POST", path, raw=json.dumps({"goal": "Put SnapRing1 on the workbench."}).encode(), headers=headers)
        check("refused: " + name, st == code and b.get("error"), (st, b))
    st, b = call("GET", "/api/belief", headers={"Host": "attacker.example:80"})
    check("refused: a Host that names another server (DNS rebinding)", st == 403 and "facts" not in b, (st, b))
    st, b = call("GET", "/api/belief", headers={"Host": "localhost:" + BASE.rsplit(":", 1)[1]})
    check("localhost is this server", st == 200 and "facts" in b, (st, b))
    check("the rules' refusals changed nothing", call("GET", "/api/belief")[1]["goal"] == goal_before
          and call("GET", "/api/belief")[1]["facts"] == before["facts"])
    st, b = call("GET", "/api/camera")
    check("the camera's tags, named", st == 200 and {"SnapRing1", "RecirculatingBallSleeve"} <= {t["name"] for t in b["tags"]}, b.get("tags"))
    # A POST with no body and no Content-Length (curl -X POST) reaches its route.
    host, port = BASE.split("//")[1].rsplit(":", 1)
    conn = http.client.HTTPConnection(host, int(port), timeout=30)
    conn.putrequest("POST", "/api/cancel")
    conn.endheaders()
    r = conn.getresponse()
    check("a bodyless POST without Content-Length reaches its route (cancel: nothing is running)",
          r.status == 409 and "nothing is running" in json.loads(r.read() or b"{}").get("error", ""), r.status)
    conn.close()
    st, b = call("GET", "/api/frames/99999999999999999999999.png")
    check("a frame number past any count is a 404", st == 404 and "no such frame" in b.get("error", ""), (st, b))
    st, b = call("GET", "/api/nothing")
    check("an unknown path is a 404 with a message", st == 404 and "no such request" in b.get("error", ""), (st, b))
    st, b = call("POST", "/api/ask", {"question": "Where is SnapRing2?"})
    check("ask where SnapRing2 is", st == 200 and "in the red bin" in b["answer"], b)
    st, b = call("POST", "/api/goal", {"goal": goal})
    check("set the goal", st == 200 and len(b["goal"]) == 5, b)
    st, b = call("POST", "/api/plan", {})
    check("plan the paper's task", st == 200 and b["solved"] and len(b["steps"]) == 10, b)
    check("plan: each step in English", st == 200 and b["steps"][0]["english"] == "Take SnapRing1 off SnapRing2."
          and any(s["english"] == "Take SnapRing2 out of the red bin." for s in b["steps"]), b)
    st, b = call("POST", "/api/tell", {"sentence": "Why did you unstack SnapRing1?"})
    check("why: a step of the last plan explained by its causal links", st == 200
          and b["replies"] == ["Step 1, Take SnapRing1 off SnapRing2. To clear SnapRing2, which must go on BearingSleeve2."], (st, b))
    st, b = call("POST", "/api/plan", {"goal": "Put SnapRing1 on the workbench and then put SnapRing1 on BearingSleeve2."})
    acts = [(s["action"], s["args"]) for s in b.get("steps", [])]
    check("plan: an ordered goal's steps in turn (the workbench first, then the sleeve)",
          st == 200 and b["solved"] and ("place", ["SnapRing1", "workbench"]) in acts
          and acts[-1] == ("stack", ["SnapRing1", "BearingSleeve2"])
          and acts.index(("place", ["SnapRing1", "workbench"])) < len(acts) - 1, (st, acts))
    st, b = call("POST", "/api/plan", {"goal": '(cog-execute! (Get (And (Present (Variable "$a")) (Present (Variable "$b"))))) '
                                               '(Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "workbench")))'})
    check("a goal is atoms: a query in it is refused, not run", st == 400 and "not run here" in json.dumps(b)
          and b.get("seconds", 9) < 1, (st, b))
    st, b = call("POST", "/api/plan", {"goal": "Put Gear9 on the workbench."})
    check("an impossible goal is a 422 with its reason", st == 422 and "unknown-object" in b["reason_kinds"], (st, b))
    st, b = call("POST", "/api/tell", {"sentence": "Why not?"})
    check("why not: what blocked the last plan", st == 200 and b["replies"][0].startswith("Because ")
          and "Gear9" in b["replies"][0], (st, b))
    for limit, words in [("5", "must be a number"), (1e10, "from 0 to 600"), (-1, "from 0 to 600")]:
        st, b = call("POST", "/api/plan", {"time_limit": limit})
        check(f"a time_limit of {limit!r} is a 400 naming the field", st == 400 and words in b.get("error", ""), (st, b))
    st, b = call("POST", "/api/plan", {"search": "nonsense(("})
    check("a bad search is a 400", st == 400 and b["status"] == "bad request", (st, b))
    st, b = call("POST", "/api/tell", {"sentence": "Gear7 is on the workbench."})
    st, b = call("POST", "/api/undo", {})
    check("undo", st == 200 and not any("Gear7" in f for f in call("GET", "/api/belief")[1]["facts"]), b)
    st, b = call("POST", "/api/answer", {"answer": "Yes."})
    check("an answer nobody asked for is a 409", st == 409, (st, b))

    # An execution with faults: the robot asks what the camera cannot see.
    call("POST", "/api/reset", {})
    check("reset forgets everything", call("GET", "/api/belief")[1]["facts"] == [])
    st, b = call("POST", "/api/goal", {"goal": goal})
    answers = [s.strip() + "." for s in open(os.path.join(EXAMPLE, "answers.txt")).read().split(".") if s.strip()]
    seen_questions = set()
    def run_to_end(first_event):
        """Answers the robot's questions until the run that began after event `first_event` ends."""
        deadline = time.time() + 180
        end = None
        while time.time() < deadline and end is None:
            q = events.wait_for(lambda e: e["event"] == "question" and e["id"] not in seen_questions, 0.2)
            if q:
                seen_questions.add(q["id"])
                name = q["text"].replace("Where is ", "").replace("What is under ", "").rstrip("?")
                call("POST", "/api/answer", {"answer": next((a for a in answers if name in a), "I do not know.")})
            with events.lock:
                end = next((e for _, e in events.events[first_event:] if e["event"] == "run-end"), None)
        return end

    st, b = call("POST", "/api/execute", {})
    check("execute starts", st == 202, (st, b))
    st, b = call("POST", "/api/execute", {})
    check("a second execute while running is a 409", st == 409, (st, b))
    end = run_to_end(0)
    check("the run ends with the goal reached", end is not None and end["reached"], end)
    with events.lock:
        got = list(events.events)
    kinds = [e["event"] for _, e in got]
    check("events: questions, camera lines, steps", "question" in kinds and "camera" in kinds and "step-start" in kinds and "step-end" in kinds, kinds[:30])
    starts = [e for _, e in got if e["event"] == "step-start"]
    check("events: each step in English", starts and all(e["step"]["english"].endswith(".") for e in starts), starts[:2])
    failed = [e for _, e in got if e["event"] == "step-end" and not e["ok"]]
    check("events: faults are seen and replanned", not failed or "replan" in kinds, (len(failed), kinds.count("replan")))
    lags = [t - e["time"] for t, e in got if e["event"] == "step-end"]
    lags.sort()
    check("a step's end reaches the client within 50 ms (median)", lags and lags[len(lags) // 2] < 0.05, lags[:5])
    print(f"     step-end event lag: median {lags[len(lags) // 2] * 1000:.1f} ms, max {lags[-1] * 1000:.1f} ms over {len(lags)} steps", flush=True)

    # An ordered goal executed: each part reached in turn, from where the one before left the cell.
    first = len(got)
    st, b = call("POST", "/api/execute", {"goal": "Put SnapRing2 on the workbench. Then put SnapRing2 on BearingSleeve2."})
    check("execute an ordered goal starts", st == 202, (st, b))
    end = run_to_end(first)
    check("the ordered run ends with its last part reached", end is not None and end["reached"], end)
    with events.lock:
        run = [e for _, e in events.events[first:]]
    texts = [e.get("text", "") for e in run]
    part1 = next((i for i, t in enumerate(texts) if t.startswith("Part 1 of 2 of the goal: on(SnapRing2, workbench)")), None)
    part2 = next((i for i, t in enumerate(texts) if t.startswith("Part 2 of 2 of the goal:")), None)
    done = [(i, e["step"]["action"], e["step"]["args"]) for i, e in enumerate(run)
            if e["event"] == "step-end" and e.get("ok") and "step" in e]
    check("ordered: part 1, its steps, then part 2 and its steps",
          part1 is not None and part2 is not None and part1 < part2
          and any(part1 < i < part2 and a == "place" and args == ["SnapRing2", "workbench"] for i, a, args in done)
          and any(i > part2 and a == "stack" and args == ["SnapRing2", "BearingSleeve2"] for i, a, args in done),
          (part1, part2, done))
    check("ordered: the belief ends with SnapRing2 on BearingSleeve2",
          ["on", "SnapRing2", "BearingSleeve2"] in call("GET", "/api/belief")[1]["facts"])

    # Event streams are capped: many open ones get 503, and the API keeps answering.
    host, port = BASE.split("//")[1].rsplit(":", 1)
    streams, statuses = [], []
    for _ in range(20):
        c = http.client.HTTPConnection(host, int(port), timeout=10)
        c.request("GET", "/api/events")
        statuses.append(c.getresponse().status)
        streams.append(c)
    t = time.time()
    st, b = call("GET", "/api/belief")
    check("event streams past the cap get 503, the API still answers at once",
          503 in statuses and statuses.count(200) >= 10 and st == 200 and time.time() - t < 1, (statuses, st))
    for c in streams:
        c.close()
    time.sleep(1.5)  # each closed stream notices at its next ping
    c = http.client.HTTPConnection(host, int(port), timeout=10)
    c.request("GET", "/api/events")
    check("a stream closed frees its place", c.getresponse().status == 200)
    c.close()

    # Load: 50 concurrent clients, 100 requests each; no error, no lost sentence.
    call("POST", "/api/reset", {})
    errors, latencies, lock = [], [], threading.Lock()
    resets = [0]

    def once(path, body):
        # A connection reset is counted (and fails the test: the server's
        # accept queue is widened past the library's 5), and retried once so
        # that the other checks still run; telling a fact again is harmless.
        for attempt in (1, 2):
            try:
                return call("POST", path, body)
            except (ConnectionResetError, urllib.error.URLError):
                with lock:
                    resets[0] += 1
                if attempt == 2:
                    return 0, {}

    def client(c):
        for i in range(100):
            t = time.perf_counter()
            if i % 2 == 0:
                st, b = once("/api/tell", {"sentence": f"Load{c}x{i} is on the workbench."})
                ok = st == 200 and b["understood"]
            else:
                st, b = once("/api/ask", {"question": f"Where is Load{c}x{i - 1}?"})
                ok = st == 200 and "workbench" in b["answer"]
            with lock:
                latencies.append(time.perf_counter() - t)
                if not ok:
                    errors.append((c, i, st, b))

    t0 = time.time()
    threads = [threading.Thread(target=client, args=(c,)) for c in range(50)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    took = time.time() - t0
    facts = call("GET", "/api/belief")[1]["facts"]
    kept = sum(1 for f in facts if f[0] == "on" and f[1].startswith("Load"))
    latencies.sort()
    check("load: 5,000 requests from 50 clients, no error", not errors and len(latencies) == 5000, errors[:3])
    check("load: no sentence lost", kept == 2500, kept)
    check("load: bounded in time", took < 300, took)
    check("load: no connection reset", resets[0] == 0, resets[0])
    print(f"     load: {took:.1f} s, p50 {latencies[len(latencies) // 2] * 1000:.1f} ms, p99 {latencies[int(len(latencies) * 0.99)] * 1000:.1f} ms", flush=True)
    finish()


if __name__ == "__main__":
    main()
