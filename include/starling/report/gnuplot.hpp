#pragma once
// Driving Debian's gnuplot (package gnuplot-nox, pngcairo terminal) from C++:
// figures are gnuplot scripts plus data files in a scratch directory; each
// script is run by a separate `gnuplot` process and its PNG is moved into
// place only when gnuplot succeeded, so no half-drawn figure is ever left.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace starling::report {

/// gnuplot is missing or failed. The message says what to do (install
/// gnuplot-nox) or carries gnuplot's own stderr.
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The gnuplot executable: $STARLING_GNUPLOT if set, else `gnuplot` on PATH.
/// @throws GnuplotError naming the package to install when it cannot be found.
std::string gnuplot_executable();

/// The one way gnuplot is started: `exe script` with `dir` as working
/// directory, stdin and stdout on /dev/null, stderr into `dir/<script>.stderr`.
/// Returns the exit status, or -1 if it could not start.
int run_gnuplot_script(const std::string& exe, const std::filesystem::path& dir, const std::string& script);

/// A scratch directory created beside `parent`'s contents (so finished files
/// can be renamed out of it on the same file system), removed on destruction
/// unless keep() was called.
class ScratchDir {
 public:
  /// Creates `parent/.NAME-XXXXXX`. @throws std::runtime_error on failure.
  ScratchDir(const std::filesystem::path& parent, const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
};

/// One figure: `script` draws `<name>.png` into the current directory.
struct FigureScript {
  std::string name;    ///< file stem, e.g. "paths_xy"
  std::string script;  ///< gnuplot commands (terminal and output set by render_figures)
};

/// Pixel size of a figure, and the font size that goes with it.
struct FigureSize {
  int width = 1200;  ///< px
  int height = 750;  ///< px
  /// Parses "WxH" (each 200 to 8000). @throws InputError otherwise.
  static FigureSize parse(const std::string& text);
  /// pt, scaled so labels stay readable at any size.
  int font_points() const;
};

/// Renders every script with the pngcairo terminal at `size`: data files must
/// already be in `scratch`; each PNG ends up as `dest_dir/<name>.png`.
/// @throws GnuplotError with the script name and gnuplot's stderr on failure
///         (the scratch directory is then kept for inspection and named).
void render_figures(const std::vector<FigureScript>& figures, const FigureSize& size, ScratchDir& scratch,
                    const std::filesystem::path& dest_dir);

/// A gnuplot string literal: double quotes, with `\` and `"` escaped.
std::string gp_quote(std::string_view text);

}  // namespace starling::report
