// SPDX-License-Identifier: MIT
// libFuzzer target: the QGroundControl .plan reader (sim/plan/qgc_plan.hpp) on the path
// read_plan_file takes (sim/io's JSON reader, then plan_from_json). A plan it accepts must write
// and read back to the same mission.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/io/json_input.hpp"
#include "sim/plan/qgc_plan.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = sim::io::parse_json(text, "fuzz.plan");
  } catch (const sim::io::InputError& e) {
    fuzz::check_error_names_input(e.what(), "fuzz.plan");
    return 0;
  }
  sim::LocalPlan plan;
  try {
    plan = sim::plan_from_json(doc);
  } catch (const sim::PlanFileError&) {
    return 0;  // refused: plan_from_json's messages name the item; read_plan_file adds the file
  }
  // Accepted: what it writes must read back, with no error at all.
  try {
    const sim::LocalPlan back = sim::plan_from_json(sim::plan_to_json(plan));
    fuzz::check(back.items.size() == plan.items.size(),
                "written plan reads back with another item count");
    for (std::size_t k = 0; k < plan.items.size(); ++k) {
      const fc::MissionItem& a = plan.items[k];
      const fc::MissionItem& b = back.items[k];
      fuzz::check(a.command == b.command, "written plan reads back with another command");
      // Written in degrees and read back through the projection: centimetres at 100 km.
      fuzz::check(std::abs(a.north_m - b.north_m) < 0.1F && std::abs(a.east_m - b.east_m) < 0.1F &&
                      std::abs(a.alt_m - b.alt_m) < 0.1F,
                  "written plan reads back at another position");
    }
  } catch (const sim::PlanFileError&) {
    fuzz::check(false, "an accepted plan, written, is refused on reading back");
  }
  return 0;
}
