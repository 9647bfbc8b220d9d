#include "starling/sweep/plots.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "starling/common/number_format.hpp"
#include "starling/metrics/run_schema.hpp"
#include "starling/record/atomic_file.hpp"
#include "starling/report/gnuplot.hpp"
#include "starling/sweep/tables.hpp"

namespace starling::sweep {

namespace {

using report::gp_quote;

bool parse_number(const std::string& s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

std::string num(double v) { return std::isfinite(v) ? format_double(v) : "NaN"; }

/// mean, low, high of one figure of a group ("NaN" where undefined; a band of
/// zero width where there is a single run).
std::string figure_cells(const GroupStats& g, std::size_t main_index, const std::vector<std::size_t>& column_of) {
  const std::string col = main_figures()[main_index].column;
  if (col == "success_rate") {
    if (g.runs == 0) return "NaN NaN NaN";
    const RateInterval w = wilson_interval(g.successes, g.runs);
    return num(w.rate) + " " + num(w.low) + " " + num(w.high);
  }
  const std::size_t c = column_of[main_index];
  if (c == std::size_t(-1) || g.figures[c].n == 0) return "NaN NaN NaN";
  const SampleStats& s = g.figures[c];
  return num(s.mean) + " " + num(s.ci_low.value_or(s.mean)) + " " + num(s.ci_high.value_or(s.mean));
}

/// Runs gnuplot on `script` inside `dir` through the report's launcher.
void run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  std::string exe;
  try {
    exe = report::gnuplot_executable();
  } catch (const report::GnuplotError& e) {
    throw PlotError(std::string(e.what()) + "; or pass --no-plots");
  }
  const int status = report::run_gnuplot_script(exe, dir, script);
  const std::filesystem::path log = dir / (script + ".stderr");
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::error_code ec;
  std::filesystem::remove(log, ec);  // on failure its text is in the message
  if (status < 0) throw PlotError("cannot start gnuplot ('" + exe + "')");
  if (status != 0) throw PlotError("gnuplot failed on " + (dir / script).string() + ":\n" + text.str());
}

/// A summary field's figure, titled by its name and the schema's unit.
MainFigure metric_figure(schema::SummaryKey key) {
  const std::string_view unit = schema::summary_field(key.path).unit;
  return {key.str(), key.str() + (unit.empty() ? "" : " (" + std::string(unit) + ")")};
}

}  // namespace

const std::vector<MainFigure>& main_figures() {
  static const std::vector<MainFigure> figures = {
      {"success_rate", "success rate (safety.min = 1, no UAV contact)"},
      metric_figure("safety.min"),
      metric_figure("order.mean"),
      metric_figure("min_obstacle_clearance.min"),
      metric_figure("tracking_error.mean"),
      metric_figure("final.tracking_error"),
  };
  return figures;
}

std::vector<std::filesystem::path> write_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                               const RunList& list, const std::vector<RunRow>& rows) {
  std::vector<std::filesystem::path> written;
  if (spec.grid.empty()) return written;
  const std::filesystem::path plots = dir / "plots";
  std::error_code ec;
  std::filesystem::create_directories(plots, ec);
  if (ec) throw PlotError(plots.string() + ": cannot create: " + ec.message());

  const auto columns = figure_columns(rows);
  std::vector<std::size_t> column_of;
  for (const auto& m : main_figures()) {
    std::size_t c = std::size_t(-1);
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == m.column) c = k;
    column_of.push_back(c);
  }

  for (std::size_t b = 0; b < spec.bases.size(); ++b) {
    // Controllers of this base in run order, and the scenario name.
    std::vector<std::string> controllers;
    std::string scenario;
    for (const auto& r : list.runs)
      if (r.base == b) {
        scenario = r.scenario;
        if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end())
          controllers.push_back(r.controller);
      }
    for (std::size_t a = 0; a < spec.grid.size(); ++a) {
      const GridAxis& axis = spec.grid[a];
      std::vector<double> xs;
      bool numeric = true;
      for (std::size_t v = 0; v < axis.values.size(); ++v) {
        double x = double(v);
        numeric = numeric && parse_number(axis.values[v], x);
        xs.push_back(x);
      }
      if (!numeric)
        for (std::size_t v = 0; v < xs.size(); ++v) xs[v] = double(v);

      std::string data = "# " + scenario + ": figures against " + axis.key +
                         "; per controller block: x, then mean low high of each panel\n";
      for (const auto& c : controllers) {
        data += "# controller " + c + "\n";
        for (std::size_t v = 0; v < axis.values.size(); ++v) {
          // Runs of (base, controller) at this value, or all of them where the key does not apply.
          std::vector<const RunRow*> group;
          for (std::size_t i = 0; i < list.runs.size(); ++i) {
            const RunSpec& r = list.runs[i];
            if (r.base != b || r.controller != c) continue;
            if (!r.grid[a] || *r.grid[a] == axis.values[v]) group.push_back(&rows[i]);
          }
          const GroupStats g = group_stats(group, columns);
          data += num(xs[v]);
          for (std::size_t m = 0; m < main_figures().size(); ++m) {
            data += ' ';
            data += figure_cells(g, m, column_of);
          }
          data += "\n";
        }
        data += "\n\n";  // gnuplot: two blank lines separate data blocks (index)
      }

      std::string stem = scenario + "__" + axis.key;
      const std::string png = stem + ".png";
      std::string partial = ".";  // built step by step: GCC 12 gives a false -Wrestrict on "." + s + "..."
      partial += png;
      partial += ".partial";
      std::ostringstream gp;
      gp << "# Drawn by `starling sweep` (docs/SWEEPS.md); redraw with: gnuplot " << stem << ".gp\n"
         << "set terminal pngcairo noenhanced size 1500,900 font \"DejaVu Sans,10\"\n"
         << "set output " << gp_quote(partial) << "\n"
         << "set datafile missing \"NaN\"\n"
         << "set style fill transparent solid 0.2 noborder\n"
         << "set key top left opaque font \",8\"\n"
         << "set grid\n"
         << "set xlabel " << gp_quote(axis.key) << "\n"
         << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
      if (!numeric) {
        gp << "set xtics (";
        for (std::size_t v = 0; v < axis.values.size(); ++v) gp << (v ? ", " : "") << gp_quote(axis.values[v]) << " " << v;
        gp << ")\n";
      }
      gp << "set multiplot layout 2,3 title " << gp_quote(scenario + ": mean and 95% interval against " + axis.key) << "\n";
      for (std::size_t m = 0; m < main_figures().size(); ++m) {
        gp << "set title " << gp_quote(main_figures()[m].title) << "\n";
        if (main_figures()[m].column == "success_rate") gp << "set yrange [-0.05:1.05]\n";
        else gp << "set autoscale y\n";
        gp << "plot ";
        for (std::size_t c = 0; c < controllers.size(); ++c) {
          const std::size_t mean = 2 + 3 * m;
          gp << (c ? ", \\\n     " : "") << gp_quote(stem + ".dat") << " index " << c << " using 1:" << mean + 1 << ":"
             << mean + 2 << " with filledcurves lc " << c + 1 << " notitle, \\\n     " << gp_quote(stem + ".dat")
             << " index " << c << " using 1:" << mean << " with linespoints lc " << c + 1 << " lw 2 pt 7 title "
             << gp_quote(controllers[c]);
        }
        gp << "\n";
      }
      gp << "unset multiplot\n";
      write_file_atomically(plots / (stem + ".dat"), data);
      write_file_atomically(plots / (stem + ".gp"), gp.str());
      try {
        run_gnuplot(plots, stem + ".gp");
      } catch (const PlotError&) {
        std::filesystem::remove(plots / partial, ec);  // never leave a half-drawn figure
        throw;
      }
      std::filesystem::rename(plots / partial, plots / png, ec);
      if (ec) throw PlotError((plots / png).string() + ": cannot rename into place: " + ec.message());
      written.push_back(plots / png);
    }
  }
  return written;
}

}  // namespace starling::sweep
