// SPDX-License-Identifier: MIT
#include "sim/report/path_figure.hpp"

#include <algorithm>
#include <limits>

#include "sim/report/svg_plot.hpp"

namespace sim::report {

std::string path_figure(const PathPanel& panel) {
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  auto grow = [&](const EastNorth& p) {
    x0 = std::min(x0, p.first);
    x1 = std::max(x1, p.first);
    y0 = std::min(y0, p.second);
    y1 = std::max(y1, p.second);
  };
  for (const EastNorth& p : panel.plan) grow(p);
  for (const FlownPath& f : panel.flights) std::for_each(f.points.begin(), f.points.end(), grow);
  if (x0 > x1) x0 = y0 = 0.0, x1 = y1 = 1.0;
  const double pad = 0.04 * std::max(x1 - x0, y1 - y0);
  SvgPlot plot(860, 620);
  plot.set_margins(75, 255, 40, 55);
  plot.set_ranges(x0 - pad, x1 + pad, y0 - pad, y1 + pad, true);
  plot.axes("east of home (m)", "north of home (m)");
  plot.title(panel.title);
  plot.polyline(panel.plan, "#404040", 1.6, "6,4");
  std::vector<SvgPlot::LegendEntry> legend{{"plan", "#404040", "6,4", false}};
  for (std::size_t i = 0; i < panel.flights.size(); ++i) {
    const FlownPath& f = panel.flights[i];
    plot.polyline(f.points, palette(i), 1.3, {}, 0.85);
    if (f.crashed && !f.points.empty())
      plot.marker_x(f.points.back().first, f.points.back().second, palette(i), 7);
    legend.push_back(
        {f.label + (f.crashed ? " (crash, X)" : ""), std::string(palette(i)), "", false});
  }
  if (legend.size() > 9) {  // many seeds: one entry for the flights
    legend.resize(1);
    legend.push_back({std::to_string(panel.flights.size()) + " flights, one colour per seed",
                      std::string(palette(0)), "", false});
  }
  plot.circle(0.0, 0.0, 4.5, "black");
  plot.text(0.0, 0.0, "  home", 12, "start");
  plot.legend(legend, SvgPlot::LegendPlace::OutsideRight);
  return plot.str();
}

}  // namespace sim::report
