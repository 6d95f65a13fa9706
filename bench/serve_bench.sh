#!/usr/bin/env bash
# Starts `atomplan serve` on loopback, runs bench/serve_bench.py, stops it.   bench/serve_bench.sh ATOMPLAN
set -u
bin=$1
src=$(cd "$(dirname "$0")/.." && pwd)
port=$((20000 + RANDOM % 40000))
"$bin" serve --listen "127.0.0.1:$port" >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null' EXIT
sleep 1.5
/usr/bin/python3 "$src/bench/serve_bench.py" "http://127.0.0.1:$port" "$src/examples/paper-assembly"
