#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Uploads a .px4 firmware file through the PX4 bootloader (protocol rev 5) over a serial port.

Sequence: sync -> identify (bootloader revision, board id, board revision, flash size) -> erase ->
program (PROG_MULTI chunks of at most 252 bytes, a multiple of 4) -> verify (GET_CRC: CRC-32 with
the reflected polynomial 0xEDB88320, initial state 0, no final XOR, over the image padded with 0xFF
to the flash size) -> boot. The bootloader holds the image's first word back and writes it only on
BOOT, so an interrupted upload never leaves a bootable half image.
Exit status: 0 uploaded, 1 protocol or verification error, 2 bad input.
The board must already be in its bootloader (power-cycle it, or `reboot -b` on the console).
Python standard library only (termios), no pyserial.
"""
import argparse
import os
import select
import sys
import termios
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import px_mkfw  # noqa: E402

# Protocol bytes (PX4-Bootloader bl.c).
INSYNC, EOC = 0x12, 0x20
OK, FAILED, INVALID, BAD_SILICON_REV = 0x10, 0x11, 0x13, 0x14
GET_SYNC, GET_DEVICE, CHIP_ERASE, PROG_MULTI, GET_CRC, BOOT = 0x21, 0x22, 0x23, 0x27, 0x29, 0x30
INFO_BL_REV, INFO_BOARD_ID, INFO_BOARD_REV, INFO_FLASH_SIZE = 1, 2, 3, 4
BL_REV_MIN, BL_REV_MAX = 2, 5
PROG_MULTI_MAX = 252
ERASE_TIMEOUT_S = 30.0


class UploadError(Exception):
    """A protocol, device or verification failure, with a message for the user."""


def _make_crc_table():
    table = []
    for n in range(256):
        c = n
        for _ in range(8):
            c = (c >> 1) ^ 0xEDB88320 if c & 1 else c >> 1
        table.append(c)
    return table


_CRC_TABLE = _make_crc_table()


def crc32_px4(data: bytes, state: int = 0) -> int:
    """The bootloader's CRC-32: reflected 0xEDB88320, initial state 0, no final XOR."""
    for b in data:
        state = _CRC_TABLE[(state ^ b) & 0xFF] ^ (state >> 8)
    return state


def expected_crc(image: bytes, flash_size: int) -> int:
    padded = image + b"\xff" * ((4 - len(image) % 4) % 4)
    return crc32_px4(padded + b"\xff" * (flash_size - len(padded)))


class SerialPort:
    """Raw, non-canonical tty (a USB CDC device, a UART adapter, or a pty in tests)."""

    _BAUDS = {9600: termios.B9600, 57600: termios.B57600, 115200: termios.B115200,
              230400: termios.B230400, 921600: getattr(termios, "B921600", termios.B115200)}

    def __init__(self, path: str, baud: int = 115200):
        if baud not in self._BAUDS:
            raise ValueError(f"--baud {baud}: unsupported (use one of {sorted(self._BAUDS)})")
        try:
            self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        except OSError as e:
            raise ValueError(f"--port {path}: cannot open: {e.strerror}") from e
        try:
            attrs = termios.tcgetattr(self.fd)
        except termios.error as e:
            os.close(self.fd)
            raise ValueError(f"--port {path}: not a serial port") from e
        attrs[0] = 0                                    # iflag: no translation, no flow control
        attrs[1] = 0                                    # oflag: raw output
        attrs[2] = termios.CS8 | termios.CREAD | termios.CLOCAL
        attrs[3] = 0                                    # lflag: non-canonical, no echo
        attrs[4] = attrs[5] = self._BAUDS[baud]
        attrs[6][termios.VMIN] = 0
        attrs[6][termios.VTIME] = 0
        termios.tcsetattr(self.fd, termios.TCSANOW, attrs)
        termios.tcflush(self.fd, termios.TCIOFLUSH)

    def write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            n = os.write(self.fd, view)
            view = view[n:]

    def read(self, n: int, timeout: float) -> bytes:
        out = bytearray()
        deadline = time.monotonic() + timeout
        while len(out) < n:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready, _, _ = select.select([self.fd], [], [], left)
            if ready:
                chunk = os.read(self.fd, n - len(out))
                if not chunk:
                    break
                out += chunk
        return bytes(out)

    def discard_input(self) -> None:
        termios.tcflush(self.fd, termios.TCIFLUSH)

    def close(self) -> None:
        os.close(self.fd)


class Bootloader:
    """The uploader side of the protocol, over anything with write(bytes) and read(n, timeout)."""

    def __init__(self, port, timeout: float = 1.0):
        self.port = port
        self.timeout = timeout

    def _expect_sync(self, what: str, timeout: float = None) -> None:
        reply = self.port.read(2, self.timeout if timeout is None else timeout)
        if len(reply) < 2:
            raise UploadError(f"{what}: no reply from the bootloader (timeout)")
        if reply[0] != INSYNC:
            raise UploadError(f"{what}: lost sync (got 0x{reply[0]:02x} instead of INSYNC 0x12)")
        if reply[1] == INVALID:
            raise UploadError(f"{what}: the bootloader rejected the command as invalid")
        if reply[1] == FAILED:
            raise UploadError(f"{what}: the bootloader reports failure")
        if reply[1] == BAD_SILICON_REV:
            raise UploadError(f"{what}: bad silicon revision")
        if reply[1] != OK:
            raise UploadError(f"{what}: unexpected status 0x{reply[1]:02x}")

    def _int_reply(self, what: str) -> int:
        value = self.port.read(4, self.timeout)
        if len(value) < 4:
            raise UploadError(f"{what}: no reply from the bootloader (timeout)")
        self._expect_sync(what)
        return int.from_bytes(value, "little")

    def sync(self, attempts: int = 3, quiet: float = 0.1) -> None:
        """GET_SYNC until the line is aligned: everything received until the line goes quiet is
        read, and the last two bytes must be INSYNC OK. Noise, or replies to earlier attempts
        that arrive late, are drained this way instead of misaligning the next command."""
        for _ in range(attempts):
            self.port.discard_input()
            self.port.write(bytes([GET_SYNC, EOC]))
            received = self.port.read(2, self.timeout)
            while True:
                more = self.port.read(64, quiet)
                if not more:
                    break
                received += more
            if len(received) >= 2 and received[-2] == INSYNC and received[-1] == OK:
                return
        raise UploadError(f"sync: no valid reply from the bootloader after {attempts} attempts; "
                          "is the board in its bootloader?")

    def get_device(self, param: int) -> int:
        self.port.write(bytes([GET_DEVICE, param, EOC]))
        return self._int_reply(f"get device info {param}")

    def identify(self) -> dict:
        info = {"bl_rev": self.get_device(INFO_BL_REV)}
        if not BL_REV_MIN <= info["bl_rev"] <= BL_REV_MAX:
            raise UploadError(f"bootloader protocol revision {info['bl_rev']} not supported "
                              f"({BL_REV_MIN}..{BL_REV_MAX})")
        info["board_id"] = self.get_device(INFO_BOARD_ID)
        info["board_rev"] = self.get_device(INFO_BOARD_REV)
        info["flash_size"] = self.get_device(INFO_FLASH_SIZE)
        return info

    def erase(self) -> None:
        self.port.write(bytes([CHIP_ERASE, EOC]))
        self._expect_sync("erase", timeout=ERASE_TIMEOUT_S)

    def program(self, image: bytes, progress=None) -> None:
        if len(image) % 4:
            raise ValueError("image length must be a multiple of 4")
        for offset in range(0, len(image), PROG_MULTI_MAX):
            chunk = image[offset:offset + PROG_MULTI_MAX]
            self.port.write(bytes([PROG_MULTI, len(chunk)]) + chunk + bytes([EOC]))
            self._expect_sync(f"program at offset {offset}")
            if progress:
                progress(offset + len(chunk), len(image))

    def get_crc(self) -> int:
        self.port.write(bytes([GET_CRC, EOC]))
        return self._int_reply("get CRC")

    def boot(self) -> None:
        self.port.write(bytes([BOOT, EOC]))
        self._expect_sync("boot")


def upload(port, fw: dict, image: bytes, log=print) -> None:
    """Identify, check, erase, program, verify, boot. Raises UploadError."""
    image = image + b"\xff" * ((4 - len(image) % 4) % 4)
    bl = Bootloader(port)
    bl.sync()
    info = bl.identify()
    log(f"bootloader rev {info['bl_rev']}, board id {info['board_id']} rev {info['board_rev']}, "
        f"flash {info['flash_size']} bytes")
    if info["board_id"] != fw["board_id"]:
        raise UploadError(f"firmware is for board id {fw['board_id']}, the board is {info['board_id']}")
    if len(image) > info["flash_size"]:
        raise UploadError(f"image of {len(image)} bytes does not fit the {info['flash_size']} bytes of flash")
    log("erasing")
    bl.erase()
    log(f"programming {len(image)} bytes")
    bl.program(image)
    crc = bl.get_crc()
    want = expected_crc(image, info["flash_size"])
    if crc != want:
        raise UploadError(f"verify: CRC mismatch (board 0x{crc:08x}, expected 0x{want:08x}); not booting")
    log(f"verified CRC 0x{crc:08x}; booting")
    bl.boot()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("firmware", help=".px4 file (see px_mkfw.py)")
    ap.add_argument("--port", required=True, help="serial device of the bootloader, e.g. /dev/ttyACM0")
    ap.add_argument("--baud", type=int, default=115200)
    a = ap.parse_args(argv)
    try:
        fw, image = px_mkfw.load(a.firmware)
        port = SerialPort(a.port, a.baud)
    except ValueError as e:
        print(f"px_uploader: {e}", file=sys.stderr)
        return 2
    try:
        upload(port, fw, image, log=lambda m: print(f"px_uploader: {m}"))
    except UploadError as e:
        print(f"px_uploader: {e}", file=sys.stderr)
        return 1
    finally:
        port.close()
    print("px_uploader: done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
