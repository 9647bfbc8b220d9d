#pragma once
// The figure list (docs/REPORTS.md) and the gnuplot scripts that draw them,
// from data files written by write_figure_data(). Three layouts:
//   run figure      one run (`starling plot`);
//   side by side    the same figure for two runs, proposed left, baseline right
//                   (the paper's (a)/(b) layout; `starling compare`);
//   overlay         every seed of every controller in one panel (compare's time series).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "starling/report/figure_data.hpp"
#include "starling/report/run_data.hpp"

namespace starling::report {

enum class FigureId { paths_3d, paths_xy, states, order, tracking, safety, obstacle_distance, patterns };

struct FigureInfo {
  FigureId id;
  std::string_view name;     ///< file stem: <name>.png
  std::string_view title;    ///< short title drawn on the figure
  std::string_view caption;  ///< one line: what the figure shows
  std::string_view paper;    ///< the paper's figures it corresponds to
  bool overlay_in_compare;   ///< compare overlays all runs (else side by side, first seed)
};

/// Every figure, in report order.
std::span<const FigureInfo> figure_list();
const FigureInfo& figure_info(FigureId id);

/// A run whose data files were written under `tag`.
struct PlotRun {
  const RunData* run = nullptr;
  std::string tag;
};

/// Script for one run's figure (terminal and output are set by render_figures).
std::string run_figure_script(FigureId id, const PlotRun& run, const Extent& extent, const SeriesRanges& ranges);

/// Script drawing `left` and `right` side by side with shared axes.
std::string side_by_side_script(FigureId id, const PlotRun& left, const PlotRun& right, const Extent& extent,
                                const SeriesRanges& ranges);

/// Script overlaying every run; `groups[c]` are the runs (seeds) of controller c,
/// drawn in controller c's colour, the first seed of each group drawn thicker.
std::string overlay_script(FigureId id, const std::vector<std::vector<PlotRun>>& groups, const SeriesRanges& ranges);

}  // namespace starling::report
