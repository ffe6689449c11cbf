#include "sweep_report.hpp"

#include "../html_escape.hpp"

#include "sweep_parameter.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <cstdio>
#include <fstream>

namespace vermeer::cli::sweep {
namespace {

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string curve_name(const SweepRow& row) {
  return row.renderer == "vermeer" ? row.parameter : row.renderer + " " + row.parameter;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) throw SweepError("cannot write '" + path.string() + "'");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw SweepError("cannot write '" + path.string() + "': " + error.message());
}

}  // namespace

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string out =
      "renderer,parameter,value,settings,seconds,rmse,estimated_rmse,camera_rays,shadow_rays,secondary_rays,image,"
      "reference\n";
  for (const SweepRow& r : rows) {
    out += csv_field(r.renderer) + "," + csv_field(r.parameter) + "," +
           (r.renderer == "vermeer" ? value_name(r.parameter, r.value) : number(r.value)) + "," + csv_field(r.settings) +
           "," + number(r.seconds) + "," + number(r.rmse) + "," + (r.estimated_rmse ? number(*r.estimated_rmse) : "") +
           "," + std::to_string(r.camera_rays) + "," + std::to_string(r.shadow_rays) + "," +
           std::to_string(r.secondary_rays) + "," + csv_field(r.image) + "," + csv_field(r.reference) + "\n";
  }
  return out;
}

Plot sweep_plot(const std::string& title, const std::vector<SweepRow>& rows) {
  Plot plot;
  plot.title = title;
  for (const SweepRow& r : rows) {
    const std::string name = curve_name(r);
    PlotCurve* curve = nullptr;
    for (PlotCurve& c : plot.curves)
      if (c.name == name) curve = &c;
    if (!curve) {
      plot.curves.push_back(PlotCurve{name, {}, r.renderer != "vermeer"});
      curve = &plot.curves.back();
    }
    curve->points.push_back(PlotPoint{r.seconds, r.rmse, r.renderer == "vermeer" ? value_name(r.parameter, r.value) : number(r.value)});
  }
  return plot;
}

std::string sweep_html(const std::string& title, const std::vector<SweepRow>& rows) {
  std::string out = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
                    "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
                    "td,th{padding:4px 10px;border-bottom:1px solid #ddd;text-align:right}"
                    "td.img{text-align:center}</style></head><body>\n<h1>" +
                    html_escape(title) +
                    "</h1>\n<p><img src=\"sweep.svg\" alt=\"error against render time\"></p>\n"
                    "<p>The same plot as <a href=\"sweep.png\">PNG</a>; the figures as <a href=\"sweep.csv\">CSV</a>. "
                    "RMSE is over every pixel and channel, in the scene's linear values, against the reference "
                    "named in each table; the estimated RMSE is the render's own (from each pixel's sample "
                    "variance; blank with one sample a pixel).</p>\n";
  std::string current;
  for (const SweepRow& r : rows) {
    const std::string name = curve_name(r);
    if (name != current) {
      if (!current.empty()) out += "</table>\n";
      current = name;
      out += "<h2>" + html_escape(name) + "</h2>\n<p>Reference: " + html_escape(r.reference) +
             "</p>\n<table><tr><th>" + html_escape(r.parameter) +
             "</th><th>settings</th><th>seconds</th><th>RMSE</th><th>estimated RMSE</th><th>image</th></tr>\n";
    }
    out += "<tr><td>" + (r.renderer == "vermeer" ? value_name(r.parameter, r.value) : number(r.value)) + "</td><td>" + html_escape(r.settings) + "</td><td>" + number(r.seconds) +
           "</td><td>" + number(r.rmse) + "</td><td>" + (r.estimated_rmse ? number(*r.estimated_rmse) : "") +
           "</td><td class=\"img\"><a href=\"" + html_escape(r.image) + "\"><img src=\"" + html_escape(r.image) +
           "\" width=\"160\" alt=\"" + html_escape(r.settings) + "\"></a></td></tr>\n";
  }
  if (!current.empty()) out += "</table>\n";
  return out + "</body></html>\n";
}

void write_sweep_report(const std::filesystem::path& folder, const std::string& title, const std::vector<SweepRow>& rows) {
  write_text(folder / "sweep.csv", sweep_csv(rows));
  const Plot plot = sweep_plot(title, rows);
  write_text(folder / "sweep.svg", plot_svg(plot));
  try {
    write_image_file(folder / "sweep.png", plot_image(plot));
  } catch (const KernelError& e) {
    throw SweepError(e.what());
  }
  write_text(folder / "index.html", sweep_html(title, rows));
}

}  // namespace vermeer::cli::sweep
