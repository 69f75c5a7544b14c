#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Worst-case task costs over a real flight: record the SITL flight (host fwsim), replay it through
# the budget image in QEMU (qemu-m7 build), judge the output with `fwsim budget report`.
#   run_budget.sh <fwsim> <qemu-system-arm> <budget.elf> <work dir> [seed] [duration_s]
# Exit 0 within budget; 1 a budget exceeded (the task is named); 77 (skip) without the image.
set -euo pipefail
fwsim=$1 qemu=$2 image=$3 work=$4 seed=${5:-1} duration=${6:-90}
if [[ ! -f "$image" ]]; then
  echo "run_budget: $image does not exist: build the qemu-m7 preset first (toolchain/test does); skipping"
  exit 77
fi
mkdir -p "$work"
trace=$work/trace.bin
log=$work/qemu.log
"$fwsim" budget record -o "$trace" --seed "$seed" --duration "$duration"
# The same seed must give the same bytes: the replay is of exactly this flight.
"$fwsim" budget record -o "$trace.again" --seed "$seed" --duration "$duration" > /dev/null
cmp "$trace" "$trace.again" || { echo "run_budget: two recordings with seed $seed differ"; exit 1; }
status=0
timeout 300 "$qemu" -M mps2-an500 -cpu cortex-m7 -nographic -serial null -monitor none \
  -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off \
  -kernel "$image" -append "trace=$(realpath "$trace")" > "$log" 2>&1 || status=$?
cat "$log"
# Exit 1 from the image is an exceeded budget: the report names it. Anything else is a broken run.
if [[ $status -ne 0 && $status -ne 1 ]]; then
  echo "run_budget: budget image exited with $status"
  exit 2
fi
"$fwsim" budget report --qemu-log "$log"
[[ $status -eq 0 ]]
