// SVG charts.
#include "swarm/app/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace swarm::app {

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

// A "nice" tick step for a span (1, 2 or 5 times a power of ten).
double TickStep(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

}  // namespace

SvgChart::SvgChart(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void SvgChart::AddSeries(const std::string& name,
                         const std::vector<double>& x,
                         const std::vector<double>& y,
                         const std::string& color,
                         bool points_only) {
  series_.push_back({name, color, x, y, points_only});
}

std::string SvgChart::Render(int W, int H) const {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series_) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double L = 70, R = 160, T = 40, B = 50;  // margins (legend on the right)
  const double pw = W - L - R, ph = H - T - B;
  if (equal_) {
    const double sx = (x1 - x0) / pw, sy = (y1 - y0) / ph, s = std::max(sx, sy);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * s * pw, x1 = cx + 0.5 * s * pw, y0 = cy - 0.5 * s * ph, y1 = cy + 0.5 * s * ph;
  }
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * pw; };
  auto Y = [&](double v) { return T + ph - (v - y0) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='15'>" << XmlEscape(title_)
    << "</text>\n";
  const double xs = TickStep(x1 - x0), ys = TickStep(y1 - y0);
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9 * xs; v += xs) {
    o << "<line x1='" << X(v) << "' y1='" << T << "' x2='" << X(v) << "' y2='" << T + ph
      << "' stroke='#e5e5e5'/><text x='" << X(v) << "' y='" << T + ph + 16
      << "' text-anchor='middle'>" << Num(v) << "</text>\n";
  }
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-9 * ys; v += ys) {
    o << "<line x1='" << L << "' y1='" << Y(v) << "' x2='" << L + pw << "' y2='" << Y(v)
      << "' stroke='#e5e5e5'/><text x='" << L - 6 << "' y='" << Y(v) + 4 << "' text-anchor='end'>"
      << Num(v) << "</text>\n";
  }
  o << "<rect x='" << L << "' y='" << T << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='#444'/>\n";
  o << "<text x='" << L + pw / 2 << "' y='" << H - 10 << "' text-anchor='middle'>"
    << XmlEscape(x_label_) << "</text>\n";
  o << "<text transform='translate(16," << T + ph / 2 << ") rotate(-90)' text-anchor='middle'>"
    << XmlEscape(y_label_) << "</text>\n";
  int row = 0;
  for (const auto& s : series_) {
    if (s.points_only) {
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        o << "<circle cx='" << X(s.x[i]) << "' cy='" << Y(s.y[i]) << "' r='" << point_radius_
          << "' fill='" << s.color << "'/>";
      }
    } else {
      o << "<polyline fill='none' stroke-width='1.5' stroke='" << s.color << "' points='";
      // Thin long series to at most ~4000 points; a chart cannot show more.
      const size_t step = std::max<size_t>(1, s.x.size() / 4000);
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); i += step) {
        o << X(s.x[i]) << "," << Y(s.y[i]) << " ";
      }
      o << "'/>";
    }
    if (s.name.empty()) continue;  // unnamed series stay out of the legend
    o << "\n<rect x='" << L + pw + 12 << "' y='" << T + 8 + 18 * row << "' width='14' height='4' "
      << "fill='" << s.color << "'/><text x='" << L + pw + 32 << "' y='" << T + 14 + 18 * row
      << "'>" << XmlEscape(s.name) << "</text>\n";
    ++row;
  }
  o << "</svg>\n";
  return o.str();
}

bool SvgChart::Write(const std::string& path, int W, int H) const {
  std::ofstream f(path);
  f << Render(W, H);
  return static_cast<bool>(f);
}

}  // namespace swarm::app
