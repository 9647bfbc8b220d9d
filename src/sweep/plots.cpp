#include "starling/sweep/plots.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "starling/common/file_text.hpp"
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
std::string figure_cells(const GroupStats& g, const std::string& col, std::size_t c) {
  if (col == "success_rate") {
    if (g.runs == 0) return "NaN NaN NaN";
    const RateInterval w = wilson_interval(g.successes, g.runs);
    return num(w.rate) + " " + num(w.low) + " " + num(w.high);
  }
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
  const std::string text = read_file_text(log).value_or("");
  std::error_code ec;
  std::filesystem::remove(log, ec);  // on failure its text is in the message
  if (status < 0) throw PlotError("cannot start gnuplot ('" + exe + "')");
  if (status != 0) throw PlotError("gnuplot failed on " + (dir / script).string() + ":\n" + text);
}

/// A summary field's figure, titled by its name and the schema's unit.
MainFigure metric_figure(std::string_view path) {
  const std::string_view unit = schema::summary_field(path).unit;
  const std::string name(path);
  return {name, name + (unit.empty() ? "" : " (" + std::string(unit) + ")")};
}

}  // namespace

std::vector<std::string> default_plot_fields() {
  return {schema::SummaryKey("safety.min").str(), schema::SummaryKey("order.mean").str(),
          schema::SummaryKey("min_obstacle_clearance.min").str(), schema::SummaryKey("tracking_error.mean").str(),
          schema::SummaryKey("final.tracking_error").str()};
}

std::vector<MainFigure> plot_panels(const SweepSpec& spec) {
  std::vector<MainFigure> panels = {{"success_rate", "success rate (safety.min = 1, no UAV contact)"}};
  for (const std::string& f : spec.plots.empty() ? default_plot_fields() : spec.plots) panels.push_back(metric_figure(f));
  return panels;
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
  const std::vector<MainFigure> panels = plot_panels(spec);
  std::vector<std::size_t> column_of;
  for (const auto& m : panels) {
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
      // Curves are drawn through the values in ascending order (names: in file order), so a
      // grid written [0, 20, 10, 5] is not a zig-zag.
      std::vector<std::size_t> order(xs.size());
      for (std::size_t v = 0; v < order.size(); ++v) order[v] = v;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return xs[i] < xs[j]; });

      std::string data = "# " + scenario + ": figures against " + axis.key +
                         "; per controller block: x, then mean low high of each panel\n";
      for (const auto& c : controllers) {
        data += "# controller " + c + "\n";
        for (const std::size_t v : order) {
          // Runs of (base, controller) at this value, or all of them where the key does not apply.
          std::vector<const RunRow*> group;
          for (std::size_t i = 0; i < list.runs.size(); ++i) {
            const RunSpec& r = list.runs[i];
            if (r.base != b || r.controller != c) continue;
            if (!r.grid[a] || *r.grid[a] == axis.values[v]) group.push_back(&rows[i]);
          }
          const GroupStats g = group_stats(group, columns);
          data += num(xs[v]);
          for (std::size_t m = 0; m < panels.size(); ++m) {
            data += ' ';
            data += figure_cells(g, panels[m].column, column_of[m]);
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
         << "set terminal pngcairo noenhanced size 1500," << (panels.size() <= 6 ? 900 : 1300)
         << " font \"DejaVu Sans,10\"\n"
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
      gp << "set multiplot layout " << (panels.size() <= 6 ? "2,3" : "3,3") << " title "
         << gp_quote(scenario + ": mean and 95% interval against " + axis.key) << "\n";
      for (std::size_t m = 0; m < panels.size(); ++m) {
        gp << "set title " << gp_quote(panels[m].title) << "\n";
        if (panels[m].column == "success_rate") gp << "set yrange [-0.05:1.05]\n";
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
