// SPDX-License-Identifier: MIT
#include "sim/report/svg_plot.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace sim::report {

std::vector<Tick> nice_ticks(double lo, double hi, int target) {
  std::vector<Tick> out;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi <= lo) return out;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    const double clean = std::abs(v) < step * 1e-9 ? 0.0 : v;
    out.push_back({clean, fmt::format("{:.{}f}", clean, decimals)});
  }
  return out;
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string_view palette(std::size_t i) {
  static constexpr std::array<std::string_view, 8> kColors{
      "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#7F7F7F", "#F0E442"};
  return kColors[i % kColors.size()];
}

SvgPlot::SvgPlot(double width_px, double height_px) : w_(width_px), h_(height_px) {}

void SvgPlot::set_margins(double left, double right, double top, double bottom) {
  ml_ = left;
  mr_ = right;
  mt_ = top;
  mb_ = bottom;
}

void SvgPlot::set_ranges(double x0, double x1, double y0, double y1, bool equal_aspect) {
  if (!(x1 > x0)) x1 = x0 + 1.0;
  if (!(y1 > y0)) y1 = y0 + 1.0;
  if (equal_aspect) {
    const double aw = w_ - ml_ - mr_;
    const double ah = h_ - mt_ - mb_;
    const double scale = std::max((x1 - x0) / aw, (y1 - y0) / ah);  // data units per pixel
    const double cx = 0.5 * (x0 + x1);
    const double cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * aw;
    x1 = cx + 0.5 * scale * aw;
    y0 = cy - 0.5 * scale * ah;
    y1 = cy + 0.5 * scale * ah;
  }
  x0_ = x0;
  x1_ = x1;
  y0_ = y0;
  y1_ = y1;
}

double SvgPlot::px(double x) const {
  return ml_ + (x - x0_) / (x1_ - x0_) * (w_ - ml_ - mr_);
}
double SvgPlot::py(double y) const {
  return h_ - mb_ - (y - y0_) / (y1_ - y0_) * (h_ - mt_ - mb_);
}

void SvgPlot::axes(std::string_view x_label, std::string_view y_label,
                   const std::vector<Tick>* x_ticks, bool y_ticks) {
  auto out = std::back_inserter(body_);
  const double left = ml_, right = w_ - mr_, top = mt_, bottom = h_ - mb_;
  const std::vector<Tick> xt = x_ticks != nullptr ? *x_ticks : nice_ticks(x0_, x1_, 7);
  for (const Tick& t : xt) {
    const double x = px(t.value);
    if (x < left - 0.5 || x > right + 0.5) continue;
    if (x_ticks == nullptr)
      fmt::format_to(
          out, R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#e6e6e6"/>)", x,
          top, bottom);
    fmt::format_to(out,
                   R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#333"/>)",
                   x, bottom, bottom + 5);
    fmt::format_to(out,
                   R"(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="middle">{}</text>)",
                   x, bottom + 19, xml_escape(t.label));
  }
  for (const Tick& t : y_ticks ? nice_ticks(y0_, y1_, 6) : std::vector<Tick>{}) {
    const double y = py(t.value);
    if (y < top - 0.5 || y > bottom + 0.5) continue;
    fmt::format_to(
        out, R"(<line x1="{1:.1f}" y1="{0:.1f}" x2="{2:.1f}" y2="{0:.1f}" stroke="#e6e6e6"/>)", y,
        left, right);
    fmt::format_to(out,
                   R"(<line x1="{1:.1f}" y1="{0:.1f}" x2="{2:.1f}" y2="{0:.1f}" stroke="#333"/>)",
                   y, left - 5, left);
    fmt::format_to(out, R"(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="end">{}</text>)",
                   left - 8, y + 4, xml_escape(t.label));
  }
  fmt::format_to(
      out,
      R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="#333"/>)",
      left, top, right - left, bottom - top);
  fmt::format_to(out,
                 R"(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="middle">{}</text>)",
                 0.5 * (left + right), h_ - 12, xml_escape(x_label));
  fmt::format_to(
      out,
      R"~(<text transform="translate({:.1f},{:.1f}) rotate(-90)" font-size="13" text-anchor="middle">{}</text>)~",
      16.0, 0.5 * (top + bottom), xml_escape(y_label));
}

void SvgPlot::title(std::string_view text) {
  text_px(0.5 * w_, 22, text, 15, "middle", true);
}

void SvgPlot::polyline(const std::vector<std::pair<double, double>>& pts, std::string_view color,
                       double width_px, std::string_view dash, double opacity) {
  if (pts.empty()) return;
  auto out = std::back_inserter(body_);
  fmt::format_to(
      out,
      R"(<polyline fill="none" stroke="{}" stroke-width="{:.2f}" stroke-linejoin="round" opacity="{:.2f}")",
      color, width_px, opacity);
  if (!dash.empty()) fmt::format_to(out, R"( stroke-dasharray="{}")", dash);
  body_ += " points=\"";
  for (const auto& [x, y] : pts) fmt::format_to(out, "{:.1f},{:.1f} ", px(x), py(y));
  body_ += "\"/>\n";
}

void SvgPlot::rect(double x0, double y0, double x1, double y1, std::string_view fill,
                   std::string_view stroke, double opacity) {
  const double a = px(std::min(x0, x1)), b = px(std::max(x0, x1));
  const double c = py(std::max(y0, y1)), d = py(std::min(y0, y1));
  fmt::format_to(
      std::back_inserter(body_),
      R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}" stroke="{}" opacity="{:.2f}"/>)",
      a, c, std::max(0.0, b - a), std::max(0.0, d - c), fill, stroke, opacity);
}

void SvgPlot::line(double x0, double y0, double x1, double y1, std::string_view color,
                   double width_px, std::string_view dash) {
  auto out = std::back_inserter(body_);
  fmt::format_to(
      out,
      R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="{:.2f}")",
      px(x0), py(y0), px(x1), py(y1), color, width_px);
  if (!dash.empty()) fmt::format_to(out, R"( stroke-dasharray="{}")", dash);
  body_ += "/>\n";
}

void SvgPlot::marker_x(double x, double y, std::string_view color, double s) {
  const double a = px(x), b = py(y);
  fmt::format_to(
      std::back_inserter(body_),
      R"(<path d="M{:.1f},{:.1f}L{:.1f},{:.1f}M{:.1f},{:.1f}L{:.1f},{:.1f}" stroke="{}" stroke-width="2.5"/>)",
      a - s, b - s, a + s, b + s, a - s, b + s, a + s, b - s, color);
}

void SvgPlot::circle(double x, double y, double r, std::string_view fill, std::string_view stroke) {
  fmt::format_to(std::back_inserter(body_),
                 R"(<circle cx="{:.1f}" cy="{:.1f}" r="{:.1f}" fill="{}" stroke="{}"/>)", px(x),
                 py(y), r, fill, stroke);
}

void SvgPlot::text(double x, double y, std::string_view s, double size, std::string_view anchor) {
  text_px(px(x), py(y), s, size, anchor);
}

void SvgPlot::text_px(double x, double y, std::string_view s, double size, std::string_view anchor,
                      bool bold) {
  fmt::format_to(std::back_inserter(body_),
                 R"(<text x="{:.1f}" y="{:.1f}" font-size="{:.0f}" text-anchor="{}"{}>{}</text>)",
                 x, y, size, anchor, bold ? R"( font-weight="bold")" : "", xml_escape(s));
  body_ += "\n";
}

void SvgPlot::legend(const std::vector<LegendEntry>& entries, LegendPlace place) {
  if (entries.empty()) return;
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  const double bw = 44.0 + 7.4 * static_cast<double>(longest);
  const double bh = 8.0 + 18.0 * static_cast<double>(entries.size());
  const double x = place == LegendPlace::TopLeft    ? ml_ + 10
                   : place == LegendPlace::TopRight ? w_ - mr_ - bw - 10
                                                    : w_ - mr_ + 12;
  const double y = mt_ + 10;
  auto out = std::back_inserter(body_);
  fmt::format_to(
      out,
      R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="white" fill-opacity="0.9" stroke="#999"/>)",
      x, y, bw, bh);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double ly = y + 16 + 18.0 * static_cast<double>(i);
    if (e.box) {
      fmt::format_to(
          out, R"(<rect x="{:.1f}" y="{:.1f}" width="18" height="10" fill="{}" stroke="#333"/>)",
          x + 8, ly - 9, e.color);
    } else {
      fmt::format_to(
          out,
          R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="2.5"{}/>)",
          x + 6, ly - 4, x + 28, ly - 4, e.color,
          e.dash.empty() ? std::string() : fmt::format(R"( stroke-dasharray="{}")", e.dash));
    }
    fmt::format_to(out, R"(<text x="{:.1f}" y="{:.1f}" font-size="12">{}</text>)", x + 34, ly,
                   xml_escape(e.label));
  }
}

std::string SvgPlot::str() const {
  return fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)"
      "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{2}</svg>\n",
      w_, h_, body_);
}

}  // namespace sim::report
