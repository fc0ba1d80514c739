#include "plot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fieldguide::app {

namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void write_data(const Figure& f, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << std::setprecision(10);
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const Series& c = f.series[s];
    out << "# " << c.label << "\n";
    for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      // A NaN ends one piece of the curve: a blank line starts a new segment
      // in the same data block (several extremals in one series).
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
        out << "\n";
        continue;
      }
      out << c.x[i] << " " << c.y[i];
      if (f.three_d) out << " " << (i < c.z.size() ? c.z[i] : 0.0);
      out << "\n";
    }
    out << "\n\n";
  }
}

std::string plot_command(const Figure& f, const std::string& data) {
  std::ostringstream p;
  p << (f.three_d ? "splot " : "plot ");
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    if (s) p << ", \\\n     ";
    p << quoted(data) << " index " << s << (f.three_d ? " using 1:2:3" : " using 1:2") << " with "
      << f.series[s].style << " title " << quoted(f.series[s].label);
  }
  return p.str();
}

}  // namespace

bool gnuplot_available() {
  return std::system("gnuplot -e \"set terminal pngcairo; set terminal svg\" >/dev/null 2>&1") == 0;
}

RenderedFigure render_figure(const Figure& f, const std::filesystem::path& dir) {
  RenderedFigure r;
  std::filesystem::create_directories(dir);
  const std::filesystem::path data = dir / (f.name + ".dat"), script = dir / (f.name + ".gp"),
                              log = dir / (f.name + ".log");
  write_data(f, data);
  r.png = f.name + ".png";
  r.svg = f.name + ".svg";
  std::ostringstream gp;
  gp << "set encoding utf8\n"
     << "set title " << quoted(f.title) << "\n"
     << "set xlabel " << quoted(f.xlabel) << "\nset ylabel " << quoted(f.ylabel) << "\n";
  if (f.three_d) gp << "set zlabel " << quoted(f.zlabel) << " rotate parallel\nset ticslevel 0\n";
  gp << "set grid\nset key outside right top\n";
  // Curves sitting on a bound (genes, bang-bang controls) stay visible.
  if (!f.three_d) gp << "set offsets 0, 0, graph 0.05, graph 0.05\n";
  if (f.equal_axes) gp << (f.three_d ? "set view equal xy\n" : "set size ratio -1\n");
  if (f.log_y) gp << "set logscale y\nset format y '10^{%T}'\n";
  for (const auto& e : f.extra) gp << e << "\n";
  const std::string plot = plot_command(f, data.string());
  gp << "set terminal pngcairo size 900,600 enhanced font 'sans,10'\n"
     << "set output " << quoted((dir / r.png).string()) << "\n"
     << plot << "\n"
     << "set terminal svg size 900,600 dynamic enhanced font 'sans,10'\n"
     << "set output " << quoted((dir / r.svg).string()) << "\n"
     << plot << "\nset output\n";
  std::ofstream(script) << gp.str();
  const std::string cmd =
      "gnuplot " + shell_quoted(script.string()) + " >" + shell_quoted(log.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  r.ok = rc == 0 && std::filesystem::exists(dir / r.png) && std::filesystem::exists(dir / r.svg);
  if (!r.ok) {
    std::ifstream in(log);
    std::ostringstream ss;
    ss << in.rdbuf();
    r.message = "gnuplot failed (exit " + std::to_string(rc) + "): " + ss.str().substr(0, 400);
  } else {
    std::filesystem::remove(log);
  }
  return r;
}

}  // namespace fieldguide::app
