#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The link-graph include check must be able to fail: a small tree with its graph, one planted
violation per way of breaking the rule, and the real tree's graph with one real link removed.

Usage: check_link_graph_test.py [--graph <build>/link_graph.json] (without it, the real-graph case
is skipped)."""
import copy
import json
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_link_graph  # noqa: E402

# --graph is read before the tests are declared (the real-graph case is skipped without it).
ARGS = sys.argv[1:]
REAL_GRAPH = None
if len(ARGS) >= 2 and ARGS[0] == "--graph":
    REAL_GRAPH, ARGS = ARGS[1], ARGS[2:]


def target(type_, src_dir, sources=(), links=(), usage=()):
    return {"TYPE": type_, "SOURCE_DIR": src_dir, "SOURCES": list(sources),
            "LINK_LIBRARIES": list(links), "INTERFACE_LINK_LIBRARIES": list(usage)}


# fc_a (shared/a) links fc_b PUBLIC and fc_c PRIVATE; app (sim/app) links fc_a and a library of
# the system. Links added from another folder carry CMake's "::@" markers.
FILES = {
    "shared/b/b.hpp": "#pragma once\n",
    "shared/c/c.hpp": "#pragma once\n",
    "shared/c/c.cpp": '#include "shared/c/c.hpp"\n',
    "shared/a/a.hpp": '#pragma once\n#include "shared/b/b.hpp"\n#include <vector>\n',
    "shared/a/a.cpp": '#include "shared/a/a.hpp"\n#include "shared/c/c.hpp"\n',
    "sim/app/local.hpp": "#pragma once\n",
    "sim/app/main.cpp": '#include "shared/a/a.hpp"\n#include "local.hpp"\n#include <gtest/gtest.h>\n',
    "tests/loose/helper.hpp": "#pragma once\n",
}


def graph_of(root):
    r = str(root)
    return {"source_root": r, "targets": {
        "fc_warnings": target("INTERFACE_LIBRARY", r),
        "fc_b": target("INTERFACE_LIBRARY", f"{r}/shared/b"),
        "fc_c": target("STATIC_LIBRARY", f"{r}/shared/c", ["c.cpp"], ["fc_warnings"], ["$<LINK_ONLY:fc_warnings>"]),
        "fc_a": target("STATIC_LIBRARY", f"{r}/shared/a", ["a.cpp"], ["fc_b", "fc_c", "fc_warnings"],
                       ["fc_b", "$<LINK_ONLY:fc_c>", "$<LINK_ONLY:fc_warnings>"]),
        "app": target("EXECUTABLE", f"{r}/sim/app", ["main.cpp", "$<TARGET_OBJECTS:fc_c>"],
                      ["fc_warnings", "::@(0x1)", "fc_a", "GTest::gtest", "::@"]),
    }}


class Tree:
    """A temporary source tree: FILES with some replaced, and its graph (possibly changed)."""

    def __init__(self, changes=None, graph_change=None):
        self.dir = tempfile.TemporaryDirectory()
        root = pathlib.Path(self.dir.name)
        for rel, text in {**FILES, **(changes or {})}.items():
            p = root / rel
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(text)
        data = graph_of(root)
        if graph_change:
            graph_change(data["targets"], str(root))
        try:
            self.graph = check_link_graph.Graph(json.loads(json.dumps(data)))
        except check_link_graph.GraphError:
            self.close()
            raise

    def found(self):
        return self.graph.violations()

    def close(self):
        self.dir.cleanup()


def check(changes=None, graph_change=None):
    t = Tree(changes, graph_change)
    try:
        found = t.found()
        return found, check_link_graph.report(t.graph, found)
    finally:
        t.close()


class CheckLinkGraphTest(unittest.TestCase):
    def test_clean_tree_passes(self):
        # PUBLIC links pass on (app sees fc_b through fc_a), a PRIVATE one is the library's own
        # (a.cpp includes c.hpp), a relative include stays in its folder.
        found, _ = check()
        self.assertEqual(found, {})

    def test_private_link_gives_no_headers(self):
        found, lines = check({"sim/app/main.cpp": '#include "shared/c/c.hpp"\n'})
        self.assertEqual(list(found), [("sim/app/main.cpp", 1, "shared/c/c.hpp", "shared/c")])
        self.assertIn("module shared/c (fc_c), which app neither is nor links", lines[0])

    def test_reached_through_a_header(self):
        # fc_a may include c.hpp (its own private link); app, which includes a.hpp, may not.
        found, _ = check({"shared/a/a.hpp": '#pragma once\n#include "shared/b/b.hpp"\n#include "shared/c/c.hpp"\n'})
        self.assertEqual(found, {("shared/a/a.hpp", 3, "shared/c/c.hpp", "shared/c"): ["app"]})

    def test_unlinked_module(self):
        def drop(targets, _root):
            targets["fc_a"]["LINK_LIBRARIES"].remove("fc_b")
            targets["fc_a"]["INTERFACE_LINK_LIBRARIES"].remove("fc_b")
        found, _ = check(graph_change=drop)
        self.assertEqual(found, {("shared/a/a.hpp", 2, "shared/b/b.hpp", "shared/b"): ["app", "fc_a"]})

    def test_header_in_no_module(self):
        found, lines = check({"sim/app/main.cpp": '#include "tests/loose/helper.hpp"\n'})
        self.assertEqual(list(found), [("sim/app/main.cpp", 1, "tests/loose/helper.hpp", None)])
        self.assertIn("no module", lines[0])

    def test_own_source_folder_is_allowed(self):
        # A target that compiles a source of another folder (as the budget image compiles the
        # flight code) may include that folder's headers.
        def add(targets, root):
            targets["app"]["SOURCES"].append(f"{root}/shared/c/c.cpp")
        found, _ = check({"sim/app/main.cpp": '#include "shared/c/c.hpp"\n'}, add)
        self.assertEqual(found, {})

    def test_unknown_generator_expression_is_an_error(self):
        def cond(targets, _root):
            targets["app"]["LINK_LIBRARIES"].append("$<$<BOOL:ON>:fc_c>")
        with self.assertRaisesRegex(check_link_graph.GraphError, r"target app: LINK_LIBRARIES item '\$<\$<BOOL:ON>:fc_c>'"):
            check(graph_change=cond)

        def cond_source(targets, _root):
            targets["app"]["SOURCES"].append("$<$<BOOL:ON>:extra.cpp>")
        with self.assertRaisesRegex(check_link_graph.GraphError, r"target app: SOURCES item"):
            check(graph_change=cond_source)

    @unittest.skipUnless(REAL_GRAPH, "no --graph given")
    def test_real_tree_fails_without_a_real_link(self):
        data = json.loads(pathlib.Path(REAL_GRAPH).read_text(encoding="utf-8"))
        self.assertEqual(check_link_graph.Graph(copy.deepcopy(data)).violations(), {})
        control = data["targets"]["fc_control"]
        for prop in ("LINK_LIBRARIES", "INTERFACE_LINK_LIBRARIES"):
            control[prop] = [x for x in control[prop] if x != "fc_params"]
        found = check_link_graph.Graph(data).violations()
        self.assertTrue(any(f.startswith("shared/control/") and module == "shared/params" and "fc_control" in t
                            for (f, _, _, module), t in found.items()), found)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], *ARGS])
