#!/usr/bin/env bash
# Starts or stops a real PostgreSQL server for a test, in a folder of its
# own, on loopback and a free port:
#   tests/postgres.sh start DIR   -> prints the server's URL (postgresql://...)
#   tests/postgres.sh stop DIR
# As root (CI) the server runs as the `postgres` user that Debian's package
# makes, since PostgreSQL refuses to run as root. Exit 77 when no server is
# installed (scripts/install-deps.sh installs it).
set -euo pipefail
action=${1:?start or stop}
dir=${2:?a folder}
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1 || true)
if [ -z "$bin" ] || [ ! -x "$bin/pg_ctl" ]; then
  echo "postgres.sh: no PostgreSQL server (apt install postgresql)" >&2
  exit 77
fi
as_owner=()
if [ "$(id -u)" -eq 0 ]; then as_owner=(runuser -u postgres --); fi

case "$action" in
  start)
    mkdir -p "$dir"
    # The server's own folder, which its user can reach whatever DIR's modes.
    data=$(mktemp -d /tmp/atomplan-pg.XXXXXX)
    echo "$data" >"$dir/datadir"
    if [ "$(id -u)" -eq 0 ]; then chown postgres "$data"; fi
    "${as_owner[@]}" "$bin/initdb" -D "$data/data" -U atomplan --auth=trust -E UTF8 --no-sync >"$dir/initdb.log" 2>&1 \
      || { cat "$dir/initdb.log" >&2; exit 1; }
    # A random port; another one if it is taken.
    started=0
    for attempt in 1 2 3 4 5 6 7 8; do
      port=$((20000 + RANDOM % 40000))
      if "${as_owner[@]}" "$bin/pg_ctl" -D "$data/data" -l "$data/server.log" -w -t 60 \
          -o "-c listen_addresses=127.0.0.1 -p $port -k $data -c fsync=off -c max_connections=40" start >/dev/null; then
        started=1
        break
      fi
    done
    if [ "$started" -ne 1 ]; then cat "$data/server.log" >&2; exit 1; fi
    echo "$port" >"$dir/port"
    "${as_owner[@]}" "$bin/createdb" -h 127.0.0.1 -p "$port" -U atomplan atomplan_test
    echo "postgresql://atomplan@127.0.0.1:$port/atomplan_test"
    ;;
  stop)
    data=$(cat "$dir/datadir" 2>/dev/null || true)
    if [ -n "$data" ] && [ -f "$data/data/postmaster.pid" ]; then
      "${as_owner[@]}" "$bin/pg_ctl" -D "$data/data" -m immediate -w stop >/dev/null 2>&1 || true
    fi
    if [ -n "$data" ]; then rm -rf "$data"; fi
    rm -rf "$dir"
    ;;
  *) echo "postgres.sh: start or stop" >&2; exit 2 ;;
esac
