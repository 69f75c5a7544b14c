// SPDX-License-Identifier: MIT
#include "sim/report/box_plot_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/dtw/statistics.hpp"
#include "sim/report/svg_plot.hpp"

namespace sim::report {

std::string box_plot_figure(const BoxPlotData& data) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& cat : data.values) {
    for (const auto& v : cat) {
      for (const double x : v) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  if (lo > hi) lo = 0.0, hi = 1.0;
  lo = std::min(lo, 0.0);  // distances: show zero
  const double pad = 0.08 * (hi - lo);
  const std::size_t nc = std::max<std::size_t>(1, data.categories.size());
  const std::size_t ns = std::max<std::size_t>(1, data.series.size());
  SvgPlot plot(std::max(560.0, 190.0 * static_cast<double>(nc) + 330.0), 460);
  plot.set_margins(80, 250, 40, 55);
  plot.set_ranges(-0.5, static_cast<double>(nc) - 0.5, lo, hi + pad);
  std::vector<Tick> ticks;
  for (std::size_t c = 0; c < data.categories.size(); ++c)
    ticks.push_back({static_cast<double>(c), data.categories[c]});
  plot.axes("controller", data.y_label, &ticks);
  plot.title(data.title);
  const double slot = 0.8 / static_cast<double>(ns);
  for (std::size_t c = 0; c < data.values.size(); ++c) {
    for (std::size_t s = 0; s < data.values[c].size(); ++s) {
      std::vector<double> v = data.values[c][s];
      const double xc = static_cast<double>(c) - 0.4 + slot * (static_cast<double>(s) + 0.5);
      const double hw = 0.36 * slot;
      const std::string_view color = palette(s);
      if (v.empty()) {
        plot.text(xc, lo + 0.02 * (hi - lo), "none", 10);
        continue;
      }
      std::sort(v.begin(), v.end());
      const double q1 = quantile_sorted(v, 0.25), med = quantile_sorted(v, 0.5),
                   q3 = quantile_sorted(v, 0.75);
      const double iqr = q3 - q1;
      double wlo = q1, whi = q3;
      for (const double x : v) {
        if (x >= q1 - 1.5 * iqr) wlo = std::min(wlo, x);
        if (x <= q3 + 1.5 * iqr) whi = std::max(whi, x);
      }
      plot.line(xc, wlo, xc, q1, "#333", 1.2);
      plot.line(xc, q3, xc, whi, "#333", 1.2);
      plot.line(xc - hw * 0.5, wlo, xc + hw * 0.5, wlo, "#333", 1.2);
      plot.line(xc - hw * 0.5, whi, xc + hw * 0.5, whi, "#333", 1.2);
      plot.rect(xc - hw, q1, xc + hw, std::max(q3, q1 + 1e-12), std::string(color), "#333", 0.55);
      plot.line(xc - hw, med, xc + hw, med, "#000", 2.2);
      for (std::size_t i = 0; i < v.size(); ++i) {
        // Spread the points a little sideways (deterministic) so equal values stay visible.
        const double jitter = hw * 0.6 * (static_cast<double>(i % 5) / 2.0 - 1.0);
        const bool outlier = v[i] < wlo || v[i] > whi;
        // Dots in the series colour, so a series stays identifiable when its box is thin.
        plot.circle(xc + jitter, v[i], outlier ? 3.4 : 2.6, outlier ? "white" : color, "#222");
      }
      plot.text(xc, hi + pad * 0.35, "n=" + std::to_string(v.size()), 10);
    }
  }
  std::vector<SvgPlot::LegendEntry> legend;
  for (std::size_t s = 0; s < data.series.size(); ++s)
    legend.push_back({data.series[s], std::string(palette(s)), "", true});
  plot.legend(legend, SvgPlot::LegendPlace::OutsideRight);
  return plot.str();
}

}  // namespace sim::report
