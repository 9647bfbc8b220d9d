#pragma once
// Figures of a sweep, drawn by gnuplot (Debian package gnuplot-nox): for each
// base scenario and each grid key, the panels (plot_panels) against that key, one line
// per controller with its 95% band. Where a grid key has several values, runs
// are pooled over the other grid keys (marginal means); a controller that
// does not have a `controller.*` key is drawn as a flat line at its overall value.
//
// Each figure is DIR/plots/<scenario>__<key>.png with the gnuplot script (.gp)
// and data (.dat) beside it, so it can be restyled and redrawn by hand. The
// .png is written under a temporary name and renamed only when gnuplot succeeded.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "starling/sweep/run_row.hpp"

namespace starling::sweep {

/// gnuplot is missing or failed; the message says which figure and why.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One panel of a figure: (figure column, title). "success_rate" is the success share.
struct MainFigure {
  std::string column;  ///< "success_rate" or a summary.json metric field of the run-format schema
  std::string title;
};
/// The panels drawn when the sweep file has no `plots`, after the success rate.
std::vector<std::string> default_plot_fields();
/// The panels of the sweep's figures, in order: the success rate, then `plots` or the defaults.
std::vector<MainFigure> plot_panels(const SweepSpec& spec);

/// Writes every figure into `dir`/plots (created); returns the PNG paths.
/// Nothing is drawn for a sweep without grid keys. @throws PlotError.
std::vector<std::filesystem::path> write_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                               const RunList& list, const std::vector<RunRow>& rows);

}  // namespace starling::sweep
