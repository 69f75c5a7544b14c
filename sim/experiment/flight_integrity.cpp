// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_integrity.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "sim/io/input_file.hpp"
#include "sim/io/json_input.hpp"
#include "sim/io/output_file.hpp"

namespace sim::experiment {
namespace {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 14695981039346656037ULL) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

constexpr std::string_view kSuffixes[] = {".json", ".csv", ".ulg"};

}  // namespace

std::uint64_t design_hash(const ExperimentDesign& design) {
  std::uint64_t h = fnv1a(to_json(design).dump());
  std::error_code ec;
  if (std::filesystem::is_regular_file(design.plan, ec)) {
    try {
      h = fnv1a(io::read_text_file(design.plan), h);
    } catch (const io::InputError&) {
      h = fnv1a("(unreadable plan)", h);
    }
  }
  // Each condition's failure table as it loads now (the hash its flights record).
  for (const ConditionDef& c : design.conditions) {
    if (c.failure_table.empty()) continue;
    try {
      h = fnv1a(fmt::format("{:016x}",
                            failure_table_fnv1a64(load_failure_table_file(c.failure_table).table)),
                h);
    } catch (const FailureInputError&) {
      h = fnv1a("(unreadable failure table)", h);
    }
  }
  return h;
}

void record_integrity(const std::filesystem::path& flights_dir, const std::string& id,
                      std::uint64_t design, std::string_view program) {
  nlohmann::json j;
  j["id"] = id;
  j["design_fnv1a64"] = fmt::format("{:016x}", design);
  j["program"] = program;
  j["files"] = nlohmann::json::object();
  for (std::string_view suffix : kSuffixes) {
    const std::filesystem::path p = flights_dir / (id + std::string(suffix));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    const std::string bytes = io::read_text_file(p, std::size_t{1} << 40U);
    j["files"][p.filename().string()] = {{"bytes", bytes.size()},
                                         {"fnv1a64", fmt::format("{:016x}", fnv1a(bytes))}};
  }
  io::write_file_atomically(flights_dir / (id + ".sum"), j.dump(1) + "\n");
}

std::optional<std::string> integrity_problem(const std::filesystem::path& flights_dir,
                                             const std::string& id, std::uint64_t design,
                                             std::string_view program) {
  const std::filesystem::path sum = flights_dir / (id + ".sum");
  nlohmann::json j;
  try {
    j = io::load_json_file(sum);
    if (j.value("id", std::string()) != id)
      return fmt::format("{}: names flight '{}'", sum.filename().string(),
                         j.value("id", std::string()));
    if (j.value("design_fnv1a64", std::string()) != fmt::format("{:016x}", design)) {
      return "recorded for another design, .plan or failure table (the design, the plan's or a "
             "failure table's content changed)";
    }
    if (!j.contains("program"))
      return "flown by an earlier build of fwsim, which did not record itself";
    if (j.at("program").get<std::string>() != program) {
      return fmt::format("flown by another build of fwsim ({}, not {})",
                         j.at("program").get<std::string>(), program);
    }
    const nlohmann::json& files = j.at("files");
    if (!files.is_object() || !files.contains(id + ".json")) return "no record of the result file";
    for (std::string_view suffix : kSuffixes) {
      const std::string name = id + std::string(suffix);
      const std::filesystem::path p = flights_dir / name;
      std::error_code ec;
      const bool exists = std::filesystem::is_regular_file(p, ec);
      if (!files.contains(name)) {
        if (exists) return fmt::format("{}: not recorded", name);
        continue;
      }
      if (!exists) return fmt::format("{}: missing", name);
      const std::string bytes = io::read_text_file(p, std::size_t{1} << 40U);
      const std::uint64_t want = files.at(name).at("bytes").get<std::uint64_t>();
      if (bytes.size() != want)
        return fmt::format("{}: {} bytes, recorded {}", name, bytes.size(), want);
      if (files.at(name).at("fnv1a64").get<std::string>() != fmt::format("{:016x}", fnv1a(bytes))) {
        return fmt::format("{}: content differs from the recorded hash", name);
      }
    }
  } catch (const io::InputError& e) {
    return e.what();
  } catch (const nlohmann::json::exception&) {
    return fmt::format("{}: malformed", sum.filename().string());
  }
  return std::nullopt;
}

std::optional<std::string> recorded_program(const std::filesystem::path& flights_dir,
                                            const std::string& id) {
  try {
    const nlohmann::json j = io::load_json_file(flights_dir / (id + ".sum"));
    if (j.contains("program") && j.at("program").is_string())
      return j.at("program").get<std::string>();
  } catch (const io::InputError&) {
  } catch (const nlohmann::json::exception&) {
  }
  return std::nullopt;
}

}  // namespace sim::experiment
