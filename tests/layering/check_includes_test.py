#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The include check must be able to fail: a small tree with one allowed and one forbidden include
per rule, and the tree's own layout (the mps2 backend once included hal/stm32f7/)."""
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_includes  # noqa: E402


def tree(files):
    d = tempfile.TemporaryDirectory()
    for rel, text in files.items():
        p = pathlib.Path(d.name) / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return d


class CheckIncludesTest(unittest.TestCase):
    def test_allowed_includes_pass(self):
        with tree({
            "hal/clock.hpp": '#include <cstdint>\n',
            "hal/cortex_m7/mmio.hpp": '#include "hal/clock.hpp"\n',
            "hal/mps2/uart.hpp": '#include "hal/mps2/map.hpp"\n#include "hal/cortex_m7/mmio.hpp"\n',
            "hal/stm32f7/gpio.cpp": '#include "hal/stm32f7/gpio.hpp"\n#include <gtest/gtest.h>\n',
            "hal/host/sim_clock.hpp": '#include "hal/clock.hpp"\n#include "shared/core/time.hpp"\n',
            "shared/control/pid.hpp": '#include "shared/core/math.hpp"\n#include <Eigen/Core>\n',
        }) as root:
            self.assertEqual(check_includes.violations(root), [])

    def test_each_rule_fails(self):
        with tree({
            "hal/clock.hpp": '#include "hal/cortex_m7/mmio.hpp"\n',
            "hal/cortex_m7/mmio.hpp": '#include "hal/stm32f7/rcc.hpp"\n',
            "hal/mps2/systick_clock.hpp": '  #  include "hal/stm32f7/systick_timebase.hpp"\n',
            "hal/stm32f7/gpio.cpp": '#include "firmware/boards/pixhawk4/pins.hpp"\n',
            "hal/host/sim_clock.hpp": '#include "hal/cortex_m7/mmio.hpp"\n',
            "shared/control/pid.hpp": '#include <hal/rc_input.hpp>\n',
        }) as root:
            found = check_includes.violations(root)
        self.assertEqual(len(found), 6, found)
        self.assertTrue(any(f.startswith("hal/mps2/systick_clock.hpp:1: includes hal/stm32f7/") for f in found))
        self.assertTrue(any(f.startswith("shared/control/pid.hpp:1: includes hal/rc_input.hpp") for f in found))

    def test_nested_hal_header_is_not_an_interface(self):
        with tree({"hal/mps2/x.hpp": '#include "hal/host/actuator_sink.hpp"\n', "shared/a.hpp": ""}) as root:
            self.assertEqual(len(check_includes.violations(root)), 1)


if __name__ == "__main__":
    unittest.main()
