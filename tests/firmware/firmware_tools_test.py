#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Host tests of the image tools: the .px4 writer and the PX4-bootloader uploader, the latter over a
pty pair against a simulated bootloader (fake_px4_bootloader.py). Expected values come from the
protocol and CRC definitions, not from the tools' output."""
import argparse
import base64
import json
import os
import random
import sys
import tempfile
import unittest
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def _args():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tools", default=os.path.join(HERE, "..", "..", "firmware", "tools"))
    known, rest = ap.parse_known_args()
    return known, rest


ARGS, REST = _args()
sys.path.insert(0, os.path.abspath(ARGS.tools))
sys.path.insert(0, HERE)
import fake_px4_bootloader as fake  # noqa: E402
import px_mkfw  # noqa: E402
import px_uploader  # noqa: E402


class Crc(unittest.TestCase):
    def test_table_entries_match_the_polynomial(self):
        # Byte 0x01 from state 0 is table entry 1 of the reflected 0xEDB88320 table: 0x77073096.
        self.assertEqual(px_uploader.crc32_px4(b"\x01"), 0x77073096)
        self.assertEqual(px_uploader.crc32_px4(b"\x00"), 0)  # state 0, entry 0: no final XOR

    def test_equals_zlib_without_pre_and_post_inversion(self):
        # zlib's CRC-32 inverts before and after; starting it at ~0 undoes the first inversion.
        data = random.Random(1).randbytes(1000)
        self.assertEqual(px_uploader.crc32_px4(data), zlib.crc32(data, 0xFFFFFFFF) ^ 0xFFFFFFFF)

    def test_expected_crc_pads_to_4_then_to_flash_size_with_ff(self):
        self.assertEqual(px_uploader.expected_crc(b"\x01\x02", 8),
                         px_uploader.crc32_px4(b"\x01\x02" + b"\xff" * 6))


class Px4File(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.bin = os.path.join(self.dir.name, "fw.bin")
        self.px4 = os.path.join(self.dir.name, "fw.px4")
        self.image = random.Random(2).randbytes(1001)
        with open(self.bin, "wb") as f:
            f.write(self.image)

    def tearDown(self):
        self.dir.cleanup()

    def test_round_trip_and_fields(self):
        self.assertEqual(px_mkfw.main(["--image", self.bin, "--output", self.px4, "--board-id", "50"]), 0)
        with open(self.px4, encoding="utf-8") as f:
            fw = json.load(f)
        self.assertEqual(fw["magic"], "PX4FWv1")
        self.assertEqual(fw["board_id"], 50)
        self.assertEqual(fw["image_size"], 1001)
        self.assertEqual(fw["image_maxsize"], 2064384)
        self.assertEqual(fw["mav_autopilot"], 12)
        # 1001 bytes padded with three 0xFF to 1004.
        self.assertEqual(zlib.decompress(base64.b64decode(fw["image"])), self.image + b"\xff\xff\xff")
        header, image = px_mkfw.load(self.px4)
        self.assertEqual(image[:1001], self.image)

    def test_reproducible(self):
        def build():
            px_mkfw.main(["--image", self.bin, "--output", self.px4])
            with open(self.px4, "rb") as f:
                return f.read()
        self.assertEqual(build(), build())

    def test_image_larger_than_maxsize_is_rejected(self):
        self.assertEqual(px_mkfw.main(["--image", self.bin, "--output", self.px4, "--image-maxsize", "1000"]), 1)
        self.assertFalse(os.path.exists(self.px4))

    def test_bad_files_name_the_problem(self):
        with open(self.px4, "w", encoding="utf-8") as f:
            json.dump({"magic": "nope", "board_id": 50, "image_size": 4, "image_maxsize": 8, "image": ""}, f)
        with self.assertRaisesRegex(ValueError, "magic"):
            px_mkfw.load(self.px4)
        with open(self.px4, "w", encoding="utf-8") as f:
            json.dump({"magic": "PX4FWv1", "board_id": 50, "image_size": 4, "image_maxsize": 8,
                       "image": "!!notbase64"}, f)
        with self.assertRaisesRegex(ValueError, "does not decode"):
            px_mkfw.load(self.px4)


class Upload(unittest.TestCase):
    def setUp(self):
        self.master, self.slave = os.openpty()
        self.port = px_uploader.SerialPort(os.ttyname(self.slave))
        self.image = random.Random(3).randbytes(3001)  # 3001: not a multiple of 4 nor of 252
        self.fw = {"board_id": 50}
        self.bl = None
        self.log = []

    def tearDown(self):
        if self.bl:
            self.bl.stop()
        self.port.close()
        os.close(self.slave)
        os.close(self.master)

    def start(self, **kw):
        self.bl = fake.FakeBootloader(self.master, flash_size=8192, **kw).start()
        return self.bl

    def run_upload(self):
        px_uploader.upload(self.port, self.fw, self.image, log=self.log.append)

    def test_uploads_verifies_and_boots(self):
        bl = self.start()
        self.run_upload()
        padded = self.image + b"\xff" * 3
        self.assertTrue(bl.booted)
        self.assertEqual(bytes(bl.flash), padded + b"\xff" * (8192 - len(padded)))
        self.assertEqual(bl.word0_at_crc, b"\xff\xff\xff\xff", "first word held back until BOOT")
        self.assertTrue(all(n <= 252 and n % 4 == 0 for n in bl.chunk_sizes))
        self.assertEqual(sum(bl.chunk_sizes), 3004)
        # Order: sync, four device queries, erase, programming, CRC, boot.
        c = bl.commands
        self.assertEqual(c[0], fake.GET_SYNC)
        self.assertEqual(c[1:5], [fake.GET_DEVICE] * 4)
        self.assertEqual(c[5], fake.CHIP_ERASE)
        self.assertEqual(c[-2:], [fake.GET_CRC, fake.BOOT])

    def test_survives_line_noise_before_sync(self):
        bl = self.start(noise=bytes(range(0x80, 0xA0)))
        self.run_upload()
        self.assertTrue(bl.booted)

    def test_wrong_board_is_refused_before_erase(self):
        bl = self.start(board_id=9)
        with self.assertRaisesRegex(px_uploader.UploadError, "board id 50, the board is 9"):
            self.run_upload()
        self.assertNotIn(fake.CHIP_ERASE, bl.commands)

    def test_crc_mismatch_is_not_booted(self):
        bl = self.start(corrupt_offset=1000)
        with self.assertRaisesRegex(px_uploader.UploadError, "CRC mismatch"):
            self.run_upload()
        self.assertFalse(bl.booted)

    def test_erase_failure_is_reported(self):
        self.start(fail_erase=True)
        with self.assertRaisesRegex(px_uploader.UploadError, "erase: the bootloader reports failure"):
            self.run_upload()

    def test_silent_bootloader_times_out(self):
        self.start(silent=True)
        with self.assertRaisesRegex(px_uploader.UploadError, "sync: no valid reply .* after 3 attempts"):
            self.run_upload()

    def test_image_too_large_for_flash(self):
        bl = self.start()
        self.image = bytes(9000)
        with self.assertRaisesRegex(px_uploader.UploadError, "does not fit"):
            self.run_upload()
        self.assertNotIn(fake.CHIP_ERASE, bl.commands)

    def test_chunk_rules_enforced_by_the_bootloader(self):
        bl = self.start()
        client = px_uploader.Bootloader(self.port)
        client.sync()
        client.erase()
        # A 6-byte chunk breaks the multiple-of-4 rule: the uploader refuses to send it...
        with self.assertRaises(ValueError):
            client.program(bytes(6))
        # ...and a bootloader that receives one answers INVALID, which the uploader reports.
        self.port.write(bytes([fake.PROG_MULTI, 6]) + bytes(6) + bytes([fake.EOC]))
        with self.assertRaisesRegex(px_uploader.UploadError, "invalid"):
            client._expect_sync("program")
        self.assertEqual(bl.chunk_sizes, [])


class CommandLine(unittest.TestCase):
    def test_bad_inputs_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            bogus = os.path.join(d, "x.px4")
            with open(bogus, "w") as f:
                f.write("not json")
            self.assertEqual(px_uploader.main([bogus, "--port", "/dev/null"]), 2)
            self.assertEqual(px_mkfw.main(["--image", os.path.join(d, "missing.bin"), "--output", bogus]), 2)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + REST, verbosity=2)
