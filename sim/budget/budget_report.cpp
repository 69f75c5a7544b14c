// SPDX-License-Identifier: MIT
#include "sim/budget/budget_report.hpp"

#include <fmt/core.h>

#include <charconv>
#include <map>
#include <stdexcept>

#include "firmware/perf/task_budget.hpp"

namespace sim::budget {
namespace {

using Fields = std::map<std::string, std::string, std::less<>>;

// "key=value key=value ..." after the line's first word.
Fields split_fields(std::string_view rest) {
  Fields f;
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    const std::string_view word = rest.substr(0, end);
    const std::size_t eq = word.find('=');
    if (eq != std::string_view::npos)
      f.emplace(std::string(word.substr(0, eq)), std::string(word.substr(eq + 1)));
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return f;
}

std::uint32_t number(const Fields& f, std::string_view key, std::size_t line_no) {
  const auto it = f.find(key);
  if (it == f.end()) {
    throw std::invalid_argument(fmt::format("line {}: field {} missing", line_no, key));
  }
  std::uint32_t v = 0;
  const std::string& s = it->second;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) {
    throw std::invalid_argument(
        fmt::format("line {}: field {}='{}' is not a non-negative integer", line_no, key, s));
  }
  return v;
}

std::string text(const Fields& f, std::string_view key, std::size_t line_no) {
  const auto it = f.find(key);
  if (it == f.end() || it->second.empty()) {
    throw std::invalid_argument(fmt::format("line {}: field {} missing", line_no, key));
  }
  return it->second;
}

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

}  // namespace

BudgetLog parse_budget_log(std::string_view all) {
  BudgetLog log;
  bool replayed = false;
  std::size_t line_no = 0;
  while (!all.empty()) {
    const std::size_t nl = all.find('\n');
    std::string_view line = all.substr(0, nl);
    all.remove_prefix(nl == std::string_view::npos ? all.size() : nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (starts_with(line, "perf ")) {
      const Fields f = split_fields(line.substr(5));
      log.tasks.push_back({text(f, "task", line_no), number(f, "count", line_no),
                           number(f, "min", line_no), number(f, "mean", line_no),
                           number(f, "max", line_no)});
    } else if (starts_with(line, "law ")) {
      const Fields f = split_fields(line.substr(4));
      log.laws.push_back({text(f, "name", line_no), number(f, "count", line_no),
                          number(f, "mean", line_no), number(f, "max", line_no),
                          number(f, "overhead", line_no), number(f, "reference", line_no)});
    } else if (starts_with(line, "budget: replayed ")) {
      const Fields f = split_fields(line.substr(17));
      log.records = number(f, "records", line_no);
      log.resolution = number(f, "resolution", line_no);
      log.opt = text(f, "opt", line_no);
      replayed = true;
    } else if (starts_with(line, "budget: failures ")) {
      const Fields f = split_fields(line.substr(17));
      log.failure_events = number(f, "events", line_no);
      log.max_failed = number(f, "max_failed_at_once", line_no);
      log.rcac_enabled = number(f, "rcac_enabled", line_no);
    } else if (starts_with(line, "stack ")) {
      const Fields f = split_fields(line.substr(6));
      log.stack_used = number(f, "used", line_no);
      log.stack_reserved = number(f, "reserved", line_no);
    }
  }
  if (!replayed)
    throw std::invalid_argument(
        "no 'budget: replayed' line: not the budget image's output, or it failed early");
  if (log.tasks.empty()) throw std::invalid_argument("no 'perf task=' lines");
  return log;
}

BudgetReport evaluate(const BudgetLog& log) {
  BudgetReport r;
  for (const fw::TaskBudget& b : fw::kTaskBudgets) {
    const TaskCost* found = nullptr;
    for (const TaskCost& t : log.tasks) {
      if (t.task == b.name) found = &t;
    }
    TaskVerdict v;
    v.task = std::string(b.name);
    v.budget = b.budget;
    if (found == nullptr) {
      r.problems.push_back(fmt::format("task {}: not in the log", b.name));
    } else {
      v.worst = found->max;
      v.mean = found->mean;
      v.count = found->count;
      v.margin = static_cast<std::int64_t>(b.budget) - static_cast<std::int64_t>(found->max);
      v.ok = found->count > 0 && v.margin >= 0;
      if (found->count == 0)
        r.problems.push_back(fmt::format("task {}: never ran in the flight", b.name));
      if (v.margin < 0) {
        r.problems.push_back(fmt::format("task {}: over budget, worst {} > budget {} instructions",
                                         b.name, found->max, b.budget));
      }
    }
    r.tasks.push_back(v);
  }
  for (const LawCost& l : log.laws) {
    LawVerdict v;
    v.name = l.name;
    v.ours = l.mean > l.overhead ? l.mean - l.overhead : 0;
    v.reference = l.reference;
    v.ratio = l.reference > 0 ? static_cast<double>(v.ours) / l.reference : 0.0;
    v.ok = l.count > 0 && l.reference > 0 && v.ours <= l.reference;
    if (!v.ok) {
      r.problems.push_back(
          fmt::format("law {}: {} instructions per call > PX4 v1.10 ECL's {} (ratio {:.2f})",
                      l.name, v.ours, l.reference, v.ratio));
    }
    r.laws.push_back(v);
  }
  return r;
}

std::string format_report(const BudgetLog& log, const BudgetReport& r) {
  std::string out;
  out += fmt::format(
      "budget report: {} ticks replayed in QEMU mps2-an500 (Cortex-M7), flight code at {}\n",
      log.records, log.opt);
  out += fmt::format(
      "  unit: instructions (QEMU -icount shift=0), counter resolution {} instructions\n",
      log.resolution);
  out +=
      fmt::format("  flight: {} failure transitions, up to {} actuators failed at once, RCAC {}\n",
                  log.failure_events, log.max_failed, log.rcac_enabled ? "on" : "off");
  out += fmt::format("\n  {:<24} {:>8} {:>8} {:>8} {:>8} {:>8}  {}\n", "task", "budget", "worst",
                     "mean", "margin", "calls", "");
  for (const TaskVerdict& t : r.tasks) {
    out += fmt::format("  {:<24} {:>8} {:>8} {:>8} {:>8} {:>8}  {}\n", t.task, t.budget, t.worst,
                       t.mean, t.margin, t.count, t.ok ? "ok" : "OVER");
  }
  if (!r.laws.empty()) {
    out +=
        fmt::format("\n  {:<24} {:>8} {:>8} {:>8}  (mean per call, counter overhead subtracted)\n",
                    "law", "ours", "PX4", "ratio");
    for (const LawVerdict& l : r.laws) {
      out += fmt::format("  {:<24} {:>8} {:>8} {:>8.2f}  {}\n", l.name, l.ours, l.reference,
                         l.ratio, l.ok ? "ok" : "ABOVE PX4");
    }
  }
  if (log.stack_used && log.stack_reserved) {
    out += fmt::format("\n  stack high-water (painted, whole replay): {} of {} B reserved\n",
                       *log.stack_used, *log.stack_reserved);
  }
  out +=
      "  failure chain and injector integer-only: see ctest failure_no_float_m3 (qemu-m7 build)\n";
  for (const std::string& p : r.problems) out += "  FAIL: " + p + "\n";
  out += r.ok() ? "  result: within budget\n" : "  result: BUDGET EXCEEDED\n";
  return out;
}

}  // namespace sim::budget
