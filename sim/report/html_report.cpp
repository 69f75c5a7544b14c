// SPDX-License-Identifier: MIT
#include "sim/report/html_report.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "sim/io/output_file.hpp"
#include "sim/report/box_plot_figure.hpp"
#include "sim/report/paired_figure.hpp"
#include "sim/report/path_figure.hpp"
#include "sim/report/svg_plot.hpp"
#include "sim/report/timeline_figure.hpp"

namespace sim::report {

namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  io::write_file_atomically(path, text);  // every write and the close checked; sim::io::OutputError
}

struct Figure {
  std::string stem;
  std::string caption;
  std::string svg;
};

}  // namespace

std::filesystem::path write_report(const std::filesystem::path& dir, const ReportData& data) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("{}: cannot create the report directory", dir.string()));

  std::vector<Figure> paths;
  for (const PathPanel& p : data.panels) {
    paths.push_back({p.file_stem, p.title + ": planned path (dashed) and flown paths, one per seed",
                     path_figure(p)});
  }
  const Figure timeline{
      "failure_timeline",
      "Failure timeline: for each seed, the actuators and sensors held failed by the Markov chain "
      "after the switch (dashed), a lane per actuator and per sensor that failed in any flight; "
      "every controller of a seed meets this sequence (until it crashes).",
      timeline_figure(data.timeline, data.timeline_lanes, data.duration_s)};
  std::vector<Figure> boxes;
  for (const BoxPlotData& b : data.box_plots) {
    boxes.push_back({b.file_stem,
                     b.title + ". Boxes: quartiles; bar: median; whiskers: 1.5 IQR; dots: flights.",
                     box_plot_figure(b)});
  }
  std::vector<Figure> paired;
  for (const PairedFigureData& p : data.paired_figures) {
    paired.push_back({p.file_stem,
                      p.title +
                          ". Dots: one seed each (filled: the difference is significant, Wilcoxon "
                          "p < 0.05); bar: mean; whisker: bootstrap 95% interval of the mean.",
                      paired_figure(p)});
  }
  for (const auto* group : {&paths, &boxes, &paired}) {
    for (const Figure& f : *group) write_text(dir / (f.stem + ".svg"), f.svg);
  }
  write_text(dir / (timeline.stem + ".svg"), timeline.svg);

  fmt::memory_buffer h;
  auto out = std::back_inserter(h);
  fmt::format_to(out, R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{0}</title>
<style>
body {{ font-family: DejaVu Sans, Helvetica, Arial, sans-serif; margin: 24px auto; max-width: 1700px; color: #222; }}
h1 {{ font-size: 22px; }} h2 {{ font-size: 18px; margin-top: 28px; border-bottom: 1px solid #ccc; }}
table {{ border-collapse: collapse; font-size: 13px; }} td, th {{ border: 1px solid #bbb; padding: 3px 8px; text-align: right; }}
th {{ background: #f0f0f0; }} td:first-child, td:nth-child(2) {{ text-align: left; }}
figure {{ display: inline-block; margin: 8px; vertical-align: top; }} figcaption {{ font-size: 12px; max-width: 800px; }}
</style></head><body>
<h1>{0}</h1><p>{1}</p><ul>
)",
                 xml_escape(data.title), xml_escape(data.subtitle));
  for (const std::string& l : data.design_lines)
    fmt::format_to(out, "<li>{}</li>\n", xml_escape(l));
  fmt::format_to(out, "</ul>\n<h2>Summary</h2>\n<table>\n");
  for (std::size_t r = 0; r < data.table.size(); ++r) {
    fmt::format_to(out, "<tr>");
    for (const std::string& c : data.table[r])
      fmt::format_to(out, "<{0}>{1}</{0}>", r == 0 ? "th" : "td", xml_escape(c));
    fmt::format_to(out, "</tr>\n");
  }
  auto table = [&](const std::vector<std::vector<std::string>>& t) {
    fmt::format_to(out, "<table>\n");
    for (std::size_t r = 0; r < t.size(); ++r) {
      fmt::format_to(out, "<tr>");
      for (const std::string& c : t[r])
        fmt::format_to(out, "<{0}>{1}</{0}>", r == 0 ? "th" : "td", xml_escape(c));
      fmt::format_to(out, "</tr>\n");
    }
    fmt::format_to(out, "</table>\n");
  };
  fmt::format_to(out, "</table>\n");
  auto figure = [&](const Figure& f) {
    fmt::format_to(out,
                   "<figure id=\"{}\">\n{}<figcaption>{} (<a "
                   "href=\"{}.svg\">{}.svg</a>)</figcaption></figure>\n",
                   f.stem, f.svg, xml_escape(f.caption), f.stem, f.stem);
  };
  if (!data.ranking.empty()) {
    fmt::format_to(out, "<h2>Ranking</h2>\n<ul>\n");
    for (const std::string& l : data.ranking) fmt::format_to(out, "<li>{}</li>\n", xml_escape(l));
    fmt::format_to(out, "</ul>\n");
  }
  fmt::format_to(out, "<h2>Crashes</h2>\n");
  if (data.crash_table.size() > 1) {
    table(data.crash_table);
  } else {
    fmt::format_to(out, "<p>No flight crashed.</p>\n");
  }
  if (!data.findings.empty() || !paired.empty()) {
    fmt::format_to(out, "<h2>Paired differences per seed</h2>\n<ul>\n");
    for (const std::string& l : data.findings) fmt::format_to(out, "<li>{}</li>\n", xml_escape(l));
    fmt::format_to(out, "</ul>\n");
    for (const Figure& f : paired) figure(f);
  }
  fmt::format_to(out, "<h2>DTW per configuration</h2>\n");
  for (const Figure& f : boxes) figure(f);
  fmt::format_to(out, "<h2>Failure timeline</h2>\n");
  figure(timeline);
  fmt::format_to(out, "<h2>Planned and flown paths</h2>\n");
  for (const Figure& f : paths) figure(f);
  fmt::format_to(out, "</body></html>\n");
  const std::filesystem::path page = dir / "index.html";
  write_text(page, fmt::to_string(h));
  return page;
}

}  // namespace sim::report
