#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks that the link graph limits what a target includes (CONTRIBUTING.md, "Layering").

Every module adds the tree's top folder as its include root and includes are spelt from it
("shared/control/tecs.hpp"), so the compiler alone would let any target include any header. The
rule this check enforces instead: a target may include a project header only when the header's
module is the target itself, the folder of one of the target's own sources, or a library the
target links for compiling, i.e. the libraries it names in target_link_libraries and, from each of
them, their PUBLIC and INTERFACE links, recursively. A PRIVATE link of a static library (recorded
by CMake as $<LINK_ONLY:x>) is linked into the users but gives them none of x's headers.

A header's module is the folder that declares a CMake target and contains the header, the nearest
one above it (shared/control/tecs.hpp -> shared/control, fc_control; hal/rc_input.hpp -> hal,
hal_interface; firmware/boards/common/board.hpp -> firmware/boards, fw_board_support and on Arm
fw_board_common). Any target of that folder stands for the module.

Every header a source file reaches is judged, not only its direct includes: a header compiled into
a target is compiled with that target's links. Include lines are read without the preprocessor.

Input: the link graph CMake writes at configure time (toolchain/link_graph.cmake,
<build>/link_graph.json). Prints one line per violation (file:line: what, for which targets) and
exits 1 when there is one, 2 on a graph it cannot read.
"""
import argparse
import json
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
PROJECT_TOPS = ("hal", "shared", "firmware", "sim", "tests")
COMPILED_SUFFIXES = (".cpp", ".cc", ".c", ".S")
LINK_ONLY = re.compile(r"^\$<LINK_ONLY:([^$<>]+)>$")
TARGET_OBJECTS = re.compile(r"^\$<TARGET_OBJECTS:[^$<>]+>$")


class GraphError(Exception):
    pass


def parse_links(target, prop, items, known):
    """(name, link_only) of the project targets among a link property's items."""
    out = []
    for item in items:
        if item.startswith("::@"):  # CMake's marker of a link added from another folder
            continue
        link_only = False
        m = LINK_ONLY.match(item)
        if m:
            item, link_only = m.group(1), True
        elif "$<" in item:
            raise GraphError(f"target {target}: {prop} item '{item}': a generator expression this "
                             "check does not know; teach tests/layering/check_link_graph.py its meaning")
        if item in known:
            out.append((item, link_only))
    return out


class Graph:
    def __init__(self, data, root=None):
        try:
            self.root = pathlib.Path(root or data["source_root"]).resolve()
            targets = data["targets"]
        except (KeyError, TypeError) as e:
            raise GraphError(f"no {e} in the link graph")
        self.targets = {}
        for name, t in targets.items():
            src_dir = pathlib.Path(t["SOURCE_DIR"]).resolve()
            sources = []
            for s in t["SOURCES"]:
                if TARGET_OBJECTS.match(s):  # x's objects, compiled (and checked) as x
                    continue
                if "$<" in s:
                    raise GraphError(f"target {name}: SOURCES item '{s}': a generator expression "
                                     "this check does not know; teach tests/layering/check_link_graph.py its meaning")
                p = pathlib.Path(s)
                p = (p if p.is_absolute() else src_dir / p).resolve()
                if p.suffix in COMPILED_SUFFIXES and self.inside(p):
                    sources.append(p)
            self.targets[name] = {"dir": src_dir, "sources": sources, "raw": t}
        known = set(self.targets)
        for name, t in self.targets.items():
            raw = t["raw"]
            t["links"] = parse_links(name, "LINK_LIBRARIES", raw["LINK_LIBRARIES"], known)
            t["usage"] = parse_links(name, "INTERFACE_LINK_LIBRARIES", raw["INTERFACE_LINK_LIBRARIES"], known)
        # Module folders: every folder that declares a target, except the top one (it declares
        # only the build helpers, fc_warnings and fc_eigen, and owns no header).
        self.module_dirs = {t["dir"] for t in self.targets.values() if t["dir"] != self.root}
        self.includes_cache = {}

    def inside(self, p):
        return p == self.root or self.root in p.parents

    def rel(self, p):
        return p.relative_to(self.root).as_posix()

    def module_of(self, path):
        for d in [path.parent, *path.parent.parents]:
            if d in self.module_dirs:
                return d
            if d == self.root:
                break
        return None

    def compile_closure(self, name):
        """The target and the libraries whose headers it may include."""
        seen = {name}
        stack = [dep for dep, _ in self.targets[name]["links"]]
        while stack:
            dep = stack.pop()
            if dep in seen:
                continue
            seen.add(dep)
            stack.extend(d for d, link_only in self.targets[dep]["usage"] if not link_only)
        return seen

    def includes(self, path):
        """(line, spelling, resolved path) of the project headers a file includes."""
        if path in self.includes_cache:
            return self.includes_cache[path]
        found = []
        try:
            text = path.read_text(encoding="utf-8", errors="replace")
        except OSError:
            text = ""
        for n, line in enumerate(text.splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            quote, inc = m.groups()
            candidates = []
            if quote == '"':
                candidates.append(path.parent / inc)
            if inc.split("/", 1)[0] in PROJECT_TOPS:
                candidates.append(self.root / inc)
            for c in candidates:
                if c.is_file():
                    found.append((n, inc, c.resolve()))
                    break
        self.includes_cache[path] = found
        return found

    def violations(self):
        """{(file, line, include, module): [targets]} of the includes a target has no right to."""
        found = {}
        for name in sorted(self.targets):
            t = self.targets[name]
            if not t["sources"] or not self.inside(t["dir"]):
                continue
            closure = self.compile_closure(name)
            allowed = {self.targets[d]["dir"] for d in closure}
            allowed |= {self.module_of(s) for s in t["sources"]}
            allowed.add(self.module_of(t["dir"] / "x"))
            allowed.discard(None)  # a header in no module is never allowed
            seen = set()
            stack = list(t["sources"])
            while stack:
                f = stack.pop()
                if f in seen:
                    continue
                seen.add(f)
                for n, inc, header in self.includes(f):
                    module = self.module_of(header)
                    if module not in allowed:
                        key = (self.rel(f), n, inc, self.rel(module) if module else None)
                        found.setdefault(key, []).append(name)
                    stack.append(header)
        return found


def owners(graph, module):
    if module is None:
        return "no module (no folder above it declares a target)"
    libs = sorted(n for n, t in graph.targets.items()
                  if graph.rel(t["dir"]) == module and t["raw"]["TYPE"] != "EXECUTABLE")
    return f"module {module} ({', '.join(libs) if libs else 'executables only'})"


def report(graph, found):
    lines = []
    for (f, n, inc, module), targets in sorted(found.items()):
        lines.append(f"{f}:{n}: includes {inc}, {owners(graph, module)}, which "
                     f"{', '.join(sorted(set(targets)))} neither is nor links")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--graph", required=True, help="link_graph.json of a configured build tree")
    args = ap.parse_args()
    try:
        data = json.loads(pathlib.Path(args.graph).read_text(encoding="utf-8"))
        graph = Graph(data)
    except (OSError, ValueError, GraphError) as e:
        print(f"check_link_graph: --graph {args.graph}: {e}", file=sys.stderr)
        return 2
    lines = report(graph, graph.violations())
    for line in lines:
        print(line)
    checked = sum(1 for t in graph.targets.values() if t["sources"])
    print(f"check_link_graph: {checked} targets, {len(lines)} violation(s)")
    return 1 if lines else 0


if __name__ == "__main__":
    sys.exit(main())
