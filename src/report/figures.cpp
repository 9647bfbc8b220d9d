#include "starling/report/figures.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <sstream>

#include "starling/common/number_format.hpp"
#include "starling/report/gnuplot.hpp"
#include "starling/report/run_stats.hpp"
#include "report/figure_panels.hpp"

namespace starling::report {

using namespace panel;  // the panels are this file's vocabulary

namespace {

constexpr std::array<FigureInfo, 8> kFigures = {{
    {FigureId::paths_3d, "paths_3d", "Flight paths (3-D)",
     "Flight paths in 3-D with the obstacles and the virtual leader's path", "Fig. 10a,b, 22", false},
    {FigureId::paths_xy, "paths_xy", "Flight paths (x-y plane)",
     "Flight paths in the x-y plane; obstacles to scale, moving ones as their swept path, dotted: virtual zone",
     "Fig. 10c,d, 16, 22", false},
    {FigureId::states, "states", "Airspeed, heading and altitude",
     "Airspeed, heading and altitude of every UAV, the virtual leader's on top", "Fig. 11, 17, 23", false},
    {FigureId::order, "order", "Order parameter", "Order parameter over time", "Fig. 12, 18, 24", true},
    {FigureId::tracking, "tracking", "Tracking error", "Position and altitude tracking error of the swarm centroid",
     "Fig. 13, 19, 25", true},
    {FigureId::safety, "safety", "Safety parameter", "Safety parameter over time", "Fig. 14, 20, 26", true},
    {FigureId::obstacle_distance, "obstacle_distance", "Minimum distance between each obstacle and the swarm",
     "Minimum distance from each obstacle's surface to the swarm, with the contact and virtual-zone boundaries",
     "Fig. 15, 21, 27", false},
    {FigureId::patterns, "patterns", "Pattern occupancy",
     "Pattern occupancy: UAVs in the collective, evasion and following patterns", "(not in the paper)", false},
}};

// tab10: distinct, colour-blind tolerant; UAVs cycle through it.
constexpr const char* kPalette =
    "array C[10] = [\"#1f77b4\", \"#ff7f0e\", \"#2ca02c\", \"#d62728\", \"#9467bd\", \"#8c564b\", \"#e377c2\", "
    "\"#7f7f7f\", \"#bcbd22\", \"#17becf\"]\n";
constexpr std::array<const char*, 4> kGroupColour = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
constexpr std::array<const char*, 4> kGroupColourFaint = {"#801f77b4", "#80d62728", "#802ca02c", "#809467bd"};

/// Margins that line panels up in a multiplot column (character units).
void multiplot_margins(std::ostringstream& s, FigureId id) {
  if (id == FigureId::paths_3d || id == FigureId::paths_xy) return;
  s << "set lmargin 10\n";
  // Figures with the key in the right margin keep gnuplot's automatic margin, which makes room for it.
  if (id != FigureId::obstacle_distance && id != FigureId::patterns) s << "set rmargin 3\n";
}

/// Side by side, both panels must keep the same size: keys either sit in both
/// panels' margins or are placed on the canvas (screen coordinates) by the right one.
KeyPlace side_key(FigureId id, int column) {
  switch (id) {
    case FigureId::paths_3d:
    case FigureId::paths_xy:
      return column == 1 ? KeyPlace{true, "at screen 0.5, 0.06 center center horizontal maxrows 2"} : kNoKey;
    case FigureId::states:
      return column == 1 ? KeyPlace{true, "at screen 0.995, 0.995 right top horizontal maxrows 1"} : kNoKey;
    case FigureId::obstacle_distance:
    case FigureId::patterns:
      return column == 1 ? KeyPlace{} : kNoKey;  // room made by side_margins()
    default:
      return KeyPlace{};
  }
}

/// Side by side with a tall key: both panels get the same width by explicit
/// screen margins, and the key sits in the right panel's wide right margin.
void side_margins(std::ostringstream& s, FigureId id, int column) {
  if (id != FigureId::obstacle_distance && id != FigureId::patterns) return;
  s << (column == 0 ? "set lmargin at screen 0.08\nset rmargin at screen 0.44\n"
                    : "set lmargin at screen 0.52\nset rmargin at screen 0.88\n");
}

}  // namespace

std::span<const FigureInfo> figure_list() { return kFigures; }

const FigureInfo& figure_info(FigureId id) {
  for (const FigureInfo& f : kFigures)
    if (f.id == id) return f;
  assert(false);
  return kFigures[0];
}

std::string run_figure_script(FigureId id, const PlotRun& run, const Extent& extent, const SeriesRanges& ranges) {
  std::ostringstream s;
  s << kPalette;
  const std::string title = std::string(figure_info(id).title) + "\n" + run.run->title();
  const int rows = row_count(id);
  if (rows == 1) {
    // run_row's defaults unset the title: put it in their place.
    std::ostringstream body;
    run_row(body, id, 0, run, extent, ranges, KeyPlace{});
    std::string b = body.str();
    const std::string unset = "unset title\n";
    b.replace(b.find(unset), unset.size(), "set title " + gp_quote(title) + "\n");
    s << b;
  } else {
    s << "set multiplot layout " << rows << ",1 title " << gp_quote(title) << "\n";
    multiplot_margins(s, id);
    for (int row = 0; row < rows; ++row) run_row(s, id, row, run, extent, ranges, KeyPlace{});
    s << "unset multiplot\n";
  }
  return s.str();
}

std::string side_by_side_script(FigureId id, const PlotRun& left, const PlotRun& right, const Extent& extent,
                                const SeriesRanges& ranges) {
  std::ostringstream s;
  s << kPalette;
  const int rows = row_count(id);
  const std::string title =
      left.run->scenario.name + ": " + std::string(figure_info(id).title) + ", seed " + std::to_string(left.run->seed);
  s << "set multiplot layout " << rows << ",2 columnsfirst title " << gp_quote(title) << "\n";
  multiplot_margins(s, id);
  const PlotRun* runs[] = {&left, &right};
  for (int c = 0; c < 2; ++c)
    for (int row = 0; row < rows; ++row) {
      std::ostringstream body;
      side_margins(body, id, c);
      run_row(body, id, row, *runs[c], extent, ranges, side_key(id, c), true);
      std::string b = body.str();
      if (row == 0) {
        const std::string unset = "unset title\n";
        b.replace(
            b.find(unset), unset.size(),
            "set title " + gp_quote(std::string(c == 0 ? "(a) " : "(b) ") + runs[c]->run->controller_label()) + "\n");
      }
      s << b;
    }
  s << "unset multiplot\n";
  return s.str();
}

std::string overlay_script(FigureId id, const std::vector<std::vector<PlotRun>>& groups, const SeriesRanges& ranges) {
  assert(!groups.empty() && !groups[0].empty());
  std::ostringstream s;
  s << kPalette;
  const RunData& first = *groups[0][0].run;
  const std::size_t seeds = groups[0].size();
  const std::string title =
      first.scenario.name + ": " + std::string(figure_info(id).title) + ", " +
      (seeds == 1 ? "seed " + std::to_string(first.seed) : std::to_string(seeds) + " seeds (first seed drawn thicker)");
  // The order figure adds a zoom on the avoidance windows, where claim 3 is judged.
  bool any_window = false;
  double w0 = ranges.t1, w1 = 0, w_order = 1;
  for (const auto& group : groups)
    for (const PlotRun& r : group) {
      const AvoidanceWindow w = avoidance_window(r.run->metrics, r.run->scenario.sensor.range);
      if (!w.found) continue;
      any_window = true;
      w0 = std::min(w0, w.t0), w1 = std::max(w1, w.t1), w_order = std::min(w_order, w.order_min);
    }
  const int rows = id == FigureId::order && any_window && w1 > w0 ? 2 : row_count(id);
  const char* column = id == FigureId::order ? "2" : id == FigureId::safety ? "3" : nullptr;
  if (rows > 1) {
    s << "set multiplot layout " << rows << ",1 title " << gp_quote(title) << "\n";
    multiplot_margins(s, id);
  }
  for (int row = 0; row < rows; ++row) {
    panel_defaults(s);
    if (rows == 1) s << "set title " << gp_quote(title) << "\n";
    if (id == FigureId::order) order_panel(s, ranges);
    if (id == FigureId::order && row == 1)
      s << "set title \"during obstacle avoidance (zoom on the avoidance windows)\"\nset xrange " << range(w0, w1)
        << "\nset yrange " << range(std::max(-1.0, w_order - 0.02), 1.005) << "\nunset key\n";
    if (id == FigureId::safety) safety_panel(s, ranges);
    if (id == FigureId::tracking) {
      tracking_row(s, row, ranges);
      column = row == 0 ? "4" : "5";
      s << "set key top right\n";
    }
    std::vector<std::string> c;
    for (std::size_t gi = 0; gi < groups.size(); ++gi)
      for (std::size_t j = 0; j < groups[gi].size(); ++j) {
        const PlotRun& r = groups[gi][j];
        const std::string label = r.run->controller_label() +
                                  (groups[gi].size() == 1 ? "" : " (" + std::to_string(groups[gi].size()) + " seeds)");
        c.push_back(file(r, "metrics") + " using 1:" + column + " with lines lw " + (j == 0 ? "2.2" : "1.1") +
                    " lc rgb \"" + (j == 0 ? kGroupColour[gi % 4] : kGroupColourFaint[gi % 4]) + "\" " +
                    (j == 0 ? "title " + gp_quote(label) : std::string("notitle")));
      }
    s << plot_command("plot", c);
  }
  if (rows > 1) s << "unset multiplot\n";
  return s.str();
}

}  // namespace starling::report
