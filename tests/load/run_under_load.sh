#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs the selected tests of a build tree while busy loops keep every core but one saturated, so
# that a test which depends on wall-clock speed (a frame count over real time, a time-out that
# is too tight) fails here instead of on a busy CI machine.
#   run_under_load.sh CTEST BUILD_DIR LABEL_REGEX [EXCLUDE_LABEL_REGEX]
# FC_LOAD_LOOPS overrides the number of busy loops (default: cores - 1, at least 1). Each loop
# ends by itself after FC_LOAD_MAX_S (default 1800 s) even if this script is killed; the script
# stops them when the tests are done, and fails if a loop was not running to the end.
set -u
ctest=$1 build=$2 labels=$3 exclude=${4:-}
cores=$(nproc)
loops=${FC_LOAD_LOOPS:-$((cores > 1 ? cores - 1 : 1))}
max_s=${FC_LOAD_MAX_S:-1800}

pids=()
stop_load() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  pids=()
}
trap stop_load EXIT
for _ in $(seq 1 "$loops"); do
  timeout --signal=KILL "$max_s" bash -c 'while :; do :; done' &
  pids+=($!)
done
echo "run_under_load: $loops busy loop(s) on $cores core(s), pids ${pids[*]}"

args=(--test-dir "$build" -L "$labels" --output-on-failure -j 1)
[[ -n "$exclude" ]] && args+=(-LE "$exclude")
"$ctest" "${args[@]}"
rc=$?

alive=0
for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=$((alive + 1)); done
stop_load
if [[ "$alive" -ne "$loops" ]]; then
  echo "run_under_load: only $alive of $loops busy loops lasted to the end (raise FC_LOAD_MAX_S): the load did not hold"
  exit 1
fi
echo "run_under_load: ctest exit $rc under load"
exit $rc
