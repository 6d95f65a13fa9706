#!/usr/bin/env bash
# Installs exactly what atomplan's build, tests and benchmarks need on Debian 12.
# Idempotent: packages already present are not touched and apt is not even asked.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config lld
  libcli11-dev nlohmann-json3-dev libabsl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liblink-grammar-dev link-grammar-dictionaries-en libedit-dev
  libapriltag-dev libcairo2-dev
  libsqlite3-dev libpq-dev   # the persistent knowledge base (--kb)
  libcpp-httplib-dev         # atomplan serve
  chromium chromium-driver python3-selenium   # its browser tests (headless Chromium)
  postgresql sqlite3         # its tests: a real PostgreSQL server, and sqlite3 to edit a store by hand
  groff-base                 # its test that the man page renders
  libroscpp-dev libactionlib-dev libstd-msgs-dev libsensor-msgs-dev   # the ROS 1 nodes
  ros-message-generation catkin python3-rospy python3-actionlib python3-sensor-msgs python3-std-msgs   # messages, rospy
  python3-roslaunch rosbash python3-rosnode python3-rostopic python3-rosservice   # roscore, roslaunch
  clang libclang-rt-14-dev   # the fuzz targets (libFuzzer), make fuzz
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
