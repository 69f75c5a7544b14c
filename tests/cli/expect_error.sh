#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a command that must fail cleanly: exit status STATUS (not a signal, not 0) and a message
# on stderr matching REGEX (grep -E).
#   expect_error.sh STATUS REGEX COMMAND [ARGS...]
set -u
want=$1 regex=$2
shift 2
err=$(mktemp)
"$@" > /dev/null 2> "$err"
rc=$?
msg=$(cat "$err")
rm -f "$err"
if [[ "$rc" -ne "$want" ]]; then
  echo "expect_error: '$*' exited $rc, want $want; stderr: $msg"
  exit 1
fi
if ! grep -qE -- "$regex" <<< "$msg"; then
  echo "expect_error: '$*' stderr does not match '$regex': $msg"
  exit 1
fi
echo "expect_error: '$*' -> exit $rc: $msg"
