#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes a PX4 bootloader firmware file (.px4): JSON with the zlib-compressed, base64 image.

Fields as PX4 v1.10's firmware files have them (px_mkfw.py of v1.10): board_id,
magic "PX4FWv1", description, summary, version, build_time, image_size, image_maxsize, git_identity,
git_hash, board_revision, mav_autopilot (12 = MAV_AUTOPILOT_PX4), image. The image is padded to a
multiple of 4 bytes with 0xFF (as the uploader would) and must fit image_maxsize.
Also reads one back: --check file.px4 prints its header and verifies the image decodes.
"""
import argparse
import base64
import json
import os
import sys
import zlib

MAGIC = "PX4FWv1"
MAV_AUTOPILOT_PX4 = 12


def pad4(data: bytes) -> bytes:
    return data + b"\xff" * ((4 - len(data) % 4) % 4)


def make(image: bytes, board_id: int, board_revision: int, image_maxsize: int, description: str,
         version: str, git_hash: str, build_time: int) -> dict:
    if len(image) == 0:
        raise ValueError("image is empty")
    if len(image) > image_maxsize:
        raise ValueError(f"image is {len(image)} bytes, more than image_maxsize {image_maxsize}")
    return {
        "board_id": board_id,
        "magic": MAGIC,
        "description": description,
        "summary": "fwfail",
        "version": version,
        "build_time": build_time,
        "image_size": len(image),
        "image_maxsize": image_maxsize,
        "git_identity": version,
        "git_hash": git_hash,
        "board_revision": board_revision,
        "mav_autopilot": MAV_AUTOPILOT_PX4,
        "image": base64.b64encode(zlib.compress(pad4(image), 9)).decode("ascii"),
    }


def load(path: str) -> tuple[dict, bytes]:
    """Reads a .px4 file; returns (header, image). Raises ValueError naming what is wrong."""
    try:
        with open(path, encoding="utf-8") as f:
            fw = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise ValueError(f"{path}: not a readable JSON firmware file: {e}") from e
    for key in ("magic", "board_id", "image_size", "image_maxsize", "image"):
        if key not in fw:
            raise ValueError(f"{path}: field '{key}' missing")
    if fw["magic"] != MAGIC:
        raise ValueError(f"{path}: magic is '{fw['magic']}', expected '{MAGIC}'")
    try:
        image = zlib.decompress(base64.b64decode(fw["image"], validate=True))
    except (ValueError, zlib.error) as e:
        raise ValueError(f"{path}: image does not decode (base64 + zlib): {e}") from e
    if len(image) < fw["image_size"] or len(image) > fw["image_size"] + 3:
        raise ValueError(f"{path}: decoded image is {len(image)} bytes, image_size says {fw['image_size']}")
    if len(image) > fw["image_maxsize"]:
        raise ValueError(f"{path}: image of {len(image)} bytes exceeds image_maxsize {fw['image_maxsize']}")
    return fw, image


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--image", help="raw binary (.bin) to wrap")
    ap.add_argument("--output", help=".px4 file to write")
    ap.add_argument("--board-id", type=int, default=50)
    ap.add_argument("--board-revision", type=int, default=0)
    ap.add_argument("--image-maxsize", type=int, default=2064384)
    ap.add_argument("--description", default="")
    ap.add_argument("--version", default="0.0.0")
    ap.add_argument("--git-hash", default="")
    ap.add_argument("--build-time", type=int, default=None,
                    help="seconds since 1970; default SOURCE_DATE_EPOCH or 0, so builds are reproducible")
    ap.add_argument("--check", metavar="PX4", help="read a .px4 file back and print its header")
    a = ap.parse_args(argv)

    if a.check:
        try:
            fw, image = load(a.check)
        except ValueError as e:
            print(f"px_mkfw: {e}", file=sys.stderr)
            return 1
        header = {k: v for k, v in fw.items() if k != "image"}
        print(json.dumps(header, indent=1))
        print(f"image: {len(image)} bytes decoded")
        return 0
    if not a.image or not a.output:
        ap.error("--image and --output are required (or --check)")
    try:
        with open(a.image, "rb") as f:
            image = f.read()
    except OSError as e:
        print(f"px_mkfw: cannot read --image {a.image}: {e}", file=sys.stderr)
        return 2
    build_time = a.build_time if a.build_time is not None else int(os.environ.get("SOURCE_DATE_EPOCH", "0"))
    try:
        fw = make(image, a.board_id, a.board_revision, a.image_maxsize, a.description, a.version, a.git_hash,
                  build_time)
    except ValueError as e:
        print(f"px_mkfw: {a.image}: {e}", file=sys.stderr)
        return 1
    tmp = a.output + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(fw, f, indent=1)
    os.replace(tmp, a.output)  # never leave a half-written firmware file
    print(f"px_mkfw: {a.output}: board_id {a.board_id}, {len(image)} bytes of {a.image_maxsize}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
