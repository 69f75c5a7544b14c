// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sim::report {

/// (east, north) in metres from home: map orientation, north up.
using EastNorth = std::pair<double, double>;

struct FlownPath {
  std::string label;  ///< e.g. "seed 3"
  std::vector<EastNorth> points;
  bool crashed = false;  ///< drawn with an X at its end
};

/// One panel of plan-vs-flown paths: one controller in one condition.
struct PathPanel {
  std::string title;
  std::string file_stem;  ///< the separate .svg is <file_stem>.svg
  std::vector<EastNorth> plan;
  std::vector<FlownPath> flights;
};

/// An interval during which the failure state (set of failed components) was constant.
struct FailureSpan {
  double t0_s = 0.0;
  double t1_s = 0.0;
  std::uint16_t components = 0;  ///< bit i = component i failed (TimelineLane::bit)
};

/// One lane of the failure timeline: a component (actuator or sensor) and its bit in the spans.
struct TimelineLane {
  std::string name;  ///< e.g. "AIL_L", "GPS"
  unsigned bit = 0;  ///< its bit in FailureSpan::components
};

/// The failure timeline of one seed (the same for every controller by design).
struct TimelineRow {
  std::string label;
  double switch_on_s = 0.0;
  double end_s = 0.0;
  std::vector<FailureSpan> spans;
};

/// Box plot: categories (controllers) along x, one box per series (clean, failure, baseline).
struct BoxPlotData {
  std::string title;
  std::string y_label;
  std::string file_stem;
  std::vector<std::string> categories;
  std::vector<std::string> series;
  std::vector<std::vector<std::vector<double>>> values;  ///< [category][series] -> sample
};

/// Paired differences (a - b) per seed for one comparison, with the mean and its 95% interval.
struct PairedRow {
  std::string label;                ///< e.g. "RCAC 1: failure - clean"
  std::vector<double> differences;  ///< one per seed
  std::vector<std::string> seeds;   ///< labels of the points, same order
  double mean = 0.0;
  double ci_lo = 0.0;
  double ci_hi = 0.0;
  bool significant = false;  ///< drawn filled; open otherwise
};

struct PairedFigureData {
  std::string title;
  std::string y_label;
  std::string file_stem;
  std::vector<PairedRow> rows;
};

struct ReportData {
  std::string title;
  std::string subtitle;                   ///< the design in one line
  std::vector<std::string> design_lines;  ///< shown as a list
  std::vector<PathPanel> panels;
  std::vector<TimelineRow> timeline;
  std::vector<TimelineLane> timeline_lanes;  ///< lanes of the timeline, top to bottom
  double duration_s = 0.0;
  std::vector<BoxPlotData> box_plots;
  /// The summary table: header row then data rows (plain text cells).
  std::vector<std::vector<std::string>> table;
  std::vector<PairedFigureData> paired_figures;
  /// The paired statistics as sentences (significant ones first), the ranking and the crashes.
  std::vector<std::string> findings;
  std::vector<std::string> ranking;
  std::vector<std::vector<std::string>> crash_table;  ///< header row then one row per crash
};

}  // namespace sim::report
