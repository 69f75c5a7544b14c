// SPDX-License-Identifier: MIT
#include "sim/report/svg_plot.hpp"

#include <gtest/gtest.h>

#include "sim/report/box_plot_figure.hpp"

namespace r = sim::report;

TEST(NiceTicks, StepsOfOneTwoFive) {
  const auto t = r::nice_ticks(0.0, 10.0, 5);  // raw step 2 -> 2
  ASSERT_EQ(t.size(), 6U);
  EXPECT_EQ(t.front().label, "0");
  EXPECT_EQ(t.back().label, "10");
  const auto u = r::nice_ticks(-0.3, 0.7, 5);  // raw 0.2 -> 0.2: -0.2 .. 0.6
  ASSERT_EQ(u.size(), 5U);
  EXPECT_EQ(u.front().label, "-0.2");
  EXPECT_EQ(u[1].label, "0.0");
  EXPECT_EQ(u.back().label, "0.6");
  const auto k = r::nice_ticks(0.0, 2560.0, 6);  // raw 427 -> 500
  EXPECT_EQ(k[1].label, "500");
  EXPECT_TRUE(r::nice_ticks(1.0, 1.0).empty());
}

TEST(SvgPlot, MapsDataToPixelsInsideTheMargins) {
  r::SvgPlot p(400, 300);
  p.set_margins(50, 50, 50, 50);
  p.set_ranges(0, 10, 0, 100);
  EXPECT_DOUBLE_EQ(p.px(0), 50.0);
  EXPECT_DOUBLE_EQ(p.px(10), 350.0);
  EXPECT_DOUBLE_EQ(p.py(0), 250.0);  // y up
  EXPECT_DOUBLE_EQ(p.py(100), 50.0);
  // Equal aspect: 300 px x 200 px area for 10 x 10 units -> 0.05 units/px, x widened to 15.
  p.set_ranges(0, 10, 0, 10, true);
  EXPECT_DOUBLE_EQ(p.px(5) - p.px(0), p.py(0) - p.py(5));
}

TEST(SvgPlot, EscapesText) {
  EXPECT_EQ(r::xml_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  r::SvgPlot p(100, 100);
  p.text_px(1, 1, "<x>");
  EXPECT_NE(p.str().find("&lt;x&gt;"), std::string::npos);
  EXPECT_EQ(p.str().find("<x>"), std::string::npos);
}

TEST(BoxPlot, DrawsOneBoxPerNonEmptySample) {
  r::BoxPlotData d{
      "t", "y", "b", {"A", "B"}, {"clean", "failure"}, {{{1, 2, 3, 4}, {}}, {{5}, {6, 7}}}};
  const std::string svg = r::box_plot_figure(d);
  std::size_t boxes = 0;
  for (std::size_t at = svg.find("opacity=\"0.55\""); at != std::string::npos;
       at = svg.find("opacity=\"0.55\"", at + 1))
    ++boxes;
  EXPECT_EQ(boxes, 3U);
  EXPECT_NE(svg.find(">none<"), std::string::npos);
}
