#include "sweep_plot.hpp"

#include "../html_escape.hpp"

#include "bitmap_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vermeer::cli::sweep {
namespace {

constexpr int kWidth = 880, kHeight = 480;
constexpr double kLeft = 90, kRight = 560, kTop = 44, kBottom = 420;  // the plot area

struct Colour {
  double r, g, b;
  std::string hex() const {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(r * 255 + 0.5), static_cast<int>(g * 255 + 0.5),
                  static_cast<int>(b * 255 + 0.5));
    return buffer;
  }
};

// Okabe and Ito's palette, told apart with colour-blindness too.
constexpr Colour kPalette[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451}, {0.800, 0.475, 0.655},
                               {0.902, 0.624, 0.0}, {0.337, 0.706, 0.914}, {0.6, 0.1, 0.1}, {0.0, 0.0, 0.0}};

bool placeable(const PlotPoint& p) { return p.seconds > 0 && p.rmse > 0 && std::isfinite(p.seconds) && std::isfinite(p.rmse); }

std::string format_tick(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

/// Decades wide enough for every placeable point, and where things go.
struct PlotLayout {
  double x0 = -2, x1 = 0, y0 = -3, y1 = 0;  ///< log10 ranges

  explicit PlotLayout(const Plot& plot) {
    double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
    for (const PlotCurve& c : plot.curves)
      for (const PlotPoint& p : c.points)
        if (placeable(p)) {
          lo_x = std::min(lo_x, std::log10(p.seconds));
          hi_x = std::max(hi_x, std::log10(p.seconds));
          lo_y = std::min(lo_y, std::log10(p.rmse));
          hi_y = std::max(hi_y, std::log10(p.rmse));
        }
    if (std::isfinite(lo_x)) {
      x0 = std::floor(lo_x);
      x1 = std::ceil(hi_x);
      y0 = std::floor(lo_y);
      y1 = std::ceil(hi_y);
    }
    if (x1 <= x0) x1 = x0 + 1;
    if (y1 <= y0) y1 = y0 + 1;
  }
  double px(double seconds) const { return kLeft + (std::log10(seconds) - x0) / (x1 - x0) * (kRight - kLeft); }
  double py(double rmse) const { return kBottom - (std::log10(rmse) - y0) / (y1 - y0) * (kBottom - kTop); }
  /// Ticks: each decade, labelled; 2..9 within it, as faint grid lines.
  template <class F>
  static void decades(double lo, double hi, F&& f) {
    for (int d = static_cast<int>(lo); d <= static_cast<int>(hi); ++d)
      for (int m = 1; m <= 9; ++m) {
        const double v = m * std::pow(10.0, d);
        if (std::log10(v) > hi + 1e-9) return;
        f(v, m == 1);
      }
  }
  static double legend_y(size_t i) { return kTop + 12 + 22 * static_cast<double>(i); }
  static constexpr double kLegendX = kRight + 24;
};

const char* kXLabel = "render time (seconds)";
const char* kYLabel = "RMSE against the reference";

// ---- the raster --------------------------------------------------------

class Canvas {
 public:
  Canvas() {
    image_.width = kWidth;
    image_.height = kHeight;
    image_.channels = 3;
    image_.pixels.assign(static_cast<size_t>(kWidth) * kHeight * 3, 1.0f);
  }
  FloatImage take() { return std::move(image_); }

  void blend(int x, int y, const Colour& c, double coverage) {
    if (x < 0 || y < 0 || x >= kWidth || y >= kHeight || coverage <= 0) return;
    coverage = std::min(coverage, 1.0);
    float* p = &image_.pixels[(static_cast<size_t>(y) * kWidth + static_cast<size_t>(x)) * 3];
    p[0] = static_cast<float>(p[0] * (1 - coverage) + c.r * coverage);
    p[1] = static_cast<float>(p[1] * (1 - coverage) + c.g * coverage);
    p[2] = static_cast<float>(p[2] * (1 - coverage) + c.b * coverage);
  }
  /// A segment of the given width, its edges smoothed by the distance from
  /// each pixel centre; `dash` > 0 leaves gaps of that length.
  void line(double ax, double ay, double bx, double by, double width, const Colour& c, double dash = 0) {
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    const int x_lo = static_cast<int>(std::floor(std::min(ax, bx) - width)), x_hi = static_cast<int>(std::ceil(std::max(ax, bx) + width));
    const int y_lo = static_cast<int>(std::floor(std::min(ay, by) - width)), y_hi = static_cast<int>(std::ceil(std::max(ay, by) + width));
    for (int y = y_lo; y <= y_hi; ++y)
      for (int x = x_lo; x <= x_hi; ++x) {
        const double qx = x + 0.5 - ax, qy = y + 0.5 - ay;
        const double t = len2 > 0 ? std::clamp((qx * dx + qy * dy) / len2, 0.0, 1.0) : 0.0;
        if (dash > 0 && std::fmod(t * len, 2 * dash) > dash) continue;
        const double d = std::hypot(qx - t * dx, qy - t * dy);
        blend(x, y, c, width / 2 + 0.5 - d);
      }
  }
  void disc(double cx, double cy, double radius, const Colour& c) {
    for (int y = static_cast<int>(cy - radius - 1); y <= static_cast<int>(cy + radius + 1); ++y)
      for (int x = static_cast<int>(cx - radius - 1); x <= static_cast<int>(cx + radius + 1); ++x)
        blend(x, y, c, radius + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
  }
  /// Text from (x, y) its top-left corner, `scale` pixels a font pixel;
  /// `vertical` runs it upwards (the y axis's label).
  void text(const std::string& s, double x, double y, int scale, const Colour& c, bool vertical = false) {
    for (size_t i = 0; i < s.size(); ++i)
      for (int row = 0; row < kGlyphHeight; ++row)
        for (int col = 0; col < kGlyphWidth; ++col) {
          if (!glyph_pixel(s[i], col, row)) continue;
          const int along = static_cast<int>(i) * kGlyphAdvance + col;
          for (int sy = 0; sy < scale; ++sy)
            for (int sx = 0; sx < scale; ++sx) {
              if (vertical)
                blend(static_cast<int>(x) + row * scale + sy, static_cast<int>(y) - along * scale - sx, c, 1);
              else
                blend(static_cast<int>(x) + along * scale + sx, static_cast<int>(y) + row * scale + sy, c, 1);
            }
        }
  }

 private:
  FloatImage image_;
};

constexpr Colour kInk{0.1, 0.1, 0.1}, kGrid{0.88, 0.88, 0.88}, kGridMajor{0.75, 0.75, 0.75};

}  // namespace

std::string plot_svg(const Plot& plot) {
  const PlotLayout L(plot);
  char b[512];
  std::string s;
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
                "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                kWidth, kHeight, kWidth, kHeight);
  s += b;
  std::snprintf(b, sizeof b, "<text x=\"%g\" y=\"24\" font-size=\"15\">%s</text>\n", kLeft, html_escape(plot.title).c_str());
  s += b;
  PlotLayout::decades(L.x0, L.x1, [&](double v, bool major) {
    const double x = L.px(v);
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%g\" x2=\"%.1f\" y2=\"%g\" stroke=\"%s\"/>\n", x, kTop, x, kBottom,
                  (major ? kGridMajor : kGrid).hex().c_str());
    s += b;
    if (major) {
      std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", x, kBottom + 18,
                    format_tick(v).c_str());
      s += b;
    }
  });
  PlotLayout::decades(L.y0, L.y1, [&](double v, bool major) {
    const double y = L.py(v);
    std::snprintf(b, sizeof b, "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"%s\"/>\n", kLeft, y, kRight, y,
                  (major ? kGridMajor : kGrid).hex().c_str());
    s += b;
    if (major) {
      std::snprintf(b, sizeof b, "<text x=\"%g\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n", kLeft - 6, y + 4,
                    format_tick(v).c_str());
      s += b;
    }
  });
  std::snprintf(b, sizeof b, "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"%s\"/>\n", kLeft,
                kTop, kRight - kLeft, kBottom - kTop, kInk.hex().c_str());
  s += b;
  std::snprintf(b, sizeof b, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", (kLeft + kRight) / 2,
                kBottom + 42, kXLabel);
  s += b;
  std::snprintf(b, sizeof b,
                "<text transform=\"translate(%g %g) rotate(-90)\" text-anchor=\"middle\">%s</text>\n", kLeft - 58,
                (kTop + kBottom) / 2, kYLabel);
  s += b;
  for (size_t i = 0; i < plot.curves.size(); ++i) {
    const PlotCurve& c = plot.curves[i];
    const std::string colour = kPalette[i % std::size(kPalette)].hex();
    std::string path;
    for (const PlotPoint& p : c.points) {
      if (!placeable(p)) continue;
      std::snprintf(b, sizeof b, "%s%.1f,%.1f", path.empty() ? "" : " ", L.px(p.seconds), L.py(p.rmse));
      path += b;
    }
    s += "<g>\n";
    if (!path.empty()) {
      s += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
           (c.dashed ? " stroke-dasharray=\"6 4\"" : "") + " points=\"" + path + "\"/>\n";
    }
    for (const PlotPoint& p : c.points) {
      if (!placeable(p)) continue;
      std::snprintf(b, sizeof b, "<g><title>%s=%s: %g s, RMSE %g</title><circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/></g>\n",
                    html_escape(c.name).c_str(), html_escape(p.label).c_str(), p.seconds, p.rmse, L.px(p.seconds), L.py(p.rmse),
                    colour.c_str());
      s += b;
      std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"%s\">%s</text>\n",
                    L.px(p.seconds) + 5, L.py(p.rmse) - 5, colour.c_str(), html_escape(p.label).c_str());
      s += b;
    }
    const double ly = PlotLayout::legend_y(i);
    std::snprintf(b, sizeof b,
                  "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\" stroke-width=\"2\"%s/>\n"
                  "<text x=\"%g\" y=\"%g\">%s</text>\n",
                  PlotLayout::kLegendX, ly, PlotLayout::kLegendX + 24, ly, colour.c_str(),
                  c.dashed ? " stroke-dasharray=\"6 4\"" : "", PlotLayout::kLegendX + 30, ly + 4, html_escape(c.name).c_str());
    s += b;
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

FloatImage plot_image(const Plot& plot) {
  const PlotLayout L(plot);
  Canvas canvas;
  canvas.text(plot.title, kLeft, 10, 2, kInk);
  PlotLayout::decades(L.x0, L.x1, [&](double v, bool major) {
    const double x = std::round(L.px(v)) + 0.5;
    canvas.line(x, kTop, x, kBottom, 1, major ? kGridMajor : kGrid);
    if (major) {
      const std::string t = format_tick(v);
      canvas.text(t, x - text_width(t) / 2.0 * 1, kBottom + 8, 1, kInk);
    }
  });
  PlotLayout::decades(L.y0, L.y1, [&](double v, bool major) {
    const double y = std::round(L.py(v)) + 0.5;
    canvas.line(kLeft, y, kRight, y, 1, major ? kGridMajor : kGrid);
    if (major) {
      const std::string t = format_tick(v);
      canvas.text(t, kLeft - 6 - text_width(t), y - 3, 1, kInk);
    }
  });
  canvas.line(kLeft, kTop, kRight, kTop, 1, kInk);
  canvas.line(kRight, kTop, kRight, kBottom, 1, kInk);
  canvas.line(kRight, kBottom, kLeft, kBottom, 1, kInk);
  canvas.line(kLeft, kBottom, kLeft, kTop, 1, kInk);
  canvas.text(kXLabel, (kLeft + kRight) / 2 - text_width(kXLabel), kBottom + 28, 2, kInk);
  canvas.text(kYLabel, kLeft - 72, (kTop + kBottom) / 2 + text_width(kYLabel) / 2.0 * 1, 1, kInk, true);
  for (size_t i = 0; i < plot.curves.size(); ++i) {
    const PlotCurve& c = plot.curves[i];
    const Colour colour = kPalette[i % std::size(kPalette)];
    const PlotPoint* previous = nullptr;
    for (const PlotPoint& p : c.points) {
      if (!placeable(p)) continue;
      if (previous)
        canvas.line(L.px(previous->seconds), L.py(previous->rmse), L.px(p.seconds), L.py(p.rmse), 2, colour,
                    c.dashed ? 5 : 0);
      previous = &p;
    }
    for (const PlotPoint& p : c.points) {
      if (!placeable(p)) continue;
      canvas.disc(L.px(p.seconds), L.py(p.rmse), 3.5, colour);
      canvas.text(p.label, L.px(p.seconds) + 5, L.py(p.rmse) - 12, 1, colour);
    }
    const double ly = PlotLayout::legend_y(i);
    canvas.line(PlotLayout::kLegendX, ly, PlotLayout::kLegendX + 24, ly, 2, colour, c.dashed ? 5 : 0);
    canvas.text(c.name, PlotLayout::kLegendX + 30, ly - 7, 2, kInk);
  }
  return canvas.take();
}

}  // namespace vermeer::cli::sweep
