#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks the include rules of the tree (the layering CONTRIBUTING.md describes).

  hal/*.hpp          the HAL concepts: include only hal/*.hpp
  hal/cortex_m7/     the Cortex-M7 core: its own folder and hal/*.hpp
  hal/stm32f7/, hal/mps2/
                     a chip backend on that core: its own folder, hal/cortex_m7/ and hal/*.hpp
  hal/host/          the SITL backend: its own folder, hal/*.hpp and shared/
  shared/            portable flight code: shared/ only

Only the project's own headers are judged (an include whose first path component is a top-level
folder of the tree: hal, shared, firmware, sim, tests); system and library headers are not.
Prints one line per violation (file:line: what and which rule) and exits 1 when there is one.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
PROJECT_TOPS = ("hal", "shared", "firmware", "sim", "tests")
SOURCE_SUFFIXES = (".hpp", ".h", ".cpp", ".c", ".ipp")

# (folder the file is in, its rule's name, the include prefixes it may use). "hal/*.hpp" means a
# header directly in hal/. The first folder that contains the file decides.
RULES = [
    ("hal/cortex_m7/", "the core includes its own folder and hal/*.hpp", ("hal/cortex_m7/", "hal/*.hpp")),
    ("hal/stm32f7/", "a backend includes its own folder, the core folder and hal/*.hpp",
     ("hal/stm32f7/", "hal/cortex_m7/", "hal/*.hpp")),
    ("hal/mps2/", "a backend includes its own folder, the core folder and hal/*.hpp",
     ("hal/mps2/", "hal/cortex_m7/", "hal/*.hpp")),
    ("hal/host/", "the host backend includes its own folder, hal/*.hpp and shared/",
     ("hal/host/", "hal/*.hpp", "shared/")),
    ("hal/", "a HAL concept includes only hal/*.hpp", ("hal/*.hpp",)),
    ("shared/", "shared/ includes nothing outside shared/", ("shared/",)),
]


def allowed(include, prefixes):
    for p in prefixes:
        if p == "hal/*.hpp":
            if include.startswith("hal/") and "/" not in include[len("hal/"):]:
                return True
        elif include.startswith(p):
            return True
    return False


def rule_for(rel):
    for folder, name, prefixes in RULES:
        if rel.startswith(folder):
            return name, prefixes
    return None


def violations(root):
    root = pathlib.Path(root)
    found = []
    for top in ("hal", "shared"):
        for path in sorted((root / top).rglob("*")):
            if not path.is_file() or path.suffix not in SOURCE_SUFFIXES:
                continue
            rel = path.relative_to(root).as_posix()
            rule = rule_for(rel)
            if rule is None:
                continue
            name, prefixes = rule
            for n, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                inc = m.group(1)
                if inc.split("/", 1)[0] not in PROJECT_TOPS:
                    continue
                if not allowed(inc, prefixes):
                    found.append(f"{rel}:{n}: includes {inc}: {name}")
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", required=True, help="the source tree's top folder")
    args = ap.parse_args()
    root = pathlib.Path(args.root)
    for top in ("hal", "shared"):
        if not (root / top).is_dir():
            print(f"check_includes: --root {root}: no {top}/ folder in it", file=sys.stderr)
            return 2
    found = violations(root)
    for v in found:
        print(v)
    print(f"check_includes: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
