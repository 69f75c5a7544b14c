#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Firmware test in QEMU mps2-an500: the HIL link goes silent. This script is the simulator on
# UART0 (a TCP socket), in lock-step: it sends STATES periods (RC_CHANNELS + HIL_STATE_QUATERNION,
# 4 ms apart) and waits for the firmware's HIL_ACTUATOR_CONTROLS to each, then sends nothing.
# Once no state came for FW_FS_STATE_T (0.5 s of its instruction-counted clock) the firmware must
# set the outputs to their safe values and log the loss, on the console and as a STATUSTEXT on
# the link; then the script sends the shutdown command and the image prints its summary.
#   hil_silence_test.py QEMU IMAGE
# Nothing here depends on how fast QEMU or this script runs: every state is answered before the
# next is sent, and the silence lasts until the firmware reports the loss. The board's clock is
# QEMU's instruction count (-icount shift=0); while it polls for the next state its clock runs,
# so a host that stalls for over 0.5 s of polling (about a second here) makes the firmware log a
# loss and a return mid-stream, which it must also log on both paths; that is checked, not failed.
import re
import socket
import struct
import subprocess
import sys
import time

STATES = 100  # 0.4 s of flight
WAIT_S = 120  # real-time bound on every wait (a stuck image, not a slow host)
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


def period(k, seq):
    """The k-th period's frames (k >= 1): RC_CHANNELS, then the state that closes the step."""
    t_us = k * 4000
    rc = struct.pack("<I18H2B", t_us // 1000, *([1500, 1500, 1000] + [1500] * 4 + [1000] + [0] * 10), 8, 255)
    out = frame(seq, 65, 118, rc)
    # Level, 50 m above home after the first state, 15 m/s north.
    alt_mm = 488000 + (50000 if k > 1 else 0)
    st = struct.pack("<Q4f3f3i8h", t_us, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                     473977418, 85455939, alt_mm, 1500, 0, 0, 1500, 1500, 0, 0, -1000)
    return t_us, out + frame(seq + 1, 115, 4, st)


def shutdown(seq):
    """COMMAND_LONG MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(param1 = 2) to system 1, component 1."""
    return frame(seq, 76, 152, struct.pack("<7fHBBB", 2.0, 0, 0, 0, 0, 0, 0, 246, 1, 1, 0))


class Link:
    """The firmware's bytes as they come, with MAVLink v2 frames picked out of them."""

    def __init__(self, conn):
        self.conn = conn
        self.data = bytearray()
        self.pos = 0

    def frames(self):
        while True:
            start = self.data.find(b"\xfd", self.pos)
            if start < 0 or len(self.data) < start + 10:
                return
            n = self.data[start + 1]
            end = start + 10 + n + 2 + (13 if self.data[start + 2] & 1 else 0)
            if len(self.data) < end:
                return
            msgid = int.from_bytes(self.data[start + 7:start + 10], "little")
            self.pos = end
            yield msgid, bytes(self.data[start + 10:start + 10 + n])

    def wait_for(self, match, what):
        deadline = time.monotonic() + WAIT_S
        while True:
            for msgid, payload in self.frames():
                if match(msgid, payload):
                    return
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no {what} within {WAIT_S} s")
            self.conn.settimeout(left)
            chunk = self.conn.recv(4096)
            if not chunk:
                raise ConnectionError(f"the firmware closed the link while waiting for {what}")
            self.data += chunk


def reply_to(t_us):
    # HIL_ACTUATOR_CONTROLS (#93): time_usec first; MAVLink 2 may trim trailing zeros of the payload.
    return lambda msgid, p: msgid == 93 and int.from_bytes(p[:8].ljust(8, b"\0"), "little") == t_us


def state_lost(msgid, p):
    return msgid == 253 and b"HIL state lost, outputs safe" in p


def last(matches):
    found = None
    for found in matches:
        pass
    return found


def main():
    qemu, image = sys.argv[1], sys.argv[2]
    server = socket.create_server(("127.0.0.1", 0))
    port = server.getsockname()[1]
    args = [qemu, "-M", "mps2-an500", "-cpu", "cortex-m7", "-display", "none", "-monitor", "none",
            "-chardev", f"socket,id=hil,host=127.0.0.1,port={port},nodelay=on", "-serial", "chardev:hil",
            "-semihosting-config", "enable=on,target=native", "-icount", "shift=0,align=off,sleep=off",
            "-kernel", image]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    link_error = None
    link = None
    try:
        server.settimeout(WAIT_S)
        conn, _ = server.accept()
        link = Link(conn)
        seq = 0
        for k in range(1, STATES + 1):
            t_us, frames = period(k, seq)
            seq += 2
            conn.sendall(frames)
            link.wait_for(reply_to(t_us), f"actuator reply to the state at {t_us} us")
        link.wait_for(state_lost, "STATUSTEXT 'HIL state lost' after the silence")
        conn.sendall(shutdown(seq))
        conn.settimeout(WAIT_S)
        while chunk := conn.recv(4096):  # to the end: QEMU closes the link when the image exits
            link.data += chunk
        console, _ = proc.communicate(timeout=WAIT_S)
    except (OSError, TimeoutError, ConnectionError, subprocess.TimeoutExpired) as e:
        link_error = str(e)
        proc.kill()
        console, _ = proc.communicate()
    out = bytes(link.data) if link else b""  # the firmware's MAVLink bytes
    text = console.decode("latin-1")  # the console (semihosting)
    returncode = proc.returncode
    fails = [f"link: {link_error}"] if link_error else []
    if returncode != 0:
        fails.append(f"exit code {returncode}")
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
