// SPDX-License-Identifier: MIT
// libFuzzer target: the airframe loader (sim/physics/airframe_loader.hpp) on the path
// load_airframe takes (sim/io's JSON reader, then the airframe's keys and physical ranges). An
// airframe it accepts must save and load back to the same file.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/io/json_input.hpp"
#include "sim/physics/airframe_loader.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = sim::io::parse_json(text, "fuzz.json");
  } catch (const sim::io::InputError& e) {
    fuzz::check_error_names_input(e.what(), "fuzz.json");
    return 0;
  }
  try {
    const sim::Airframe a = sim::airframe_from_json(doc, "fuzz.json");
    const nlohmann::json saved = sim::airframe_to_json(a);
    fuzz::check(sim::airframe_to_json(sim::airframe_from_json(saved, "saved.json")) == saved,
                "accepted airframe does not load back to itself");
  } catch (const sim::AirframeError& e) {
    fuzz::check_error_names_input(e.what(), "fuzz.json");
  }
  return 0;
}
