#!/usr/bin/python3
"""Generates the C++ headers and Python modules of atomplan_msgs with Debian's
genmsg, gencpp, genpy and actionlib_msgs' genaction, without catkin.

    generate_messages.py SOURCE_DIR OUT_DIR

SOURCE_DIR holds msg/, srv/ and action/. OUT_DIR receives include/atomplan_msgs/*.h
and python/atomplan_msgs/{msg,srv}. Debian ships the messages atomplan_msgs
uses (std_msgs/Header, actionlib_msgs/GoalID and GoalStatus) as C++ headers
only; their definitions, which the generators need for the MD5 sums, are read
from those headers (each carries its full definition).
"""
import ast
import os
import re
import subprocess
import sys

PKG = "atomplan_msgs"
DEPS = {"std_msgs": ["Header"], "actionlib_msgs": ["GoalID", "GoalStatus"]}
PY = "/usr/bin/python3"


def definition_from_header(pkg, name):
    path = f"/usr/include/{pkg}/{name}.h"
    text = open(path).read()
    m = re.search(r"struct Definition< ::%s::%s_<ContainerAllocator> >\s*\{\s*static const char\* value\(\)\s*\{\s*return (.*?);\s*\}" % (pkg, name), text, re.S)
    if not m:
        sys.exit(f"generate_messages: no definition in {path}")
    literal = "".join(ast.literal_eval(piece) for piece in re.findall(r'"(?:[^"\\]|\\.)*"', m.group(1)))
    return literal.split("\n" + "=" * 80 + "\n")[0]


def run(*args):
    r = subprocess.run([PY, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"generate_messages: {' '.join(args)}:\n{r.stdout}{r.stderr}")


def main():
    src, out = sys.argv[1], sys.argv[2]
    deps = os.path.join(out, "deps")
    for pkg, names in DEPS.items():
        os.makedirs(os.path.join(deps, pkg), exist_ok=True)
        for name in names:
            with open(os.path.join(deps, pkg, name + ".msg"), "w") as f:
                f.write(definition_from_header(pkg, name))
    msg_dirs = [os.path.join(src, "msg"), os.path.join(out, "action_msg")]
    os.makedirs(msg_dirs[1], exist_ok=True)
    for a in sorted(os.listdir(os.path.join(src, "action"))):
        run("/usr/lib/actionlib_msgs/genaction.py", "-o", msg_dirs[1], os.path.join(src, "action", a))
    includes = []
    for d in msg_dirs:
        includes += ["-I", f"{PKG}:{d}"]
    for pkg in DEPS:
        includes += ["-I", f"{pkg}:{os.path.join(deps, pkg)}"]
    cpp = os.path.join(out, "include", PKG)
    py = os.path.join(out, "python", PKG)
    os.makedirs(cpp, exist_ok=True)
    files = [os.path.join(d, f) for d in msg_dirs for f in sorted(os.listdir(d)) if f.endswith(".msg")]
    srvs = [os.path.join(src, "srv", f) for f in sorted(os.listdir(os.path.join(src, "srv")))]
    for f in files + srvs:
        run("/usr/lib/gencpp/gen_cpp.py", f, "-p", PKG, "-o", cpp, "-e", "/usr/share/gencpp", *includes)
    for kind, gen, items in (("msg", "/usr/lib/genpy/genmsg_py.py", files), ("srv", "/usr/lib/genpy/gensrv_py.py", srvs)):
        d = os.path.join(py, kind)
        os.makedirs(d, exist_ok=True)
        for f in items:
            run(gen, f, "-p", PKG, "-o", d, *includes)
        run(gen, "--initpy", "-p", PKG, "-o", d)
    open(os.path.join(py, "__init__.py"), "w").close()
    open(os.path.join(out, "stamp"), "w").write("generated\n")


if __name__ == "__main__":
    main()
