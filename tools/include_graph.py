#!/usr/bin/env python3
"""The module include graph of src/ and kernels/, checked against the layer order.

Usage: include_graph.py [SOURCE_DIR] [--dot]

Every `#include "..."` in src/ and kernels/ is resolved to a file of the tree and mapped to its
module. The modules are layered (CMakeLists.txt's TALUS_MODULES, lowest first; docs/architecture.md): a file may
include its own module and any module below it, never one above. kernels/<m> sits at module
m's layer, kernels/types.hpp and kernels/common at the bottom. Prints the graph (module ->
modules it includes, with the number of includes) and each include that runs back up; exit 1
when there is one, 2 when an include of a module path resolves nowhere.
"""
import collections
import os
import re
import sys

MODULES, LAYER = [], {}


def read_modules(root):
    """The layers, lowest first: kernels/types.hpp and kernels/common below CMakeLists.txt's
    TALUS_MODULES, the one list of the order (the build's views are made from it)."""
    with open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"set\(TALUS_MODULES ([^)]*)\)", f.read())
    if not m:
        sys.exit("include_graph.py: no set(TALUS_MODULES ...) in " + os.path.join(root, "CMakeLists.txt"))
    MODULES[:] = ["types", "common"] + m.group(1).split()
    LAYER.update({mod: i for i, mod in enumerate(MODULES)})
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def module_of(rel):
    """The module of a path relative to the source root, or None outside src/ and kernels/."""
    parts = rel.split("/")
    if parts[0] == "kernels":
        return "types" if len(parts) == 2 else parts[1]
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    return None


def resolve(root, including, name):
    """Where `#include "name"` in `including` lands: beside it, then under src/, then the root."""
    for base in (os.path.dirname(including), "src", "."):
        rel = os.path.normpath(os.path.join(base, name))
        if os.path.isfile(os.path.join(root, rel)):
            return rel
    return None


def graph(root):
    edges = collections.Counter()
    backward, unresolved = [], []
    for top in ("src", "kernels"):
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if not f.endswith((".hpp", ".cpp", ".h")):
                    continue
                rel = os.path.relpath(os.path.join(d, f), root)
                src = module_of(rel)
                with open(os.path.join(root, rel), encoding="utf-8") as fh:
                    for n, line in enumerate(fh, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = resolve(root, rel, m.group(1))
                        if target is None:
                            # A module path that is not in the tree; others (Trilinos' KLU2
                            # sources, the generated version header) are outside the graph.
                            if m.group(1).split("/")[0] in ("kernels",) + tuple(MODULES):
                                unresolved.append(f"{rel}:{n}: {m.group(1)}")
                            continue
                        dst = module_of(target)
                        if dst is None or dst == src:
                            continue
                        if src not in LAYER or dst not in LAYER:
                            unresolved.append(f"{rel}:{n}: {m.group(1)} (module not in the order)")
                            continue
                        edges[(src, dst)] += 1
                        if LAYER[dst] > LAYER[src]:
                            backward.append(f"{rel}:{n}: {src} includes {dst} ({m.group(1)})")
    return edges, backward, unresolved


def main(argv):
    root = next((a for a in argv[1:] if not a.startswith("--")), os.path.join(os.path.dirname(__file__), ".."))
    read_modules(root)
    edges, backward, unresolved = graph(root)
    if "--dot" in argv:
        print("digraph talus {")
        for (s, d), n in sorted(edges.items()):
            print(f'  "{s}" -> "{d}" [label={n}{", color=red" if LAYER[d] > LAYER[s] else ""}];')
        print("}")
    else:
        print("layers, lowest first: " + " < ".join(MODULES))
        for s in MODULES:
            out = [f"{d} ({edges[(s, d)]})" for d in MODULES if (s, d) in edges]
            if out:
                print(f"{s:>9} -> " + ", ".join(out))
    for b in backward:
        print("backward include: " + b)
    for u in unresolved:
        print("unresolved include: " + u)
    if unresolved:
        return 2
    return 1 if backward else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
