// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::report {

/// A tick of an axis: position in data units and its label.
struct Tick {
  double value = 0.0;
  std::string label;
};

/// About `target` evenly spaced ticks at 1, 2 or 5 x 10^k covering [lo, hi].
std::vector<Tick> nice_ticks(double lo, double hi, int target = 6);

/// Escapes &, <, >, " for SVG/HTML text.
std::string xml_escape(std::string_view s);

/// One chart: data ranges mapped into a plot area inside margins, drawn as SVG elements.
/// Self-contained output (no external fonts or styles), so it embeds in HTML as is.
class SvgPlot {
 public:
  SvgPlot(double width_px, double height_px);

  /// Data ranges. With `equal_aspect` the ranges grow so one metre is as long on both axes.
  void set_ranges(double x0, double x1, double y0, double y1, bool equal_aspect = false);
  void set_margins(double left, double right, double top, double bottom);

  double px(double x) const;
  double py(double y) const;

  /// Frame, grid, ticks (numeric unless `x_ticks` given) and axis labels.
  void axes(std::string_view x_label, std::string_view y_label,
            const std::vector<Tick>* x_ticks = nullptr, bool y_ticks = true);
  void title(std::string_view text);
  void polyline(const std::vector<std::pair<double, double>>& pts, std::string_view color,
                double width_px, std::string_view dash = {}, double opacity = 1.0);
  void rect(double x0, double y0, double x1, double y1, std::string_view fill,
            std::string_view stroke = "none", double opacity = 1.0);
  void line(double x0, double y0, double x1, double y1, std::string_view color, double width_px,
            std::string_view dash = {});
  void marker_x(double x, double y, std::string_view color, double size_px = 5.0);
  void circle(double x, double y, double r_px, std::string_view fill,
              std::string_view stroke = "none");
  /// Text at data coordinates; anchor "start", "middle" or "end".
  void text(double x, double y, std::string_view s, double size_px = 12.0,
            std::string_view anchor = "middle");
  /// Text at pixel coordinates.
  void text_px(double x, double y, std::string_view s, double size_px = 12.0,
               std::string_view anchor = "middle", bool bold = false);

  /// Legend box in the top-right corner of the plot area: (label, color, dash, is_box).
  struct LegendEntry {
    std::string label;
    std::string color;
    std::string dash;
    bool box = false;
  };
  enum class LegendPlace { TopRight, TopLeft, OutsideRight };
  void legend(const std::vector<LegendEntry>& entries, LegendPlace place = LegendPlace::TopRight);

  double width() const { return w_; }
  double height() const { return h_; }
  std::string str() const;

 private:
  double w_, h_;
  double ml_ = 70, mr_ = 20, mt_ = 40, mb_ = 55;
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  std::string body_;
};

/// Colour i of a palette that stays distinct in print and for common colour blindness (Okabe-Ito).
std::string_view palette(std::size_t i);

}  // namespace sim::report
