#!/usr/bin/env python3
"""Converts an IPC-2000 4-operator blocks-world problem (PDDL) into an atomplan
problem for domains/manipulation.scm: the table becomes the fixed surface
"table", (ontable x) becomes on(x, table), pick-up/put-down become
pickup/place on the table. Optimal plan lengths are unchanged.

usage: blocks_to_atomese.py PROBLEM.pddl > PROBLEM.scm"""
import re
import sys


def sections(text):
    text = re.sub(r";[^\n]*", "", text).lower()
    def grab(key):
        m = re.search(r"\(:" + key + r"\b(.*?)\)\s*\(:", text + "(:", re.S)
        return m.group(1) if m else ""
    objects = grab("objects").split()
    init = re.findall(r"\(([a-z-]+)((?:\s+[a-z0-9-]+)*)\)", grab("init"))
    goal_text = text[text.index("(:goal"):]
    goal = re.findall(r"\((on|ontable|clear)((?:\s+[a-z0-9-]+)+)\)", goal_text)
    return objects, init, goal


def fact(pred, args):
    a = args.split()
    c = lambda x: f'(Concept "{x}")'
    if pred == "on":
        return f'(Evaluation (Predicate "on") (List {c(a[0])} {c(a[1])}))'
    if pred == "ontable":
        return f'(Evaluation (Predicate "on") (List {c(a[0])} (Concept "table")))'
    if pred == "clear":
        return f'(Evaluation (Predicate "clear") {c(a[0])})'
    if pred == "handempty":
        return '(Evaluation (Predicate "hand-free") (Concept "robot"))'
    if pred == "holding":
        return f'(Evaluation (Predicate "in-hand") {c(a[0])})'
    raise SystemExit(f"unsupported fact ({pred}{args})")


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    objects, init, goal = sections(open(sys.argv[1]).read())
    print(f"; converted from {sys.argv[1].split('/')[-1]} by bench/blocks_to_atomese.py")
    print('(Inheritance (Concept "robot") (Concept "robot"))')
    print('(Inheritance (Concept "table") (Concept "fixed-object"))')
    for o in objects:
        print(f'(Inheritance (Concept "{o}") (Concept "object"))')
    for pred, args in init:
        print(fact(pred, args))
    print('(DefineLink (DefinedPredicate "goal") (And')
    for pred, args in goal:
        print("  " + fact(pred, args))
    print("))")


main()
