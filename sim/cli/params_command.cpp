// SPDX-License-Identifier: MIT
// `fwsim params`: the flight application's parameter table (PX4 names, v1.10 defaults, units,
// bounds), optionally after overrides, as text or JSON.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"

namespace sim::cli {
namespace {

struct Options {
  std::vector<std::string> params;  ///< --param NAME=VALUE
  bool json = false;
  std::string filter;
};

void run(const Options& o) {
  fc::ParamStore store(fw::kParamTable);
  apply_overrides(store, o.params);
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < store.defs().size(); ++i) {
      const fc::ParamDef& d = store.defs()[i];
      if (!o.filter.empty() && d.name.find(o.filter) == std::string_view::npos) continue;
      out.push_back({{"name", d.name},
                     {"type", d.type == fc::ParamType::Int32 ? "INT32" : "FLOAT"},
                     {"value", store.value(i)},
                     {"default", d.default_value},
                     {"min", d.min},
                     {"max", d.max},
                     {"unit", d.unit},
                     {"description", d.description}});
    }
    fmt::print("{}\n", out.dump(2));
    return;
  }
  fmt::print("{:<17} {:>5} {:>12} {:>12} {:>12} {:>12}  {:<7} {}\n", "name", "type", "value",
             "default", "min", "max", "unit", "description");
  for (std::size_t i = 0; i < store.defs().size(); ++i) {
    const fc::ParamDef& d = store.defs()[i];
    if (!o.filter.empty() && d.name.find(o.filter) == std::string_view::npos) continue;
    fmt::print("{:<17} {:>5} {:>12.6g} {:>12.6g} {:>12.6g} {:>12.6g}  {:<7} {}\n", d.name,
               d.type == fc::ParamType::Int32 ? "INT" : "FLOAT", store.value(i), d.default_value,
               d.min, d.max, d.unit, d.description);
  }
  fmt::print("{} parameters\n", store.defs().size());
}

const CommandRegistrar kRegistrar{
    {"params", "Print the parameter table (PX4 names and defaults)", [](CLI::App& sub) {
       auto o = std::make_shared<Options>();
       sub.add_option("--param", o->params,
                      "flight application parameter NAME=VALUE (repeatable; "
                      "checked as `fwsim fly` and `fwsim experiment` check it)");
       sub.add_option("--filter", o->filter, "Only names containing this text");
       sub.add_flag("--json", o->json, "JSON output");
       sub.callback([o] { run(*o); });
     }}};

}  // namespace
}  // namespace sim::cli
