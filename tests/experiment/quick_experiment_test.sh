#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End to end: a tiny experiment (`--quick`), its outputs, resume, a worker that dies, bad input.
# Usage: quick_experiment_test.sh <fwsim> <work dir>
set -euo pipefail
fwsim=$1
work=$2
out="$work/quick"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$fwsim" experiment --quick --output "$out" --jobs 2 --no-progress > "$work/run1.txt"
cat "$work/run1.txt"
for f in experiment.json summary.json summary.csv flights.csv report/index.html report/failure_timeline.svg \
         report/box_dtw_norm.svg report/box_dtw.svg report/paths_pid_clean.svg report/paths_rcac1_failure.svg; do
  [ -s "$out/$f" ] || fail "missing $out/$f"
done
n=0
for c in pid rcac0.5 rcac1; do
  for k in clean failure; do
    for ext in ulg csv json; do
      [ -s "$out/flights/${c}_${k}_s1.$ext" ] || fail "missing flights/${c}_${k}_s1.$ext"
      n=$((n + 1))
    done
  done
done
[ "$n" -eq 18 ] || fail "expected 18 flight files"
ls "$out/flights" | grep -q tmp && fail "temporary files left in flights/"
grep -q "report:" "$work/run1.txt" || fail "no report path printed"
grep -q "^pid " "$work/run1.txt" || fail "no summary table printed"
# 6 configurations + 3 baselines + header.
[ "$(wc -l < "$out/summary.csv")" -eq 10 ] || fail "summary.csv should have 10 lines"
grep -q '"timeline_mismatches": \[\]' "$out/summary.json" || fail "failure timelines differ between controllers"

# Resume: nothing left to fly, the same summary.
cp "$out/summary.json" "$work/summary1.json"
"$fwsim" experiment --quick --output "$out" --no-progress --no-report > "$work/run2.txt"
grep -q "0 flown, 6 resumed" "$work/run2.txt" || fail "resume did not skip the complete flights: $(cat "$work/run2.txt")"
cmp -s "$out/summary.json" "$work/summary1.json" || fail "resumed summary differs"

# An interrupted flight (no result) is flown again; its result matches the first run's.
cp "$out/flights/rcac1_failure_s1.json" "$work/r1.json"
rm "$out/flights/rcac1_failure_s1.json"
"$fwsim" experiment --quick --output "$out" --no-progress --no-report > "$work/run3.txt"
grep -q "1 flown, 5 resumed" "$work/run3.txt" || fail "resume did not re-fly the incomplete flight"
cmp -s "$out/flights/rcac1_failure_s1.json" "$work/r1.json" || fail "re-flown flight differs (not deterministic)"

# A result whose track was truncated (or whose log, design or .plan changed) is not trusted:
# flights/<id>.sum disagrees, resume flies it again, and the summary is the same.
cp "$out/flights/pid_clean_s1.csv" "$work/t1.csv"
head -c 100 "$work/t1.csv" > "$out/flights/pid_clean_s1.csv"
"$fwsim" experiment --quick --output "$out" --no-report > "$work/run3b.txt" 2> "$work/run3b.err"
grep -q "1 flown, 5 resumed" "$work/run3b.txt" || fail "resume trusted a truncated track: $(cat "$work/run3b.txt")"
grep -q "pid_clean_s1.csv: 100 bytes, recorded" "$work/run3b.err" || fail "resume did not say why: $(cat "$work/run3b.err")"
cmp -s "$out/flights/pid_clean_s1.csv" "$work/t1.csv" || fail "re-flown track differs"
cmp -s "$out/summary.json" "$work/summary1.json" || fail "summary after re-flying the truncated flight differs"

# A merge takes a shard's flight only if its files match their record: an edited track is refused,
# named, and the merge exits 4.
cp -r "$out" "$work/shard"
head -c 100 "$work/t1.csv" > "$work/shard/flights/pid_clean_s1.csv"
rc=0
"$fwsim" merge --output "$work/merged" --no-report "$work/shard" > "$work/merge.txt" 2> "$work/merge.err" || rc=$?
[ "$rc" -eq 4 ] || fail "a merge of an edited shard exited $rc, want 4"
grep -q "refused input '$work/shard': flight pid_clean_s1: pid_clean_s1.csv: 100 bytes, recorded" "$work/merge.err" ||
  fail "merge did not name the edited flight: $(cat "$work/merge.err")"

# A worker that dies is recorded as a fault, not dropped. The kill races the worker's end: a worker
# that ends between being seen and being killed leaves nothing to test, so that attempt is flown
# again from an empty output (at most 3 attempts; a missed kill is not a product fault).
kill_first_worker() {
  rm -rf "$work/killed"
  "$fwsim" experiment --quick --controllers pid --output "$work/killed" --jobs 1 --no-progress --no-report \
    > "$work/run4.txt" 2>&1 &
  parent=$!
  child=
  for _ in $(seq 1 1200); do  # up to 60 s: a loaded machine may take long to start the worker
    child=$(pgrep -P "$parent" | head -1 || true)
    [ -n "$child" ] && break
    sleep 0.05
  done
  [ -n "$child" ] || fail "no worker process seen"
  killed=0
  kill -KILL "$child" 2> /dev/null && killed=1
  # A run with a faulted flight still writes its summary, then exits 3.
  rc=0
  wait "$parent" || rc=$?
  [ "$killed" -eq 1 ] || return 1
  [ "$rc" -eq 3 ] || fail "a run with a faulted flight exited $rc, want 3"
}
attempt=1
until kill_first_worker; do
  [ "$attempt" -lt 3 ] || fail "the worker ended before the kill in 3 attempts"
  attempt=$((attempt + 1))
done
grep -q "ended in a fault" "$work/run4.txt" || fail "no message for the faulted flight: $(cat "$work/run4.txt")"
grep -q '"outcome": "fault"' "$work/killed/flights/pid_clean_s1.json" || fail "killed worker not recorded as a fault"
grep -q "signal 9" "$work/killed/flights/pid_clean_s1.json" || fail "fault does not name the signal"
grep -q "pid,clean,1,0,0,1," "$work/killed/summary.csv" || fail "fault not counted in the summary"

# A worker killed from outside is a transient fault: resume flies it again (and only it).
"$fwsim" experiment --quick --controllers pid --output "$work/killed" --jobs 1 --no-progress --no-report \
  > "$work/run5.txt" 2>&1 || fail "resume after the killed worker failed: $(cat "$work/run5.txt")"
grep -q "1 flown, 1 resumed" "$work/run5.txt" || fail "resume did not retry the killed flight: $(cat "$work/run5.txt")"
grep -q '"outcome": "fault"' "$work/killed/flights/pid_clean_s1.json" && fail "the retried flight is still a fault"
ls "$work/killed/flights" | grep -q "\.tmp" && fail "temporary files left: $(ls "$work/killed/flights")"

# Workers die with their parent: SIGKILL the parent while a worker flies.
(
  "$fwsim" experiment --quick --controllers pid --output "$work/orphan" --jobs 1 --no-progress --no-report \
    > "$work/run6.txt" 2>&1 &
  parent=$!
  child=
  for _ in $(seq 1 1200); do
    child=$(pgrep -P "$parent" | head -1 || true)
    [ -n "$child" ] && break
    sleep 0.05
  done
  [ -n "$child" ] || fail "no worker process seen"
  kill -KILL "$parent"
  wait "$parent" 2>/dev/null || true
  for _ in $(seq 1 600); do kill -0 "$child" 2>/dev/null || break; sleep 0.05; done
  if kill -0 "$child" 2>/dev/null; then kill -KILL "$child"; fail "the worker outlived its parent"; fi
)

# Bad input: exit status 2 and a message naming the input.
expect_bad() {
  local what=$1
  shift
  set +e
  "$fwsim" experiment --no-progress "$@" > "$work/bad.txt" 2>&1
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$* : exit $rc, want 2"
  grep -q -- "$what" "$work/bad.txt" || fail "$* : message lacks '$what': $(cat "$work/bad.txt")"
}
expect_bad "unknown controller 'lqr'" --quick --controllers pid,lqr --output "$work/bad1"
expect_bad "--shard '3/2'" --quick --shard 3/2 --output "$work/bad2"
expect_bad "--shard 'x'" --quick --shard x --output "$work/bad2"
expect_bad "/nonexistent/plan.plan" --quick --plan /nonexistent/plan.plan --output "$work/bad3"
expect_bad "--output '/proc/fwsim-out'" --quick --output /proc/fwsim-out
expect_bad "holds a different experiment" --quick --seeds 2 --output "$out"
# Command-line numbers are checked before anything is written, with bounds a user can read.
expect_bad "--jobs -1: must be in \\[1, 256\\]" --quick -j -1 --output "$work/bad4"
expect_bad "--first-seed -1: must be >= 0" --quick --first-seed -1 --output "$work/bad4"
expect_bad "--seeds 4000000000: must be in \[1, 10000\]" --quick --seeds 4000000000 --output "$work/bad4"
expect_bad "W20 must be in \[0, 23\] m/s" --quick --turbulence 1e6 --output "$work/bad4"
expect_bad "the speed must be at most 20 m/s" --quick --wind 1e6 0 --output "$work/bad4"
expect_bad "FW_R_TC=1e50': 1e+50 out of range \[0.1, 2.9\] s" --quick --param FW_R_TC=1e50 --output "$work/bad4"
expect_bad "16777217 out of range \[0, 16777215\]" --quick --param FW_AF_MAX_ORDER=2 --param FW_AF_RC_CHAN=8 \
  --param FW_AF_SEED=16777217 --output "$work/bad4"
expect_bad "FW_AF_LB_PROB + FW_AF_GS_PROB exceeds 1" --quick --param FW_AF_LB_PROB=0.7 --param FW_AF_GS_PROB=0.5 \
  --output "$work/bad4"
expect_bad "'melt': unknown profile (known: physical, lock, paper2023, joint, drift)" --quick --failure-profile melt --output "$work/bad4"
[ -e "$work/bad4" ] && fail "a rejected run wrote $work/bad4"
# --print-design prints a design that reads back to the same design, and writes nothing.
"$fwsim" experiment --quick --param FW_RR_P=0.06 --print-design > "$work/quick.toml"
grep -q "FW_RR_P = 0.06" "$work/quick.toml" || fail "--print-design lacks the --param: $(cat "$work/quick.toml")"
"$fwsim" experiment --design "$work/quick.toml" --print-design > "$work/quick2.toml"
cmp -s "$work/quick.toml" "$work/quick2.toml" || fail "--print-design does not round-trip"
# The shipped example design reads and round-trips.
example="$(dirname "$0")/../../sim/experiment/designs/example.toml"
"$fwsim" experiment --design "$example" --print-design > "$work/example.toml" || fail "the example design is rejected"
"$fwsim" experiment --design "$work/example.toml" --print-design | cmp -s - "$work/example.toml" ||
  fail "the example design does not round-trip"
echo 'seeds = 1
bogus = 2' > "$work/bad.toml"
expect_bad "bad.toml: bogus: unknown key" --design "$work/bad.toml" --output "$work/bad4"
# The other subcommands check --param the same way.
set +e
"$fwsim" params --param FW_AF_LB_PROB=0.7 --param FW_AF_GS_PROB=0.5 > "$work/bad.txt" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "exceeds 1" "$work/bad.txt" || fail "params accepted LB + GS > 1: $(cat "$work/bad.txt")"
set +e
"$fwsim" fly --seed -1 > "$work/bad.txt" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q -- "--seed -1: must be >= 0" "$work/bad.txt" || fail "fly --seed -1: $(cat "$work/bad.txt")"
# fly flies the experiment's plans.
"$fwsim" fly --plan hilbert --duration 20 > "$work/fly.txt" || fail "fly --plan hilbert failed"
grep -q "plan hilbert" "$work/fly.txt" || fail "fly --plan hilbert: $(cat "$work/fly.txt")"
echo "quick experiment: outputs, resume, fault recording and bad input all as expected"
