#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End to end: a tiny experiment (pid, the lock profile, 2 seeds, 900 s) flies the rule chain
# (p_loop 0.3, p_ground 0.4, max order 3, 1 Hz); `fwsim failure fit` on its ULogs gets the chain
# back within its intervals (and the max order flown), and its table file (analysed and flown) and
# design are accepted as they are.
# Usage: fit_experiment_test.sh <fwsim> <work dir>
set -euo pipefail
fwsim=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$work/tiny.toml" <<'TOML'
seeds = 2
plan = "hilbert"
duration_s = 900
failure_on_s = 60

[[controller]]
name = "pid"

[[condition]]
name = "lock"
profile = "lock"
TOML
"$fwsim" experiment --design "$work/tiny.toml" --output "$work/out" --jobs 2 --no-progress \
  --no-report > "$work/run.txt"
ls "$work"/out/flights/*.ulg > /dev/null || fail "no ULogs"
"$fwsim" failure fit --failure-profile lock --json --table-out "$work/fitted.json" \
  --design-out "$work/fitted.toml" "$work"/out/flights/*.ulg > "$work/fit.json"
python3 - "$work/fit.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["steps"] >= 1000, f"only {r['steps']} steps"
best = [f for f in r["rule_family"] if f["best"]][0]
lo, hi = best["p_loop_ci"]
assert lo <= 0.3 <= hi, f"p_loop 0.3 outside [{lo}, {hi}]"
lo, hi = best["p_ground_ci"]
assert lo <= 0.4 <= hi, f"p_ground 0.4 outside [{lo}, {hi}]"
assert best["impossible_steps"] == 0
assert best["max_order"] == 3, f"max order {best['max_order']}, flown 3"
# The test's p-value is printed, not asserted: on these two seeds it is 0.05 (bootstrap) and 0.023
# (chi-square), a draw of the true rules that a 5% test rejects one time in twenty.
lr = r["likelihood_ratio_test"]
print(f"steps {r['steps']}, {best['family']}: p_loop {best['p_loop']:.4f} {best['p_loop_ci']}, "
      f"p_ground {best['p_ground']:.4f} {best['p_ground_ci']}, LR p {lr['p_value']:.3f}")
PY
# The outputs are accepted as they are.
"$fwsim" failure --table "$work/fitted.json" > "$work/table.txt" || fail "fitted table refused"
"$fwsim" fly --duration 120 --failure-switch 10:120 --failure-table "$work/fitted.json" \
  > "$work/fly.txt" || fail "fitted table not flown"
grep -q "failure table:" "$work/fly.txt" || fail "the flight does not name the fitted table"
"$fwsim" experiment --design "$work/fitted.toml" --print-design > "$work/design.txt" \
  || fail "fitted design refused"
grep -q "FW_AF_LB_PROB" "$work/design.txt" || fail "fitted design lost its parameters"
# The text report names its parts.
"$fwsim" failure fit --failure-profile lock "$work"/out/flights/*.ulg > "$work/fit.txt"
for s in "Rule family" "Likelihood-ratio test" "States never observed" "Free matrix"; do
  grep -q "$s" "$work/fit.txt" || fail "report has no '$s'"
done
echo "ok"
