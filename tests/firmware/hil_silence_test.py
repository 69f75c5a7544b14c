#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Firmware test in QEMU mps2-an500: the HIL link goes silent. UART0 (QEMU's stdio) is fed a
# recorded lock-step stream of STATES periods (RC_CHANNELS + HIL_STATE_QUATERNION, 4 ms apart),
# then nothing: the firmware ticks the flight application on each state, and once no state came
# for FW_FS_STATE_T (0.5 s of its instruction-counted clock) it must set the outputs to their
# safe values and log the loss, on the console and as a STATUSTEXT on the link.
#   hil_silence_test.py QEMU IMAGE
# The board's clock is QEMU's instruction count (-icount shift=6: 64 ns an instruction, so that the
# 0.5 s the firmware polls the silent UART costs few instructions). QEMU hands the stdin bytes to
# the UART at its own pace, so the board time of the last state (and a state loss while bytes are
# still coming, which the firmware must log too) may vary; what is checked does not depend on it.
import re
import struct
import subprocess
import sys
import tempfile

STATES = 100          # 0.4 s of flight
LOOPS = STATES + 500  # 2 s more of board time: the loss (0.5 s after the last state) is inside
# Disarmed pulses with PX4 v1.10 defaults: PWM_AUX_DISARMED 1500, the throttle (AUX4) PWM_MOTOR_OFF.
SAFE_US = [1500, 1500, 1500, 900, 1500, 1500, 1500, 1500]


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


def last(matches):
    found = None
    for found in matches:
        pass
    return found


def main():
    qemu, image = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryFile() as src:
        src.write(stream())
        src.seek(0)
        args = [qemu, "-M", "mps2-an500", "-cpu", "cortex-m7", "-display", "none", "-serial", "stdio",
                "-monitor", "none", "-semihosting-config", "enable=on,target=native",
                "-icount", "shift=6,align=off,sleep=off", "-kernel", image, "-append", f"loops={LOOPS}"]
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
    line = last(re.finditer(r"failsafe: board_us=(\d+) HIL state lost, outputs safe, PWM disarmed \(us\):((?: \d+){8})", text))
    if not line:
        fails.append("no console line 'failsafe: ... HIL state lost, outputs safe'")
    elif [int(p) for p in line.group(2).split()] != SAFE_US:
        fails.append(f"safe pulses {line.group(2).strip()}, expected the disarmed {SAFE_US}")
    # The same on the link: STATUSTEXT (#253), severity CRITICAL (2), after the last actuator reply.
    sent = last(re.finditer(rb"\xfd(.)\x00\x00.\x01\x01\xfd\x00\x00\x02FS board_ms=(\d+) HIL state lost, outputs safe", out, re.S))
    if not sent:
        fails.append("no STATUSTEXT 'FS board_ms=... HIL state lost, outputs safe' (CRITICAL) on the link")
    elif line and int(sent.group(2)) != int(line.group(1)) // 1000:
        fails.append(f"STATUSTEXT time {sent.group(2)} ms, console {line.group(1)} us")
    if line:
        loss_us = int(line.group(1))
        print(f"hil_silence: {STATES} states, then silence; loss logged at board time {loss_us} us")
    # Each loss is logged once on each path, and the flight ends in the loss (nothing came back).
    lost_console = text.count("HIL state lost, outputs safe, PWM")
    lost_link = len(re.findall(rb"FS board_ms=\d+ HIL state lost, outputs safe", out))
    if lost_console != lost_link or lost_console < 1:
        fails.append(f"losses logged: {lost_console} on the console, {lost_link} on the link")
    if text.rfind("HIL state back") > text.rfind("HIL state lost"):
        fails.append("the last failsafe line is a return of the state, not the final loss")
    for f in fails:
        print("hil_silence: FAIL: " + f)
    if fails:
        print(text.encode("ascii", "replace").decode()[-3000:])
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
