// SPDX-License-Identifier: MIT
#include "sim/report/paired_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/report/svg_plot.hpp"

namespace sim::report {

std::string paired_figure(const PairedFigureData& data) {
  double lo = 0.0;
  double hi = 0.0;
  for (const PairedRow& r : data.rows) {
    for (const double v : r.differences) lo = std::min(lo, v), hi = std::max(hi, v);
    if (std::isfinite(r.ci_lo)) lo = std::min(lo, r.ci_lo);
    if (std::isfinite(r.ci_hi)) hi = std::max(hi, r.ci_hi);
  }
  if (hi - lo <= 0.0) hi = lo + 1.0;
  const double pad = 0.08 * (hi - lo);
  const std::size_t n = std::max<std::size_t>(1, data.rows.size());
  SvgPlot plot(std::max(560.0, 210.0 * static_cast<double>(n) + 150.0), 480);
  plot.set_margins(80, 30, 40, 100);
  plot.set_ranges(-0.5, static_cast<double>(n) - 0.5, lo - pad, hi + pad);
  std::vector<Tick> ticks;
  for (std::size_t c = 0; c < data.rows.size(); ++c) ticks.push_back({static_cast<double>(c), ""});
  plot.axes("", data.y_label, &ticks);
  plot.title(data.title);
  plot.line(-0.5, 0.0, static_cast<double>(n) - 0.5, 0.0, "#555", 1.2, "5,4");
  for (std::size_t c = 0; c < data.rows.size(); ++c) {
    const PairedRow& r = data.rows[c];
    const double xc = static_cast<double>(c);
    const std::string_view color = palette(c);
    for (std::size_t i = 0; i < r.differences.size(); ++i) {
      const double jitter = 0.18 * (static_cast<double>(i % 7) / 3.0 - 1.0);
      plot.circle(xc + jitter, r.differences[i], 3.0, r.significant ? color : "white",
                  std::string(color));
    }
    if (std::isfinite(r.mean)) plot.line(xc - 0.3, r.mean, xc + 0.3, r.mean, "#000", 2.4);
    if (std::isfinite(r.ci_lo) && std::isfinite(r.ci_hi)) {
      plot.line(xc + 0.34, r.ci_lo, xc + 0.34, r.ci_hi, "#000", 1.6);
      plot.line(xc + 0.30, r.ci_lo, xc + 0.38, r.ci_lo, "#000", 1.6);
      plot.line(xc + 0.30, r.ci_hi, xc + 0.38, r.ci_hi, "#000", 1.6);
    }
    // The label under the axis, one line per ": "-separated part so long names fit the column.
    const double y0 = plot.py(lo - pad);
    std::size_t start = 0;
    for (int line = 0; line < 4; ++line) {
      const std::size_t cut = r.label.find(": ", start);
      plot.text_px(plot.px(xc), y0 + 30 + 13 * line,
                   r.label.substr(start, cut == std::string::npos ? cut : cut - start), 10);
      if (cut == std::string::npos) break;
      start = cut + 2;
    }
  }
  return plot.str();
}

}  // namespace sim::report
