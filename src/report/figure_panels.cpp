// The panels of the figures (figures.cpp puts them into layouts): axes,
// ranges and plot commands of each figure's rows for one run.

#include "report/figure_panels.hpp"

#include <algorithm>
#include <cmath>

#include "starling/common/number_format.hpp"
#include "starling/report/gnuplot.hpp"

namespace starling::report::panel {

std::string num(double v) { return format_double(v); }

std::string range(double lo, double hi) {
  if (!(hi > lo)) {  // a flat series: give it some room instead of gnuplot's warning
    const double pad = std::max(1e-3, std::fabs(lo) * 0.05);
    lo -= pad, hi += pad;
  }
  std::string r = "[";  // built step by step: GCC 12 gives a false -Wrestrict on "[" + s + ...
  r += num(lo);
  r += ':';
  r += num(hi);
  r += ']';
  return r;
}

/// A round tic step (1, 2 or 5 times a power of ten) giving about `count` intervals over `width`.
double nice_step(double width, int count) {
  const double raw = width / count, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= 1.25 * m * p) return m * p;  // allow a few more intervals rather than far fewer
  return 10 * p;
}

/// Pads [lo, hi] by `frac` of its width on both sides.
std::pair<double, double> padded(double lo, double hi, double frac) {
  const double p = std::max((hi - lo) * frac, 1e-3);
  return {lo - p, hi + p};
}

std::string file(const PlotRun& r, const char* kind) { return gp_quote(r.tag + "_" + kind + ".dat"); }

/// "plot a, b, c" from clauses.
std::string plot_command(const char* verb, const std::vector<std::string>& clauses) {
  std::string s = verb;
  for (std::size_t k = 0; k < clauses.size(); ++k) s += (k ? ", \\\n  " : " ") + clauses[k];
  return s + "\n";
}

/// Every UAV as a thin line of columns `using`, the first one carrying the key entry.
std::string uav_lines(const PlotRun& r, const std::string& using_cols, bool key) {
  const int n = r.run->uav_count;
  const std::string title =
      key ? "title (i==0 ? " + gp_quote("UAVs (" + std::to_string(n) + ")") + " : \"\")" : std::string("notitle");
  return "for [i=0:" + std::to_string(n - 1) + "] " + file(r, "uav") + " index i using " + using_cols +
         " with lines lw 0.7 lc rgb C[i%10+1] " + title;
}

std::string leader_line(const PlotRun& r, const std::string& using_cols, bool key) {
  return file(r, "leader") + " using " + using_cols + " with lines lw 2.5 lc rgb \"black\" " +
         (key ? "title \"virtual leader\"" : "notitle");
}

/// Common per-panel resets: multiplot keeps settings from panel to panel.
void panel_defaults(std::ostringstream& s) {
  s << "set size noratio\nset view 60, 30\nset view noequal\nset grid back\nunset label\nunset title\n"
    << "set xtics autofreq\nset ytics autofreq\nset style fill solid 1.0 noborder\n"
    << "set key top right vertical maxrows auto opaque box lc rgb \"#c0c0c0\" samplen 2\n"
    << "set autoscale\nset format y \"%g\"\n";
}


/// Key placement; a panel without key entries unsets it (else gnuplot draws an empty box).
std::string key_at(const KeyPlace& key, const char* fallback) {
  if (!key.on) return "unset key\n";
  return "set key " + (key.where.empty() ? std::string(fallback) : key.where) + "\n";
}

int row_count(FigureId id) { return id == FigureId::states ? 3 : id == FigureId::tracking ? 2 : 1; }

void time_axis(std::ostringstream& s, const SeriesRanges& g) {
  s << "set xlabel \"t (s)\"\nset xrange [0:" << num(g.t1) << "]\n";
}

void paths_xy(std::ostringstream& s, const PlotRun& r, const Extent& e, const KeyPlace& key) {
  const RunData& run = *r.run;
  s << "set size ratio -1\nset xlabel \"x (m)\"\nset ylabel \"y (m)\"\nset xrange " << range(e.x0, e.x1)
    << "\nset yrange " << range(e.y0, e.y1)
    << "\n"
    // A wide, flat region leaves room below the plot rather than beside it.
    << key_at(key, (e.x1 - e.x0) > 1.3 * (e.y1 - e.y0) ? "outside below center horizontal" : "outside right top");
  std::vector<std::string> c;
  const bool moving = has_moving_obstacles(run);
  const bool fixed = std::any_of(run.scenario.obstacles.begin(), run.scenario.obstacles.end(),
                                 [](const ObstacleSpec& o) { return o.motion.type == MotionType::fixed; });
  if (moving) {
    c.push_back(file(r, "swept_xy") + " with filledcurves closed fc rgb \"#f5cfa6\" fs solid 1.0 noborder " +
                (key.on ? "title \"moving obstacle: swept path\"" : "notitle"));
    c.push_back(file(r, "path_xy") + " using 1:2 with lines dt 2 lw 1.2 lc rgb \"#b35900\" " +
                (key.on ? "title \"moving obstacle: centre path\"" : "notitle"));
  }
  if (!run.scenario.obstacles.empty())
    c.push_back(file(r, "obs_xy") +
                " with filledcurves closed fc rgb \"#a9a9a9\" fs solid 1.0 border lc rgb \"#404040\" " +
                (key.on ? std::string(moving ? "title \"obstacle (at t = 0)\"" : "title \"obstacle\"") : "notitle"));
  if (fixed)
    c.push_back(file(r, "zone_xy") + " with lines dt 3 lw 1 lc rgb \"#505050\" " +
                (key.on ? "title \"virtual zone\"" : "notitle"));
  c.push_back(uav_lines(r, "2:3", key.on));
  c.push_back(leader_line(r, "2:3", key.on));
  s << plot_command("plot", c);
}

void paths_3d(std::ostringstream& s, const PlotRun& r, const Extent& e, const KeyPlace& key, bool side) {
  const RunData& run = *r.run;
  // Alone on the canvas the box can be enlarged; side by side it must stay inside its half.
  s << "set view 62, 35, " << (side ? "1" : "1.25") << "\nset view equal xy\nset xyplane at " << num(e.z0) << "\n"
    << "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\nset zlabel \"h (m)\" rotate parallel offset 2, 0\n"
    // Tic labels crowd on a foreshortened 3-D axis: about four intervals each.
    << "set xtics " << num(nice_step(e.x1 - e.x0, 4)) << "\nset ytics " << num(nice_step(e.y1 - e.y0, 4)) << "\n"
    << "set xrange " << range(e.x0, e.x1) << "\nset yrange " << range(e.y0, e.y1) << "\nset zrange "
    << range(e.z0, e.z1)
    << "\nset pm3d depthorder\nunset colorbox\n"
    // Placed on the canvas, the key takes no room from the 3-D box, which then stays centred.
    << key_at(key, "at screen 0.99, 0.88 right top") << "set style fill transparent solid 0.45 noborder\n";
  std::vector<std::string> c;
  if (!run.scenario.obstacles.empty()) {
    c.push_back(file(r, "obs3d") + " with pm3d fc rgb \"#909090\" notitle");
    // pm3d surfaces draw no key sample: a key-only entry stands in for them.
    if (key.on)
      c.push_back(std::string("keyentry with boxes lc rgb \"#909090\" fc rgb \"#909090\" title ") +
                  (has_moving_obstacles(run) ? "\"obstacles (moving ones along their path)\"" : "\"obstacles\""));
  }
  if (has_moving_obstacles(run))
    c.push_back(file(r, "path_xy") + " using 1:2:3 with lines dt 2 lw 1.2 lc rgb \"#b35900\" " +
                (key.on ? "title \"moving obstacle: centre path\"" : "notitle"));
  c.push_back(uav_lines(r, "2:3:4", key.on));
  c.push_back(leader_line(r, "2:3:4", key.on));
  s << plot_command("splot", c);
}

void states_row(std::ostringstream& s, int row, const PlotRun& r, const SeriesRanges& g, const KeyPlace& key) {
  time_axis(s, g);
  static const char* label[] = {"airspeed V (m/s)", "heading ψ (deg)", "altitude h (m)"};
  static const char* col[] = {"1:5", "1:6", "1:4"};
  const auto [lo, hi] = row == 0   ? padded(g.V0, g.V1, 0.05)
                        : row == 1 ? padded(g.psi0, g.psi1, 0.05)
                                   : padded(g.h0, g.h1, 0.05);
  s << "set ylabel \"" << label[row] << "\"\nset yrange " << range(lo, hi) << "\n"
    << key_at(row == 0 ? key : kNoKey, "top right");
  if (row != 2) s << "set xlabel \"\"\n";
  s << plot_command("plot", {uav_lines(r, col[row], key.on && row == 0), leader_line(r, col[row], key.on && row == 0)});
}

void order_panel(std::ostringstream& s, const SeriesRanges& g) {
  time_axis(s, g);
  s << "set ylabel \"order parameter Φ\"\nset yrange " << range(std::min(0.0, g.order0) - 0.05, 1.05) << "\n"
    << "set key bottom right\n";
}

void tracking_row(std::ostringstream& s, int row, const SeriesRanges& g) {
  time_axis(s, g);
  if (row == 0)
    s << "set ylabel \"position error e_q (m)\"\nset yrange " << range(0, g.e_max * 1.05) << "\nset xlabel \"\"\n";
  else {
    const auto [lo, hi] = padded(std::min(g.eh0, 0.0), std::max(g.eh1, 0.0), 0.05);
    s << "set ylabel \"altitude error e_h (m)\"\nset yrange " << range(lo, hi) << "\n";
  }
}

void safety_panel(std::ostringstream& s, const SeriesRanges& g) {
  time_axis(s, g);
  s << "set ylabel \"safety Φ_s\"\nset yrange " << range(std::min(0.9, g.safety0 - 0.02), 1.02) << "\n"
    << "set key bottom right\n";
}

void obstacle_distance(std::ostringstream& s, const PlotRun& r, const SeriesRanges& g, const KeyPlace& key) {
  const RunData& run = *r.run;
  const Scenario& sc = run.scenario;
  const double contact = sc.safety_margin + sc.vehicle.body_radius, zone = sc.virtual_zone_clearance;
  // Far-away obstacles would squash the close approaches: cut the axis at twice the sensor range.
  const double top = std::min(std::max(g.clear1, zone * 1.5), std::max(2 * sc.sensor.range, 2 * zone));
  time_axis(s, g);
  s << "set ylabel \"minimum distance to obstacle surface (m)\"\nset yrange "
    << range(std::min(g.clear0, contact) - 1, top) << "\n"
    << key_at(key, "outside right top");
  std::vector<std::string> c;
  const std::size_t k_obs = run.obstacles.size();
  for (std::size_t k = 0; k < k_obs; ++k)
    c.push_back(file(r, "clear") + " index " + std::to_string(k) + " using 1:2 with lines lw 1.3 lc rgb C[" +
                std::to_string(k % 10 + 1) + "] dt " + std::to_string(k / 10 % 4 + 1) + " " +
                (key.on && k_obs <= 24 ? "title \"Obs" + std::to_string(k + 1) + "\"" : "notitle"));
  c.push_back(num(contact) + " with lines lw 2 dt 2 lc rgb \"#c00000\" " +
              (key.on ? "title " + gp_quote("contact (" + num(contact) + " m)") : std::string("notitle")));
  c.push_back(num(zone) + " with lines lw 1.5 dt 4 lc rgb \"#404040\" " +
              (key.on ? "title " + gp_quote("virtual zone (" + num(zone) + " m)") : std::string("notitle")));
  if (k_obs == 0) s << "set label 1 \"no obstacles in this scenario\" at graph 0.5, 0.5 center\n";
  s << plot_command("plot", c);
}

void patterns(std::ostringstream& s, const PlotRun& r, const SeriesRanges& g, const KeyPlace& key) {
  const std::string m = file(r, "metrics");
  time_axis(s, g);
  s << "set ylabel \"UAVs\"\nset yrange [0:" << g.uav_count << "]\nset grid front\n"
    << key_at(key, "outside right top");
  auto title = [&](const char* t) { return key.on ? std::string("title \"") + t + "\"" : std::string("notitle"); };
  s << plot_command(
      "plot",
      {m + " using 1:(0):6 with filledcurves fc rgb \"#9ecae1\" fs solid 1.0 " + title("collective"),
       m + " using 1:6:($6+$7) with filledcurves fc rgb \"#fd8d3c\" fs solid 1.0 " + title("evasion"),
       m + " using 1:($6+$7):($6+$7+$8) with filledcurves fc rgb \"#74c476\" fs solid 1.0 " + title("following")});
}

/// Commands for row `row` of figure `id` for one run (panel settings included).
void run_row(std::ostringstream& s, FigureId id, int row, const PlotRun& r, const Extent& e, const SeriesRanges& g,
             const KeyPlace& key, bool side) {
  panel_defaults(s);
  const std::string m = file(r, "metrics");
  switch (id) {
    case FigureId::paths_3d:
      paths_3d(s, r, e, key, side);
      break;
    case FigureId::paths_xy:
      paths_xy(s, r, e, key);
      break;
    case FigureId::states:
      states_row(s, row, r, g, key);
      break;
    case FigureId::order:
      order_panel(s, g);
      if (!key.on) s << "unset key\n";
      s << plot_command("plot", {m + " using 1:2 with lines lw 1.8 lc rgb \"#1f77b4\" " +
                                 (key.on ? "title \"order Φ\"" : std::string("notitle"))});
      break;
    case FigureId::tracking:
      tracking_row(s, row, g);
      if (!key.on) s << "unset key\n";
      s << plot_command("plot", {m + " using 1:" + (row == 0 ? "4" : "5") + " with lines lw 1.8 lc rgb \"#1f77b4\" " +
                                 (key.on ? (row == 0 ? "title \"e_q = |q̄ − q_L|\"" : "title \"e_h = h̄ − h_L\"")
                                         : std::string("notitle"))});
      break;
    case FigureId::safety:
      safety_panel(s, g);
      if (!key.on) s << "unset key\n";
      s << plot_command("plot", {m + " using 1:3 with lines lw 1.8 lc rgb \"#1f77b4\" " +
                                 (key.on ? "title \"safety Φ_s\"" : std::string("notitle"))});
      break;
    case FigureId::obstacle_distance:
      obstacle_distance(s, r, g, key);
      break;
    case FigureId::patterns:
      patterns(s, r, g, key);
      break;
  }
}

}  // namespace starling::report::panel
