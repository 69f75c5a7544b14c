// SPDX-License-Identifier: MIT
#include "sim/report/timeline_figure.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "shared/failure/failure_component.hpp"

#include "sim/report/svg_plot.hpp"

namespace sim::report {

std::vector<TimelineLane> component_lanes(std::uint16_t failed) {
  std::vector<TimelineLane> lanes;
  for (std::size_t i = 0; i < fc::kComponentCount; ++i) {
    if (i < fc::kActuatorCount || (failed & (1U << i)) != 0)
      lanes.push_back({std::string(fc::component_name(i)), static_cast<unsigned>(i)});
  }
  return lanes;
}

namespace {
/// Lane k's colour: the palette's eight, then three more (Tol's wine, teal, indigo) so that the
/// eleven lanes of a joint run stay distinct.
std::string_view lane_colour(std::size_t k) {
  static constexpr std::array<std::string_view, 3> kMore{"#882255", "#44AA99", "#332288"};
  return k < 8 ? palette(k) : kMore[(k - 8) % kMore.size()];
}
}  // namespace

std::string timeline_figure(const std::vector<TimelineRow>& rows,
                            const std::vector<TimelineLane>& lanes, double duration_s) {
  const double n_lanes = static_cast<double>(std::max<std::size_t>(1, lanes.size()));
  const double block = n_lanes + 1.0;  // one empty lane between seeds
  const double n = static_cast<double>(std::max<std::size_t>(1, rows.size()));
  const double height = std::max(220.0, 95.0 + 11.0 * block * n);
  SvgPlot plot(1100, height);
  // Room for the longest row label (bold 12 px, ~7.5 px a character, right-aligned 60 px left of
  // the axis): "seed 12" fits the usual 150 px, "sensor, seed 12" needs more.
  std::size_t label_chars = 0;
  for (const TimelineRow& row : rows) label_chars = std::max(label_chars, row.label.size());
  plot.set_margins(std::max(150.0, 75.0 + 7.5 * static_cast<double>(label_chars)), 210, 40, 55);
  plot.set_ranges(0.0, duration_s, 0.0, block * n - 1.0);
  // y grows downwards in rows: row r lane k occupies [top - (r block + k) - 1, top - (r block +
  // k)].
  const double top = block * n - 1.0;
  plot.axes("simulated time (s)", "", nullptr, false);
  plot.title("Failure timeline per seed (the same for every controller)");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const TimelineRow& row = rows[r];
    const double base = top - block * static_cast<double>(r);
    for (std::size_t k = 0; k < lanes.size(); ++k) {
      const double y1 = base - static_cast<double>(k);
      plot.rect(0.0, y1 - 0.9, row.end_s, y1 - 0.1, "#f2f2f2");
      for (const FailureSpan& s : row.spans) {
        if ((s.components & (1U << lanes[k].bit)) != 0)
          plot.rect(s.t0_s, y1 - 0.9, s.t1_s, y1 - 0.1, lane_colour(k));
      }
      plot.text_px(plot.px(0.0) - 6, plot.py(y1 - 0.5) + 4, lanes[k].name, 10, "end");
    }
    plot.line(row.switch_on_s, base + 0.1, row.switch_on_s, base - n_lanes - 0.1, "#000", 1.2,
              "3,2");
    plot.text_px(plot.px(0.0) - 60, plot.py(base - n_lanes / 2.0) + 4, row.label, 12, "end", true);
  }
  std::vector<SvgPlot::LegendEntry> legend;
  for (std::size_t k = 0; k < lanes.size(); ++k)
    legend.push_back({lanes[k].name + " failed", std::string(lane_colour(k)), "", true});
  legend.push_back({"switch on (RC ch 8)", "#000", "3,2", false});
  legend.push_back({"flight (no failure)", "#f2f2f2", "", true});
  plot.legend(legend, SvgPlot::LegendPlace::OutsideRight);
  return plot.str();
}

}  // namespace sim::report
