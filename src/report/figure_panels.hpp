#pragma once
// The panels of the figures, shared by the three layouts of figures.cpp (one
// run, side by side, overlay): gnuplot commands for one row of one figure.

#include <sstream>
#include <string>
#include <vector>

#include "starling/report/figures.hpp"

namespace starling::report::panel {

/// Whether a panel draws key entries, and where (empty: the panel's own default).
struct KeyPlace {
  bool on = true;
  std::string where;
};
inline const KeyPlace kNoKey{false, ""};

/// Shortest round-trip text of a number; "[lo:hi]", widened when the range is flat.
std::string num(double v);
std::string range(double lo, double hi);
/// The quoted name of a run's data file of `kind` ("metrics", ...).
std::string file(const PlotRun& r, const char* kind);
/// `verb` followed by the clauses, one per continued line.
std::string plot_command(const char* verb, const std::vector<std::string>& clauses);
/// Settings every panel starts from (and "unset title", which layouts replace).
void panel_defaults(std::ostringstream& s);
/// Rows of a one-run figure.
int row_count(FigureId id);
void order_panel(std::ostringstream& s, const SeriesRanges& g);
void tracking_row(std::ostringstream& s, int row, const SeriesRanges& g);
void safety_panel(std::ostringstream& s, const SeriesRanges& g);
/// Commands for row `row` of figure `id` for one run (panel settings included).
void run_row(std::ostringstream& s, FigureId id, int row, const PlotRun& r, const Extent& e, const SeriesRanges& g,
             const KeyPlace& key, bool side = false);

}  // namespace starling::report::panel
