#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `fwsim hil` against clients that misbehave over real TCP: one that resets the connection after
# the first state, one that stays silent. Each must end with exit 3 and the reason on stderr
# (never SIGPIPE's 141), with the captures written. Judged by status, messages and counts.
#   hil_bad_client_test.sh FWSIM WORK_DIR
set -u
fwsim=$1 work=$2
mkdir -p "$work"
status=0
fail() { echo "hil_bad_client_test: $*"; status=1; }

# run_case NAME CLIENT_MODE: fwsim on a free port, a python client in CLIENT_MODE (reset | silent).
run_case() {
  local name=$1 mode=$2
  local log="$work/$name.log"
  rm -f "$log" "$work/$name".bin
  "$fwsim" hil --port 0 --accept-timeout 60 --boot-timeout 2 --reply-timeout 500 --duration 5 \
    --capture-sent "$work/$name.sent.bin" --capture-received "$work/$name.received.bin" > "$log" 2>&1 &
  local pid=$!
  local port=
  for _ in $(seq 1 600); do
    port=$(sed -n 's/^hil: listening on [0-9.]*:\([0-9]*\)$/\1/p' "$log" 2>/dev/null)
    [[ -n "$port" ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if [[ -z "$port" ]]; then fail "$name: fwsim did not listen"; cat "$log"; kill "$pid" 2>/dev/null; return; fi
  python3 - "$port" "$mode" <<'PY' &
import socket, struct, sys, time
port, mode = int(sys.argv[1]), sys.argv[2]
s = socket.create_connection(("127.0.0.1", port))
if mode == "reset":
    got = b""
    while len(got) < 40:           # the first state's frames have arrived
        chunk = s.recv(4096)
        if not chunk:
            break
        got += chunk
    s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    s.close()                      # RST
else:
    time.sleep(600)                # silent; fwsim gives up first (the test kills us then)
PY
  local client=$!
  wait "$pid"
  local rc=$?
  kill "$client" 2>/dev/null
  wait "$client" 2>/dev/null
  echo "---- $name: fwsim exit $rc"
  cat "$log"
  [[ "$rc" -eq 3 ]] || fail "$name: exit $rc, want 3 (141 is SIGPIPE)"
  [[ -s "$work/$name.sent.bin" ]] || fail "$name: capture of the sent bytes missing or empty"
  [[ -f "$work/$name.received.bin" ]] || fail "$name: capture of the received bytes missing"
}

run_case reset reset
grep -q "fwsim: hil: link lost at step 1: the firmware closed the connection" "$work/reset.log" ||
  fail "reset: no message naming the closed connection"

run_case silent silent
grep -q "fwsim: hil: link lost at step 1: no answer to the first state within 2000 ms" "$work/silent.log" ||
  fail "silent: no message naming the unanswered first state"
[[ $(grep -c "no actuator reply within" "$work/silent.log") -eq 1 ]] ||
  fail "silent: want exactly one wait (the first state's), not three"
exit $status
