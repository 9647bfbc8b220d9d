#include "starling/report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/common/file_text.hpp"
#include "starling/record/atomic_file.hpp"

extern char** environ;

namespace starling::report {

namespace {

constexpr const char* kInstallHint = "install it with `sudo apt-get install gnuplot-nox` (or run scripts/setup)";

bool is_executable(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::string gnuplot_executable() {
  if (const char* env = std::getenv("STARLING_GNUPLOT"); env && *env) {
    if (is_executable(env)) return env;
    throw GnuplotError(std::string("STARLING_GNUPLOT=") + env + " is not an executable file; unset it to use gnuplot " +
                       "from PATH, or " + kInstallHint);
  }
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/bin:/bin";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty() && is_executable(std::filesystem::path(dir) / "gnuplot"))
      return (std::filesystem::path(dir) / "gnuplot").string();
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  throw GnuplotError(std::string("gnuplot not found on PATH: the figures are drawn by gnuplot; ") + kInstallHint);
}

int run_gnuplot_script(const std::string& exe, const std::filesystem::path& dir, const std::string& script) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  // The stderr path is absolute: the order of chdir against open is then irrelevant.
  const std::string err_path = (dir / (script + ".stderr")).string();
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::string arg0 = exe, arg1 = script;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

ScratchDir::ScratchDir(const std::filesystem::path& parent, const std::string& name) {
  std::string tmpl = (parent / ("." + name + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data()))
    throw std::runtime_error(tmpl + ": cannot create a scratch directory: " + std::strerror(errno));
  path_ = tmpl;
}

ScratchDir::~ScratchDir() {
  if (keep_) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);  // best effort: a leftover hidden directory is harmless
}

FigureSize FigureSize::parse(const std::string& text) {
  FigureSize s;
  char x = 0, extra = 0;
  std::istringstream in(text);
  const bool ok = static_cast<bool>(in >> s.width >> x >> s.height) && (x == 'x' || x == 'X') && !(in >> extra);
  if (!ok || s.width < 200 || s.width > 8000 || s.height < 200 || s.height > 8000)
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT in pixels, each 200 to 8000 (e.g. 1200x750)");
  return s;
}

int FigureSize::font_points() const {
  return std::clamp(static_cast<int>(std::lround(std::sqrt(double(width) * height) / 70)), 8, 18);
}

void render_figures(const std::vector<FigureScript>& figures, const FigureSize& size, ScratchDir& scratch,
                    const std::filesystem::path& dest_dir) {
  const std::string exe = gnuplot_executable();
  for (const FigureScript& f : figures) {
    const std::string script = f.name + ".gp", png = f.name + ".png";
    std::ostringstream s;
    // pngcairo: antialiased lines, alpha fills and UTF-8 text; DejaVu ships with fonts-dejavu-core.
    s << "set terminal pngcairo size " << size.width << "," << size.height << " noenhanced font \"DejaVu Sans,"
      << size.font_points() << "\" linewidth " << std::max(1.0, size.width / 1200.0) << "\n"
      << "set output " << gp_quote(png) << "\n"
      << "set encoding utf8\n"
      << f.script << "\nunset output\n";
    write_file_atomically(scratch.path() / script, s.str());
    const int status = run_gnuplot_script(exe, scratch.path(), script);
    if (status != 0 || !std::filesystem::exists(scratch.path() / png)) {
      scratch.keep();
      std::string err = read_file_text(scratch.path() / (script + ".stderr")).value_or("");
      if (err.size() > 4000) err = err.substr(0, 4000) + "\n...";
      throw GnuplotError("gnuplot failed on " + (scratch.path() / script).string() +
                         (status < 0 ? std::string(" (could not start ") + exe + ")"
                                     : " (exit status " + std::to_string(status) + ")") +
                         (err.empty() ? std::string() : ":\n" + err) + "\n(scratch files kept in " +
                         scratch.path().string() + ")");
    }
    std::error_code ec;
    std::filesystem::rename(scratch.path() / png, dest_dir / png, ec);
    if (ec)
      throw std::runtime_error((dest_dir / png).string() + ": cannot move the figure into place: " + ec.message());
  }
}

std::string gp_quote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace starling::report
