// SPDX-License-Identifier: MIT
// libFuzzer target: the experiment design file reader (sim/experiment/design_file.hpp). A design
// it accepts must print (design_toml) to a file that reads back to the same design.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/experiment/design_file.hpp"
#include "sim/experiment/experiment_design.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sim::experiment::ExperimentDesign d =
        sim::experiment::parse_design_toml(text, "fuzz.toml");
    const std::string printed = sim::experiment::design_toml(d);
    const sim::experiment::ExperimentDesign back =
        sim::experiment::parse_design_toml(printed, "printed.toml");
    fuzz::check(sim::experiment::design_difference(d, back).empty(),
                "printed design reads back differently");
    fuzz::check(sim::experiment::design_toml(back) == printed, "printed design prints differently");
  } catch (const sim::experiment::DesignFileError& e) {
    fuzz::check_error_names_input(e.what(), "fuzz.toml");
  }
  return 0;
}
