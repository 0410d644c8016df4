#!/usr/bin/env python3
"""The layering check (ARCHITECTURE.md), run by ctest as Architecture.Layers.

  python3 tools/check_layers.py --source DIR --layers BUILD/planner-layers.txt
  python3 tools/check_layers.py --self-test

Fails (exit 1, one line per violation) when
  - a planner folder includes a planner folder it does not declare in planner/*/CMakeLists.txt
    (bulldozer_planner_library(... DEPENDS ...), written to planner-layers.txt at configure time),
  - the planner's declared folder graph has a cycle,
  - the folders of widgets/ (or of transport/, app/) include each other in a cycle,
  - a library includes one above it (planner < transport < widgets < app) or the tests.
"""
import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
RANK = {"planner": 0, "transport": 1, "widgets": 2, "app": 3}


def includes(root, top):
    """(source file, its folder under top, the included path) for every quoted include."""
    base = os.path.join(root, top)
    for directory, _, files in os.walk(base):
        for name in sorted(files):
            if not name.endswith((".h", ".cpp")):
                continue
            path = os.path.join(directory, name)
            rel = os.path.relpath(path, root)
            parts = rel.split(os.sep)
            folder = parts[1] if len(parts) > 2 else ""
            with open(path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    m = INCLUDE.match(line)
                    if m:
                        yield rel, folder, m.group(1)


def find_cycle(graph):
    """One cycle of the directed graph {node: set(nodes)} as a list, or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if state.get(nxt) is None:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if state.get(node) is None:
            found = visit(node)
            if found:
                return found
    return None


def read_layers(path):
    layers = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            name, _, deps = line.partition(":")
            layers[name.split("/", 1)[1]] = set(deps.replace(";", " ").split())
    return layers


def check(root, layers):
    problems = []
    # The libraries' order, and no library includes the tests.
    for top in RANK:
        for rel, _, inc in includes(root, top):
            head = inc.split("/", 1)[0]
            if head == "tests":
                problems.append(f"{rel}: includes the tests ({inc})")
            elif head in RANK and RANK[head] > RANK[top]:
                problems.append(f"{rel}: {top}/ may not include {head}/ ({inc})")
    # The planner: every include across folders is a declared dependency; the declarations form no cycle.
    if layers is not None:
        for rel, folder, inc in includes(root, "planner"):
            parts = inc.split("/")
            if parts[0] != "planner" or len(parts) < 3 or parts[1] == folder or not folder:
                continue
            if folder not in layers:
                problems.append(f"{rel}: planner/{folder} is not a library in planner/CMakeLists.txt")
            elif parts[1] not in layers[folder]:
                problems.append(f"{rel}: planner/{folder} includes planner/{parts[1]} ({inc}) "
                                f"but does not declare it (DEPENDS in planner/{folder}/CMakeLists.txt)")
        cycle = find_cycle(layers)
        if cycle:
            problems.append("planner/: the declared folders form a cycle: " + " -> ".join(cycle))
    # The other libraries: their folders' include graph has no cycle.
    for top in ("transport", "widgets", "app"):
        graph = {}
        for rel, folder, inc in includes(root, top):
            parts = inc.split("/")
            if parts[0] == top and len(parts) >= 3 and folder and parts[1] != folder:
                graph.setdefault(folder, set()).add(parts[1])
        cycle = find_cycle(graph)
        if cycle:
            problems.append(f"{top}/: the folders include each other in a cycle: " + " -> ".join(cycle))
    return problems


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def self_test():
    """The check fails on each kind of violation it claims to find, and passes a clean tree."""
    with tempfile.TemporaryDirectory() as root:
        write(f"{root}/planner/core/a.h", "#pragma once\n")
        write(f"{root}/planner/map/b.h", '#include "planner/core/a.h"\n')
        write(f"{root}/widgets/x/x.h", '#include "planner/map/b.h"\n')
        write(f"{root}/widgets/y/y.h", '#include "widgets/x/x.h"\n')
        layers = {"core": set(), "map": {"core"}}
        clean = check(root, layers)
        assert clean == [], clean
        write(f"{root}/planner/core/c.h", '#include "planner/map/b.h"\n')
        assert any("does not declare" in p for p in check(root, layers))
        assert any("cycle" in p for p in check(root, {"core": {"map"}, "map": {"core"}}))
        os.remove(f"{root}/planner/core/c.h")
        write(f"{root}/widgets/x/z.h", '#include "widgets/y/y.h"\n')
        assert any(p.startswith("widgets/: ") and "cycle" in p for p in check(root, layers))
        os.remove(f"{root}/widgets/x/z.h")
        write(f"{root}/planner/map/w.h", '#include "widgets/x/x.h"\n')
        assert any("may not include widgets/" in p for p in check(root, layers))
    print("check_layers self-test: every kind of violation is caught")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source")
    parser.add_argument("--layers")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.source or not args.layers:
        parser.error("--source and --layers are required")
    problems = check(args.source, read_layers(args.layers))
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        return 1
    print("layering: no include against the declared dependencies, no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
