#include "starling/report/plot_run.hpp"

#include "starling/report/figure_data.hpp"
#include "starling/report/figures.hpp"

namespace starling::report {

std::vector<std::filesystem::path> plot_run(const RunData& run, const std::filesystem::path& out_dir,
                                            const FigureSize& size) {
  gnuplot_executable();  // fail before any work if it is missing
  std::filesystem::create_directories(out_dir);
  ScratchDir scratch(out_dir, "plot");
  const Extent extent = flight_extent({&run});
  const PlotRun pr{&run, "run"};
  const SeriesRanges ranges = write_figure_data(run, extent, scratch.path(), pr.tag);
  std::vector<FigureScript> scripts;
  std::vector<std::filesystem::path> written;
  for (const FigureInfo& f : figure_list()) {
    scripts.push_back({std::string(f.name), run_figure_script(f.id, pr, extent, ranges)});
    written.push_back(out_dir / (std::string(f.name) + ".png"));
  }
  render_figures(scripts, size, scratch, out_dir);
  return written;
}

}  // namespace starling::report
