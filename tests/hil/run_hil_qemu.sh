#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# HIL test 2 (firmware in the loop): QEMU runs the mps2-an500 image with its UART0 on a
# TCP socket to `fwsim hil`, which sends PX4's HIL set (HIL_SENSOR, HIL_GPS: its default sensor
# mode); the plane aligns its onboard estimator on the ground, launches and flies fw::kHilMission on
# the estimate with the failure chain on (the console's perf table and fwsim's "hil firmware perf"
# line give the estimator's QEMU instructions, `estimator` / `ekf_max`, `ekf_avg`); fwsim --compare
# flies the in-process SITL reference (on its estimator, the same seed) and fails unless the
# failure timeline is identical and the track within the tolerance. Then node-mavlink decodes the
# capture of both directions (check_hil_mavlink.cjs). QEMU counts instructions
# (-icount shift=0,align=off,sleep=off) and the link is lock-step: the flight is deterministic.
# Exit 77 (ctest: skipped) when QEMU or the image is missing.
#   run_hil_qemu.sh QEMU IMAGE FWSIM NODE CHECK_CJS WORK_DIR PORT TOLERANCE_M
set -u
qemu=$1 image=$2 fwsim=$3 node=$4 check=$5 work=$6 port=$7 tolerance=$8
on_s=20 off_s=70 seed=7 duration=90

if [[ ! -x "$qemu" ]]; then echo "run_hil_qemu: qemu-system-arm not found: skipped"; exit 77; fi
if [[ ! -f "$image" ]]; then
  echo "run_hil_qemu: image $image missing (build the qemu-m7 preset, or set FC_HIL_QEMU_IMAGE): skipped"
  exit 77
fi
mkdir -p "$work"
rm -f "$work"/*.bin "$work"/*.log "$work"/*.csv

# The reply time-out only bounds a hung image: on a loaded machine a QEMU step has taken over 2 s
# of wall time (fwsim's default), and a missed reply holds the last commands, which changes the
# flight. 30 s per step, 3 in a row: a hung image still ends the test in about 2 minutes.
"$fwsim" hil --port "$port" --accept-timeout 60 --reply-timeout 30000 --seed "$seed" --duration "$duration" \
  --failure-switch "$on_s:$off_s" --compare --track-tolerance "$tolerance" \
  --log "$work/hil.csv" --sitl-log "$work/sitl.csv" \
  --capture-sent "$work/sent_by_sim.bin" --capture-received "$work/sent_by_firmware.bin" \
  > "$work/fwsim.log" 2>&1 &
sim_pid=$!

for _ in $(seq 1 300); do
  grep -q "listening on" "$work/fwsim.log" 2>/dev/null && break
  kill -0 "$sim_pid" 2>/dev/null || break
  sleep 0.1
done
if ! grep -q "listening on" "$work/fwsim.log"; then
  cat "$work/fwsim.log"; echo "run_hil_qemu: fwsim did not start listening"; kill "$sim_pid" 2>/dev/null; exit 1
fi

"$qemu" -M mps2-an500 -cpu cortex-m7 -display none -monitor none \
  -chardev socket,id=hil,host=127.0.0.1,port="$port",nodelay=on -serial chardev:hil \
  -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off \
  -kernel "$image" > "$work/qemu.log" 2>&1 &
qemu_pid=$!

wait "$sim_pid"; sim_rc=$?
# The firmware leaves its main loop on the shutdown command; give it a moment, then stop it.
qemu_rc=
for _ in $(seq 1 100); do
  if ! kill -0 "$qemu_pid" 2>/dev/null; then wait "$qemu_pid"; qemu_rc=$?; break; fi
  sleep 0.1
done
if [[ -z "$qemu_rc" ]]; then kill "$qemu_pid" 2>/dev/null; wait "$qemu_pid" 2>/dev/null; qemu_rc=timeout; fi

echo "---- fwsim hil (exit $sim_rc)"; cat "$work/fwsim.log"
echo "---- qemu (exit $qemu_rc)"; grep -v "^t_us=" "$work/qemu.log"; grep "^t_us=" "$work/qemu.log" | tail -n 2
status=0
[[ "$sim_rc" == 0 ]] || { echo "run_hil_qemu: fwsim hil failed ($sim_rc)"; status=1; }
[[ "$qemu_rc" == 0 ]] || { echo "run_hil_qemu: the firmware did not end cleanly ($qemu_rc)"; status=1; }

if [[ -x "$node" && -f "$work/sent_by_sim.bin" ]]; then
  echo "---- node-mavlink on the capture"
  "$node" "$check" "$work/sent_by_sim.bin" "$work/sent_by_firmware.bin" "$on_s" "$off_s" || status=1
fi
exit $status
