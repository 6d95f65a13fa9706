#!/usr/bin/env python3
"""The modules point one way: each may include only the modules below it.

    layers_test.py SOURCE_DIR

A module is a folder of src/ (the planner's subsystems each one: planner/task,
planner/grounding, ...; planner itself holds plan()); include/atomplan is the
public interface, which every module may include and which includes nothing
but itself and the standard library. The order below is the architecture's
(docs/architecture.md). Prints each include that breaks it, as FILE:LINE, and
exits 1 if there is one.
"""
import os
import re
import sys

LAYERS = [
    "util", "atomspace", "atomese", "query",
    "planner/task", "planner/grounding", "planner/analysis", "planner/landmarks", "planner/heuristics",
    "planner/search", "planner",
    "pddl", "api", "facts", "persist", "language", "world", "perception", "pictures", "robot", "service", "cli",
]
RANK = {m: i for i, m in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def module_of(path):
    """The module a file under src/ belongs to: its folder."""
    return os.path.dirname(path)


def main():
    root = sys.argv[1]
    problems = []
    checked = 0
    for base in ("src", "include"):
        for folder, _, files in os.walk(os.path.join(root, base)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, os.path.join(root, base))
                public = base == "include"
                mod = "atomplan" if public else module_of(rel)
                if not public and mod not in RANK:
                    problems.append(f"{base}/{rel}:1: module '{mod}' is not in the layer list")
                    continue
                with open(path, encoding="utf-8") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        checked += 1
                        target = m.group(1)
                        where = f"{base}/{rel}:{lineno}"
                        if target.startswith("atomplan/"):
                            if not os.path.exists(os.path.join(root, "include", target)):
                                problems.append(f"{where}: {target} is no public header")
                            continue
                        if public:
                            problems.append(f"{where}: a public header includes the internal {target}")
                            continue
                        if not os.path.exists(os.path.join(root, "src", target)):
                            problems.append(f"{where}: {target} is not a file of src/ (write the module's path)")
                            continue
                        dep = module_of(target)
                        if dep == mod:
                            continue
                        if dep not in RANK:
                            problems.append(f"{where}: {target} is in '{dep}', which is not in the layer list")
                        elif RANK[dep] > RANK[mod]:
                            problems.append(f"{where}: {mod} includes {target}, of {dep}, a module above it")
    for p in problems:
        print(p)
    print(f"{checked} includes checked, {len(problems)} against the layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
