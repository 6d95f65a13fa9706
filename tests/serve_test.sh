#!/usr/bin/env bash
# atomplan serve end to end: usage: serve_test.sh ATOMPLAN SOURCE_DIR [ARTEFACT_DIR]
# Starts the real server on loopback and a free port, drives its API with a
# real HTTP client and its page with headless Chromium (Selenium), and stops it.
set -u
bin=$1; src=$2; artefacts=${3:-$(pwd)/test-artefacts}
tmp=$(mktemp -d)
pid=
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
if "$bin" serve --help 2>&1 | grep -q "component, which is not available"; then
  echo "skipped: this build has no perception component"; exit 77
fi
start() {  # start ARGS...: the server on a free port; sets $url
  local attempt
  for attempt in 1 2 3 4 5; do
    port=$((20000 + RANDOM % 40000))
    "$bin" serve --listen "127.0.0.1:$port" "$@" >"$tmp/serve.log" 2>&1 &
    pid=$!
    for _ in $(seq 1 100); do
      if grep -q "atomplan serve: http" "$tmp/serve.log"; then url="http://127.0.0.1:$port"; return 0; fi
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.05
    done
    wait "$pid" 2>/dev/null; pid=
  done
  echo "FAIL the server did not start:"; cat "$tmp/serve.log"; return 1
}
stop() { kill "$pid" 2>/dev/null; wait "$pid"; local rc=$?; pid=; return $rc; }
rc=0
start --fault-rate 0.3 --seed 3 || exit 1
/usr/bin/python3 "$src/tests/serve_client.py" "$url" "$src/examples/paper-assembly" || rc=1
# A second server on the same port is refused (exit 2), and the first keeps serving.
timeout 20 "$bin" serve --listen "127.0.0.1:$port" >"$tmp/second.log" 2>&1; second=$?
if [ "$second" -eq 2 ] && grep -q "cannot listen" "$tmp/second.log"; then echo "ok   a second server on the port is refused (exit 2)"
else echo "FAIL a second server on the port exited $second:"; cat "$tmp/second.log"; rc=1; fi
if /usr/bin/python3 -c "import sys, urllib.request; urllib.request.urlopen(sys.argv[1] + '/api/belief', timeout=10)" "$url"; then
  echo "ok   the first server still answers"; else echo "FAIL the first server stopped answering"; rc=1; fi
stop; code=$?
if [ "$code" -eq 0 ]; then echo "ok   SIGTERM stops the server (exit 0)"; else echo "FAIL the server exited $code on SIGTERM"; rc=1; fi
for bad in 127.0.0.1:notaport 127.0.0.1:18801abc "127.0.0.1: 18806" 127.0.0.1:+80 :8080 127.0.0.1:70000; do
  if "$bin" serve --listen "$bad" >"$tmp/o" 2>&1; then echo "FAIL a bad --listen '$bad'"; rc=1
  elif grep -q "wants HOST:PORT" "$tmp/o"; then echo "ok   a bad --listen '$bad' is refused"; else echo "FAIL '$bad': $(cat "$tmp/o")"; rc=1; fi
done
# Port 0: the port the system picked is printed; a non-loopback address is served with a warning.
timeout 5 "$bin" serve --listen 127.0.0.1:0 >"$tmp/zero.log" 2>&1
if grep -Eq "http://127\.0\.0\.1:[1-9][0-9]*/" "$tmp/zero.log"; then echo "ok   --listen :0 prints the bound port"
else echo "FAIL --listen :0 printed: $(cat "$tmp/zero.log")"; rc=1; fi
timeout 5 "$bin" serve --listen 0.0.0.0:0 >"$tmp/any.log" 2>&1
if grep -q "warning: 0.0.0.0 is not a loopback address" "$tmp/any.log"; then echo "ok   every interface: a warning"
else echo "FAIL no warning for 0.0.0.0: $(cat "$tmp/any.log")"; rc=1; fi

if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ] && /usr/bin/python3 -c "import selenium" 2>/dev/null; then
  mkdir -p "$artefacts"
  start --fault-rate 0.3 --seed 5 || exit 1
  /usr/bin/python3 "$src/tests/serve_browser.py" "$url" "$src/examples/paper-assembly" "$artefacts" || rc=1
  stop
else
  echo "FAIL no headless Chromium (apt install chromium chromium-driver python3-selenium)"; rc=1
fi
exit $rc
