# SPDX-License-Identifier: MIT
"""A simulated PX4 bootloader (protocol rev 5) on one end of a pty, for testing px_uploader.

It models what the uploader must get right: the flash is erased before programming, PROG_MULTI
chunks are at most 252 bytes and a multiple of 4, the first word is held back until BOOT, GET_CRC
covers the whole flash (held word included), and errors come back as INSYNC + FAILED / INVALID.
Faults to inject: wrong board id, a corrupted byte in flash, a failing erase, silence, line noise.
"""
import os
import select
import threading

INSYNC, EOC, OK, FAILED, INVALID = 0x12, 0x20, 0x10, 0x11, 0x13
GET_SYNC, GET_DEVICE, CHIP_ERASE, PROG_MULTI, GET_CRC, BOOT = 0x21, 0x22, 0x23, 0x27, 0x29, 0x30


def _crc_table():
    t = []
    for n in range(256):
        c = n
        for _ in range(8):
            c = (c >> 1) ^ 0xEDB88320 if c & 1 else c >> 1
        t.append(c)
    return t


_T = _crc_table()


def _crc(data, state=0):
    for b in data:
        state = _T[(state ^ b) & 0xFF] ^ (state >> 8)
    return state


class FakeBootloader:
    def __init__(self, fd, flash_size=64 * 1024, board_id=50, board_rev=0, bl_rev=5,
                 corrupt_offset=None, fail_erase=False, silent=False, noise=b""):
        self.fd = fd
        self.flash = bytearray(b"\x00" * flash_size)  # not erased: programming before erase fails
        self.flash_size = flash_size
        self.info = {1: bl_rev, 2: board_id, 3: board_rev, 4: flash_size}
        self.corrupt_offset = corrupt_offset
        self.fail_erase = fail_erase
        self.silent = silent
        self.noise = noise
        self.erased = False
        self.address = 0
        self.first_word = None
        self.booted = False
        self.commands = []          # command bytes in order
        self.chunk_sizes = []
        self.word0_at_crc = None    # what flash word 0 held when GET_CRC ran
        self._stop = threading.Event()
        self._buf = bytearray()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def start(self):
        self.thread.start()
        return self

    def stop(self):
        self._stop.set()
        self.thread.join(timeout=5)

    # --- byte stream -------------------------------------------------------------------------
    def _byte(self):
        while not self._buf:
            if self._stop.is_set():
                raise EOFError
            ready, _, _ = select.select([self.fd], [], [], 0.05)
            if ready:
                try:
                    data = os.read(self.fd, 512)
                except OSError:
                    raise EOFError
                if not data:
                    raise EOFError
                self._buf += data
        b = self._buf[0]
        del self._buf[0]
        return b

    def _reply(self, *parts):
        if not self.silent:
            os.write(self.fd, b"".join(parts))

    def _status(self, status):
        self._reply(bytes([INSYNC, status]))

    def _run(self):
        if self.noise:
            os.write(self.fd, self.noise)
        try:
            while True:
                self._command(self._byte())
        except EOFError:
            return

    # --- protocol ----------------------------------------------------------------------------
    def _command(self, cmd):
        self.commands.append(cmd)
        if cmd == GET_SYNC:
            return self._status(OK if self._byte() == EOC else INVALID)
        if cmd == GET_DEVICE:
            param = self._byte()
            if self._byte() != EOC or param not in self.info:
                return self._status(INVALID)
            return self._reply(self.info[param].to_bytes(4, "little"), bytes([INSYNC, OK]))
        if cmd == CHIP_ERASE:
            if self._byte() != EOC:
                return self._status(INVALID)
            if self.fail_erase:
                return self._status(FAILED)
            self.flash[:] = b"\xff" * self.flash_size
            self.erased, self.address, self.first_word = True, 0, None
            return self._status(OK)
        if cmd == PROG_MULTI:
            n = self._byte()
            data = bytes(self._byte() for _ in range(n))
            if self._byte() != EOC or n == 0 or n > 252 or n % 4:
                return self._status(INVALID)
            self.chunk_sizes.append(n)
            if not self.erased or self.address + n > self.flash_size:
                return self._status(FAILED)
            if self.address == 0:
                # Hold the first word back: the app becomes valid only at BOOT.
                self.first_word = data[:4]
                data = b"\xff\xff\xff\xff" + data[4:]
            self.flash[self.address:self.address + n] = data
            if self.corrupt_offset is not None and self.address <= self.corrupt_offset < self.address + n:
                self.flash[self.corrupt_offset] ^= 0x01
            self.address += n
            return self._status(OK)
        if cmd == GET_CRC:
            if self._byte() != EOC:
                return self._status(INVALID)
            self.word0_at_crc = bytes(self.flash[0:4])
            image = bytearray(self.flash)
            if self.first_word is not None:
                image[0:4] = self.first_word
            return self._reply(_crc(image).to_bytes(4, "little"), bytes([INSYNC, OK]))
        if cmd == BOOT:
            if self._byte() != EOC:
                return self._status(INVALID)
            if self.first_word is not None:
                self.flash[0:4] = self.first_word
            self.booted = True
            return self._status(OK)
        # Unknown command: the real bootloader answers INVALID once the EOC arrives.
        while self._byte() != EOC:
            pass
        return self._status(INVALID)
