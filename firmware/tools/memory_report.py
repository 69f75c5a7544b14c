#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Memory report of a firmware ELF: flash, static RAM, stack, heap; fails when a budget is exceeded.

flash      = bytes the image occupies in flash: __vectors_start .. __text_end (code, constants,
             vector table, init arrays, the load image of .data)
static RAM = .data + .bss + .sram_bss + .noinit (allocated sections outside flash, stack excluded)
stack      = the reserved main stack (__stack_top - __stack_bottom), in DTCM; below it the MPU
             stack guard, beside it the fault handlers' stack (printed with it, not in the budget)
heap       = none: fails if the image has a .heap section or links malloc (our _sbrk always fails,
             so linked malloc can only mean a hidden allocation path)
Exit status: 0 within budgets, 1 over budget, 2 bad input.
"""
import argparse
import json
import subprocess
import sys

RAM_SECTIONS = (".data", ".bss", ".sram_bss", ".noinit")


def run(cmd):
    try:
        return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"memory_report: cannot run {cmd[0]}: {e}")


def symbols(nm, elf):
    out = {}
    for line in run([nm, elf]).splitlines():
        parts = line.split()
        if len(parts) == 3:
            out[parts[2]] = int(parts[0], 16)
    return out


def sections(readelf, elf):
    out = {}
    for line in run([readelf, "-S", "-W", elf]).splitlines():
        line = line.replace("[ ", "[")
        parts = line.split()
        if len(parts) >= 7 and parts[0].startswith("[") and parts[0] != "[Nr]":
            name = parts[1]
            try:
                out[name] = {"addr": int(parts[3], 16), "size": int(parts[5], 16)}
            except ValueError:
                continue
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--readelf", default="arm-none-eabi-readelf")
    ap.add_argument("--flash-budget-kib", type=float, required=True)
    ap.add_argument("--ram-budget-kib", type=float, required=True)
    ap.add_argument("--json", help="also write the report as JSON here")
    a = ap.parse_args()

    syms = symbols(a.nm, a.elf)
    secs = sections(a.readelf, a.elf)
    for needed in ("__vectors_start", "__text_end", "__stack_top", "__stack_bottom"):
        if needed not in syms:
            print(f"memory_report: {a.elf}: symbol {needed} missing (not linked with sections.ld?)", file=sys.stderr)
            return 2
    flash = syms["__text_end"] - syms["__vectors_start"]
    ram = {name: secs[name]["size"] for name in RAM_SECTIONS if name in secs}
    static_ram = sum(ram.values())
    stack = syms["__stack_top"] - syms["__stack_bottom"]
    guard = syms["__stack_bottom"] - syms.get("__stack_guard_start", syms["__stack_bottom"])
    fault_stack = syms.get("__fault_stack_top", 0) - syms.get("__fault_stack_bottom", 0)
    heap_section = ".heap" in secs
    malloc_linked = any(s in syms for s in ("malloc", "_malloc_r"))

    flash_budget = int(a.flash_budget_kib * 1024)
    ram_budget = int(a.ram_budget_kib * 1024)
    problems = []
    if flash > flash_budget:
        problems.append(f"flash {flash} B exceeds the budget of {flash_budget} B")
    if static_ram > ram_budget:
        problems.append(f"static RAM {static_ram} B exceeds the budget of {ram_budget} B")
    if heap_section:
        problems.append("a .heap section exists (no heap allowed)")
    if malloc_linked:
        problems.append("malloc is linked (no heap allowed); see the .map file for who pulls it in")

    name = a.elf.rsplit("/", 1)[-1]
    print(f"memory report {name}:")
    print(f"  flash      {flash:8d} B  {flash / 1024:7.1f} KiB of {a.flash_budget_kib:g} KiB ({100.0 * flash / flash_budget:.1f}%)")
    detail = ", ".join(f"{k} {v}" for k, v in ram.items())
    print(f"  static RAM {static_ram:8d} B  {static_ram / 1024:7.1f} KiB of {a.ram_budget_kib:g} KiB ({100.0 * static_ram / ram_budget:.1f}%)  [{detail}]")
    print(f"  stack      {stack:8d} B  {stack / 1024:7.1f} KiB reserved in DTCM"
          f" (+ {guard} B MPU guard below it, {fault_stack} B fault stack)")
    print(f"  heap              0 B  (none; malloc linked: {'yes' if malloc_linked else 'no'})")
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump({"image": name, "flash": flash, "static_ram": static_ram, "ram_sections": ram,
                       "stack": stack, "stack_guard": guard, "fault_stack": fault_stack, "heap": 0, "malloc_linked": malloc_linked,
                       "flash_budget": flash_budget, "ram_budget": ram_budget, "ok": not problems}, f, indent=1)
    for p in problems:
        print(f"memory_report: {name}: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
