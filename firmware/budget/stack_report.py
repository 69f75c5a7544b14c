#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Worst-case stack per task of the budget image, from GCC's -fcallgraph-info=su (.ci files: each
function's own frame from -fstack-usage plus its call edges). The deepest path from each task's
entry function is summed frame by frame and checked against the reserved main stack.

Functions without stack information (newlib and libm, compiled without -fstack-usage), indirect
calls (the cost reader) and recursion cannot be bounded from the graph: each unknown callee is
charged --unknown-bytes (a documented allowance) and listed, so the bound is explicit.
Exit status: 0 within the reserved stack, 1 over it, 2 bad input."""
import argparse
import pathlib
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
BYTES = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')

# Task (as in firmware/perf/task_budget.hpp) -> qualified functions that are its entries.
TASKS = [
    ("tick", ["fw::FlightApp::tick"]),
    # update() is the parts on one state; the application calls them on three ticks.
    ("position_control", ["fc::PositionController::update", "fc::PositionController::update_lateral",
                          "fc::PositionController::update_longitudinal",
                          "fc::PositionController::update_l1",
                          "fc::PositionController::update_navigator"]),
    ("attitude_rate", ["fc::AttitudeController::angle_step", "fc::AttitudeController::rate_step",
                       "fc::AttitudeController::finalize"]),
    ("rcac", ["fc::RcacAttitudeAugmentation::angle_step", "fc::RcacAttitudeAugmentation::rate_step"]),
    ("mixer", ["fc::Mixer::mix"]),
    ("estimator", ["fc::Ekf::update"]),
    ("failure_chain", ["fw::FlightApp::decide_failures"]),  # FailureSystem::decide is inline
    ("sensor_injector", ["fw::inject_sensor_failures"]),
    ("imu_vote", ["fw::ImuSelection::update"]),
    ("injector", ["fc::FailureSystem::inject"]),
    ("image", ["fw::app_main"]),
]


def load(ci_files):
    frames = {}   # title -> (bytes, qualifier)
    names = {}    # title -> first label line (the signature)
    edges = {}    # title -> set of callee titles
    for path in ci_files:
        for line in path.read_text(errors="replace").splitlines():
            m = NODE.search(line)
            if m:
                title, label = m.group(1), m.group(2)
                names.setdefault(title, label.split("\\n")[0])
                b = BYTES.search(label)
                if b:
                    prev = frames.get(title, (0, "static"))
                    frames[title] = (max(prev[0], int(b.group(1))), b.group(2))
                continue
            m = EDGE.search(line)
            if m:
                edges.setdefault(m.group(1), set()).add(m.group(2))
    return frames, names, edges


def resolve(title, frames):
    """A call to a global symbol resolves to its definition, wherever it was compiled."""
    if title in frames:
        return title
    bare = title.split(":")[-1]
    if bare in frames:
        return bare
    # Complete-object constructors/destructors (C1/D1) are aliases of the base-object ones (C2/D2).
    for candidate in (title, bare):
        alias = re.sub(r"([CD])1E", r"\g<1>2E", candidate)
        if alias in frames:
            return alias
    return title


def worst(title, frames, edges, unknown_bytes, unknown, stack, memo):
    title = resolve(title, frames)
    if title in memo:
        return memo[title]
    if title in stack:  # recursion: the graph cannot bound it
        unknown.add("recursion through " + title)
        return unknown_bytes
    if title not in frames:
        unknown.add(title)
        return unknown_bytes
    own, qualifier = frames[title]
    if qualifier.startswith("dynamic") and qualifier != "dynamic,bounded":
        unknown.add("dynamic frame " + title)
    stack.add(title)
    deepest = 0
    for callee in edges.get(title, ()):  # includes __indirect_call and externals
        deepest = max(deepest, worst(callee, frames, edges, unknown_bytes, unknown, stack, memo))
    stack.discard(title)
    memo[title] = own + deepest
    return memo[title]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ci-dir", required=True, help="directory searched for *.ci files")
    ap.add_argument("--reserved-bytes", type=int, required=True, help="main stack reserved (linker script)")
    ap.add_argument("--unknown-bytes", type=int, default=256,
                    help="allowance charged per callee without stack information")
    args = ap.parse_args()
    ci_files = sorted(pathlib.Path(args.ci_dir).rglob("*.ci"))
    if not ci_files:
        print(f"stack_report: --ci-dir {args.ci_dir}: no .ci files (build with -fcallgraph-info=su)")
        return 2
    frames, names, edges = load(ci_files)
    status = 0
    print(f"stack_report: {len(ci_files)} .ci files, {len(frames)} functions, reserved {args.reserved_bytes} B, "
          f"unknown callee allowance {args.unknown_bytes} B")
    for task, entries in TASKS:
        found = [t for t, n in names.items() if t in frames and any(
            re.search(r"(^|[ *&])" + re.escape(e) + r"\(", n) for e in entries)]
        if not found:
            print(f"stack task={task} bytes=? entry missing ({', '.join(entries)})")
            status = max(status, 2)
            continue
        unknown = set()
        bytes_ = max(worst(t, frames, edges, args.unknown_bytes, unknown, set(), {}) for t in found)
        verdict = "ok" if bytes_ <= args.reserved_bytes else "OVER"
        print(f"stack task={task} bytes={bytes_} reserved={args.reserved_bytes} unknown_callees={len(unknown)} {verdict}")
        if unknown:
            print("  charged the allowance: " + ", ".join(sorted(names.get(u, u) for u in unknown)))
        if bytes_ > args.reserved_bytes:
            print(f"stack_report: task {task} needs {bytes_} B > {args.reserved_bytes} B reserved")
            status = max(status, 1)
    return status


if __name__ == "__main__":
    sys.exit(main())
