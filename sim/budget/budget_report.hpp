// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sim::budget {

/// One `perf task=...` line of the budget image.
struct TaskCost {
  std::string task;
  std::uint32_t count = 0, min = 0, mean = 0, max = 0;
};

/// One `law name=...` line: a law timed on its own, with the cost reader's overhead and PX4's cost.
struct LawCost {
  std::string name;
  std::uint32_t count = 0, mean = 0, max = 0, overhead = 0, reference = 0;
};

/// What the budget image printed (QEMU's output; other lines are ignored).
struct BudgetLog {
  std::vector<TaskCost> tasks;
  std::vector<LawCost> laws;
  std::uint32_t records = 0;
  std::uint32_t resolution = 0;  ///< instructions per counter step
  std::string opt;               ///< optimisation level of the measured code
  std::uint32_t failure_events = 0;
  std::uint32_t max_failed = 0;
  std::uint32_t rcac_enabled = 0;
  std::optional<std::uint32_t> stack_used, stack_reserved;
};

/// Parses the image's output. Throws std::invalid_argument naming the line and the field that is
/// malformed, or what is missing (no perf lines, no replay line).
BudgetLog parse_budget_log(std::string_view text);

struct TaskVerdict {
  std::string task;
  std::uint32_t budget = 0, worst = 0, mean = 0, count = 0;
  std::int64_t margin = 0;  ///< budget - worst (negative: over budget)
  bool ok = false;
};

struct LawVerdict {
  std::string name;
  std::uint32_t ours = 0;  ///< mean per call minus the counter overhead
  std::uint32_t reference = 0;
  double ratio = 0.0;  ///< ours / reference
  bool ok = false;
};

struct BudgetReport {
  std::vector<TaskVerdict> tasks;
  std::vector<LawVerdict> laws;
  std::vector<std::string> problems;  ///< one line each: over budget, missing task, law above PX4
  bool ok() const { return problems.empty(); }
};

/// Judges the log against the source budget table (firmware/perf/task_budget.hpp): every task of
/// the table must be present and called, and its worst case within budget; every law at most PX4's
/// cost.
BudgetReport evaluate(const BudgetLog& log);

/// The human-readable report (task, budget, measured worst, mean, margin; laws and ratios).
std::string format_report(const BudgetLog& log, const BudgetReport& report);

}  // namespace sim::budget
