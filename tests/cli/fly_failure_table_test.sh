#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `fwsim fly --failure-table`: a 40 s flight of a user table (ground, AIL_L, AIL_R, AIL_L+RUD)
# visits only the table's states (the CSV log's fail_mask: 0, 1, 2, 9), leaves ground, and prints
# the table in its summary; a bad table is refused before the log is written. Then a 60 s
# experiment flies the table from a design file.
# Usage: fly_failure_table_test.sh <fwsim> <table.json> <work dir>
set -euo pipefail
fwsim=$1
table=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$fwsim" fly --duration 40 --plan rect --failure-switch 5:40 --failure-table "$table" \
  --log "$work/fly.csv" > "$work/summary.txt"
grep -q "failure table: *$table (4 states, fnv1a64 [0-9a-f]\{16\}" "$work/summary.txt" \
  || fail "the summary does not name the table: $(cat "$work/summary.txt")"
python3 - "$work/fly.csv" <<'PY'
import csv, sys
masks = {int(r["fail_mask"]) for r in csv.DictReader(open(sys.argv[1]))}
assert masks <= {0, 1, 2, 9}, f"states outside the table: {sorted(masks - {0, 1, 2, 9})}"
assert masks - {0}, "the chain never left ground"
print("visited masks", sorted(masks))
PY

# Bad table: named, exit 2, nothing written.
echo '{"states": [[], ["AIL_X"]], "matrix": [[1, 0], [1, 0]]}' > "$work/bad.json"
if "$fwsim" fly --failure-table "$work/bad.json" --log "$work/bad.csv" 2> "$work/bad.err"; then
  fail "a bad table was flown"
fi
grep -q "^fwsim: --failure-table: .*bad.json: state 1: unknown actuator" "$work/bad.err" \
  || fail "unexpected message: $(cat "$work/bad.err")"
[ ! -e "$work/bad.csv" ] || fail "the log was written before the table was checked"

# The experiment: a condition names the table relative to its design file; the result records
# the table's hash (the one fly prints) and its timeline stays in the table; an edited table is
# flown again on resume.
cp "$table" "$work/t.json"
cat > "$work/d.toml" <<'TOML'
seeds = 1
plan = "rect"
duration_s = 60
failure_on_s = 5

[[controller]]
name = "pid"

[[condition]]
name = "table"
failure = true
failure_table = "t.json"
TOML
run() { "$fwsim" experiment --design "$work/d.toml" --output "$work/out" --jobs 1 --no-progress \
  --no-report; }
run > "$work/run1.txt"
hash=$(sed -n 's/.*fnv1a64 \([0-9a-f]\{16\}\).*/\1/p' "$work/summary.txt")
python3 - "$work/out/flights/pid_table_s1.json" "$hash" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["failure_table_fnv1a64"] == sys.argv[2], (r["failure_table_fnv1a64"], sys.argv[2])
masks = {e[2] for e in r["timeline"]}
assert masks <= {0, 1, 2, 9}, f"states outside the table: {sorted(masks)}"
assert masks - {0}, "the chain never left ground"
PY
run | grep -q "0 flown, 1 resumed" || fail "an unchanged table was not resumed"
sed -i 's/\[0.4, 0.3, 0.3, 0.0\]/[0.5, 0.2, 0.3, 0.0]/' "$work/t.json"
run > "$work/run3.txt"
grep -q "1 flown, 0 resumed" "$work/run3.txt" || fail "an edited table was resumed: $(cat "$work/run3.txt")"
echo ok
