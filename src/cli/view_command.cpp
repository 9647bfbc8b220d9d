// `starling view RUN_DIR [--out FILE.html] [--every N]`: one self-contained HTML
// file that replays a recorded run in 3-D in the browser (docs/RENDERING.md).

#include <iostream>

#include "cli/commands.hpp"
#include "starling/common/errors.hpp"

#ifdef STARLING_HAVE_RENDER
#include "starling/record/atomic_file.hpp"
#include "starling/render/web_page.hpp"
#include "starling/render/web_replay.hpp"
#endif

namespace starling::cli {

namespace {

struct ViewArgs {
  std::string run_dir;
  std::string out;
  int every = 0;
  bool quiet = false;
} g_view;

int view_command() {
#ifdef STARLING_HAVE_RENDER
  const std::filesystem::path run_dir = g_view.run_dir;
  const std::filesystem::path out = g_view.out.empty() ? run_dir / "view.html" : std::filesystem::path(g_view.out);
  render::WebReplayOptions options;
  options.every = g_view.every;
  const render::WebReplayData data = render::encode_web_replay(run_dir, options);
  const std::string page =
      render::assemble_web_page(render::default_web_dir(), render::default_three_dir(), data.json.dump());
  try {
    write_file_atomically(out, page);
  } catch (const std::exception& e) {
    throw InputError(std::string(e.what()));
  }
  if (!g_view.quiet)
    std::cerr << "view: " << out.string() << " (" << page.size() / 1024 << " KiB, " << data.samples << " of "
              << data.recorded << " samples, every " << data.every << ")\n";
  return kExitOk;
#else
  throw InputError("this starling was built without the renderer (STARLING_BUILD_RENDER=OFF)");
#endif
}

}  // namespace

void add_view_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("view", "Write an interactive 3-D replay of a run directory as one HTML file");
  cmd->add_option("run_dir", g_view.run_dir, "Directory written by `starling run`")->required();
  cmd->add_option("--out,-o", g_view.out, "HTML file to write (default: RUN_DIR/view.html)");
  cmd->add_option("--every", g_view.every,
                  "Keep every N-th recorded sample (default: automatic, about 1e6 UAV-samples at most)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet,-q", g_view.quiet, "No summary line");
  cmd->callback([] { set_exit_code(view_command()); });
}

}  // namespace starling::cli
