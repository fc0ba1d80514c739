// Internal: figures drawn by gnuplot as PNG and SVG for the reproduction report.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fieldguide::app {

/// One curve (or point set) of a figure. z is used by 3-D figures only.
struct Series {
  std::string label;
  std::vector<double> x, y, z;
  std::string style = "lines";  ///< gnuplot style: lines, points, linespoints, steps
};

struct Figure {
  std::string name;  ///< file stem: NAME.png, NAME.svg (and NAME.dat, NAME.gp)
  std::string title, xlabel, ylabel, zlabel;
  std::vector<Series> series;
  bool equal_axes = false;  ///< same scale on x and y (trajectories in the plane)
  bool log_y = false;
  bool three_d = false;
  std::vector<std::string> extra;  ///< more gnuplot commands before the plot (objects, ranges)
};

/// What rendering produced; `ok` false with a message when gnuplot is missing
/// or failed (the report still lists the figure and says why).
struct RenderedFigure {
  bool ok = false;
  std::string png, svg;  ///< file names relative to the output folder
  std::string message;
};

/// True when a gnuplot with the pngcairo and svg terminals can be run.
bool gnuplot_available();

/// Writes DIR/NAME.dat and DIR/NAME.gp and runs gnuplot on them.
RenderedFigure render_figure(const Figure& figure, const std::filesystem::path& dir);

}  // namespace fieldguide::app
