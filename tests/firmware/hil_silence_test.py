#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Firmware test in QEMU mps2-an500: the HIL link goes silent. UART0 (QEMU's stdio) is fed a
# recorded lock-step stream of STATES periods (RC_CHANNELS + HIL_STATE_QUATERNION, 4 ms apart),
# then nothing: the firmware ticks the flight application on each state, and once no state came
# for FW_FS_STATE_T (0.5 s of its instruction-counted clock) it must set the outputs to their
# safe values and log the loss, on the console and as a STATUSTEXT on the link.
#   hil_silence_test.py QEMU IMAGE
# Time is QEMU's instruction count (-icount shift=0, sleep=off): every run is the same.
import re
import struct
import subprocess
import sys
import tempfile

STATES = 100          # 0.4 s of flight
LOOPS = STATES + 400  # 1.6 s more of board time: the loss (after 0.5 s) is inside


def crc_x25(data, crc=0xFFFF):
    for b in data:
        tmp = (b ^ crc) & 0xFF
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


def frame(seq, msgid, crc_extra, payload):
    header = bytes([len(payload), 0, 0, seq & 0xFF, 0, 0, msgid & 0xFF, (msgid >> 8) & 0xFF, msgid >> 16])
    crc = crc_x25(header + payload + bytes([crc_extra]))
    return b"\xfd" + header + payload + struct.pack("<H", crc)


def stream():
    out = bytearray()
    seq = 0
    for k in range(1, STATES + 1):
        t_us = k * 4000
        rc = struct.pack("<I18H2B", t_us // 1000, *([1500, 1500, 1000] + [1500] * 4 + [1000] + [0] * 10), 8, 255)
        out += frame(seq, 65, 118, rc)
        seq += 1
        # Level, 50 m above home after the first state, 15 m/s north.
        alt_mm = 488000 + (50000 if k > 1 else 0)
        st = struct.pack("<Q4f3f3i8h", t_us, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                         473977418, 85455939, alt_mm, 1500, 0, 0, 1500, 1500, 0, 0, -1000)
        out += frame(seq, 115, 4, st)
        seq += 1
    return bytes(out)


def main():
    qemu, image = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryFile() as src:
        src.write(stream())
        src.seek(0)
        args = [qemu, "-M", "mps2-an500", "-cpu", "cortex-m7", "-display", "none", "-serial", "stdio",
                "-monitor", "none", "-semihosting-config", "enable=on,target=native",
                "-icount", "shift=0,align=off,sleep=off", "-kernel", image, "-append", f"loops={LOOPS}"]
        run = subprocess.run(args, stdin=src, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
    out = run.stdout  # the console (semihosting) and the firmware's MAVLink bytes, interleaved
    text = out.decode("latin-1")
    fails = []
    if run.returncode != 0:
        fails.append(f"exit code {run.returncode}")
    m = re.search(r"hil states=(\d+)", text)
    if not m or int(m.group(1)) != STATES:
        fails.append(f"expected {STATES} states taken, got {m.group(1) if m else 'no summary'}")
    # The console line: board time of the loss, and the safe (disarmed) pulses, PWM_AUX_DISARMED.
    line = re.search(r"failsafe: board_us=(\d+) HIL state lost, outputs safe, PWM disarmed \(us\):((?: \d+){8})", text)
    if not line:
        fails.append("no console line 'failsafe: ... HIL state lost, outputs safe'")
    elif any(int(p) != 1500 for p in line.group(2).split()):
        fails.append(f"safe pulses {line.group(2).strip()}, expected PWM_AUX_DISARMED 1500 on every AUX")
    # The same on the link: STATUSTEXT (#253), severity CRITICAL (2), after the last actuator reply.
    sent = re.search(rb"\xfd(.)\x00\x00.\x01\x01\xfd\x00\x00\x02FS board_ms=(\d+) HIL state lost, outputs safe", out, re.S)
    if not sent:
        fails.append("no STATUSTEXT 'FS board_ms=... HIL state lost, outputs safe' (CRITICAL) on the link")
    elif line and int(sent.group(2)) != int(line.group(1)) // 1000:
        fails.append(f"STATUSTEXT time {sent.group(2)} ms, console {line.group(1)} us")
    if line:
        loss_us = int(line.group(1))
        print(f"hil_silence: {STATES} states, then silence; loss logged at board time {loss_us} us")
    if text.count("HIL state lost") != 2:  # once on the console, once in the STATUSTEXT
        fails.append("the loss must be logged exactly once on each path")
    for f in fails:
        print("hil_silence: FAIL: " + f)
    if fails:
        print(text.encode("ascii", "replace").decode()[-3000:])
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
