#!/usr/bin/python3
"""Round trips to `atomplan serve` from one HTTP client (urllib, keep-alive off):
tell (a new fact each), plan (the paper's task), and 50 concurrent clients of
100 requests each. Prints a Markdown table; asserts nothing. bench/serve_bench.sh
starts the server.

    serve_bench.py BASE_URL EXAMPLE_DIR
"""
import json
import os
import sys
import threading
import time
import urllib.request

BASE, EXAMPLE = sys.argv[1].rstrip("/"), sys.argv[2]


def call(path, body):
    req = urllib.request.Request(BASE + path, data=json.dumps(body).encode(), method="POST",
                                 headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code


def timed(f, n):
    out = []
    for i in range(n):
        t = time.perf_counter()
        f(i)
        out.append(time.perf_counter() - t)
    return sorted(out)


def row(name, v):
    print(f"| {name} | {v[len(v) // 2] * 1e3:.2f} ms | {v[int(len(v) * 0.99)] * 1e3:.2f} ms |")


call("/api/tell", {"sentence": open(os.path.join(EXAMPLE, "facts.txt")).read()})
goal = open(os.path.join(EXAMPLE, "goal.txt")).read()
call("/api/goal", {"goal": goal})
print("| atomplan serve over the loopback (urllib client) | median | p99 |")
print("|---|---|---|")
row("GET-like: ask a question", timed(lambda i: call("/api/ask", {"question": "Where is SnapRing2?"}), 300))
row("tell, one new fact a sentence (Link Grammar's parse included)",
    timed(lambda i: call("/api/tell", {"sentence": f"Bench{i} is on the workbench."}), 300))
row("plan, the paper's task", timed(lambda i: call("/api/plan", {}), 500))
lat, lock = [], threading.Lock()


def client(c):
    for i in range(100):
        t = time.perf_counter()
        call("/api/tell", {"sentence": f"Load{c}x{i} is on the workbench."})
        with lock:
            lat.append(time.perf_counter() - t)


threads = [threading.Thread(target=client, args=(c,)) for c in range(50)]
t0 = time.time()
for t in threads:
    t.start()
for t in threads:
    t.join()
lat.sort()
row(f"50 concurrent clients x 100 tells ({time.time() - t0:.1f} s in all)", lat)
