// Minimal SVG line and scatter charts for reports: axes with ticks, several series, a legend.
#pragma once

#include <string>
#include <vector>

namespace swarm::app {

/// Text made safe for XML and HTML content and attribute values.
std::string XmlEscape(const std::string& text);

class SvgChart {
 public:
  SvgChart(std::string title, std::string x_label, std::string y_label);

  /// A polyline (or points only) in data coordinates.
  void AddSeries(const std::string& name,
                 const std::vector<double>& x,
                 const std::vector<double>& y,
                 const std::string& color,
                 bool points_only = false);
  /// Radius of scatter points in pixels (3 by default).
  void SetPointRadius(double r) { point_radius_ = r; }
  /// Keeps the x and y scales equal (for tracks in metres).
  void SetEqualAxes(bool equal) { equal_ = equal; }

  std::string Render(int width_px = 720, int height_px = 480) const;
  /// Writes the chart; false if the file cannot be written.
  bool Write(const std::string& path, int width_px = 720, int height_px = 480) const;

 private:
  struct Series {
    std::string name, color;
    std::vector<double> x, y;
    bool points_only;
  };
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  bool equal_ = false;
  double point_radius_ = 3.0;
};

}  // namespace swarm::app
