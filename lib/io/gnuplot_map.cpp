// Bed pictures: images of cell fields and particles coloured by a value (lib/io/gnuplot.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gnuplot-iostream.h>
#include <tuple>

#include "lib/io/gnuplot.h"
#include "lib/io/gnuplot_detail.h"

namespace hotbed {
namespace {

const char* palette_command(const std::string& name) {
  if (name == "voidage") return "set palette defined (0.3 '#08306b', 0.5 '#2171b5', 0.7 '#9ecae1', 0.9 '#f7fbff', 1.0 '#ffffff')\n";
  if (name == "gray") return "set palette gray\n";
  return "set palette defined (0 '#313695', 0.25 '#74add1', 0.5 '#ffffbf', 0.75 '#f46d43', 1 '#a50026')\n";
}

void range(Gnuplot& gp, const char* axis, const std::vector<double>& r) {
  if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1]) || !(r[1] > r[0])) return;
  char buf[128];
  std::snprintf(buf, sizeof buf, "set %srange [%.10g:%.10g]\n", axis, r[0], r[1]);
  gp << buf;
}

/// A tick step of 1, 2 or 5 times a power of ten giving about four intervals over `extent`.
double nice_step(double extent) {
  if (!(extent > 0) || !std::isfinite(extent)) return 0.0;
  const double raw = extent / 4.0, p = std::pow(10.0, std::floor(std::log10(raw))), f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

void ticks(Gnuplot& gp, const char* axis, const std::vector<double>& r, const std::vector<double>& data) {
  double lo = 1e300, hi = -1e300;
  if (r.size() == 2) {
    lo = r[0];
    hi = r[1];
  } else {
    for (double v : data)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  }
  const double step = nice_step(hi - lo);
  if (step <= 0) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "set %stics %.10g\n", axis, step);
  gp << buf;
}

void emit_map(Gnuplot& gp, const MapFigure& m) {
  gp << "reset\nset termoption noenhanced\nset size ratio -1\nunset grid\n";
  gp << "set title " << gnuplot_quote(m.title) << "\n";
  gp << "set xlabel " << gnuplot_quote(m.xlabel) << "\n";
  gp << "set ylabel " << gnuplot_quote(m.ylabel) << "\n";
  gp << "set cblabel " << gnuplot_quote(m.cblabel) << "\n";
  gp << palette_command(m.palette);
  range(gp, "x", m.xrange);
  range(gp, "y", m.yrange);
  range(gp, "cb", m.cbrange);
  ticks(gp, "x", m.xrange, m.x);
  ticks(gp, "y", m.yrange, m.y);
  std::vector<std::tuple<double, double, double>> pts;
  for (size_t k = 0; k < m.x.size() && k < m.y.size() && k < m.v.size(); ++k)
    if (std::isfinite(m.x[k]) && std::isfinite(m.y[k]) && std::isfinite(m.v[k])) pts.emplace_back(m.x[k], m.y[k], m.v[k]);
  if (pts.empty()) {
    gp << "set label 1 'no data' at graph 0.5, 0.5 center\nplot 2 notitle lc rgb 'white'\n";
    return;
  }
  const bool marks = !m.mark_x.empty();
  if (marks) gp << "set key top right opaque\n"; else gp << "unset key\n";
  char ps[48];
  std::snprintf(ps, sizeof ps, "%.3g", m.point_size > 0 && m.point_size < 10 ? m.point_size : 0.25);
  if (m.kind == MapFigure::Kind::image) gp << "plot '-' using 1:2:3 with image notitle";
  else gp << "plot '-' using 1:2:3 with points pt 7 ps " << ps << " lc palette notitle";
  if (marks) gp << ", '-' using 1:2 with points pt 6 ps " << ps << " lc rgb 'black' title " << gnuplot_quote(m.mark_title);
  gp << "\n";
  gp.send1d(pts);
  if (marks) {
    std::vector<std::pair<double, double>> mk;
    for (size_t k = 0; k < m.mark_x.size() && k < m.mark_y.size(); ++k) mk.emplace_back(m.mark_x[k], m.mark_y[k]);
    gp.send1d(mk);
  }
}

}  // namespace

bool render_maps_png(const std::vector<MapFigure>& panels, int rows, int cols, const std::string& png_path,
                     int width_px, int height_px) {
  return render_with(png_path, width_px, height_px, [&](Gnuplot& gp) {
    if (panels.size() > 1) gp << "set multiplot layout " << rows << "," << cols << "\n";
    for (const MapFigure& m : panels) emit_map(gp, m);
    if (panels.size() > 1) gp << "unset multiplot\n";
  });
}

}  // namespace hotbed
