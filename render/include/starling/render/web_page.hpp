#pragma once
// The self-contained HTML page of `starling view`: the template
// assets/web/view.html with its scripts, styles and three.js inlined and the
// run's data embedded, so the file needs no server and no network.

#include <filesystem>
#include <string>

namespace starling::render {

/// assets/web of the source tree, or $STARLING_ASSET_DIR/web when that is set.
std::filesystem::path default_web_dir();
/// Debian's libjs-three folder (found when CMake configured), or $STARLING_THREE_DIR when that is set.
std::filesystem::path default_three_dir();

/// Fills web_dir/view.html: a line holding only `{{include NAME}}` becomes the
/// text of web_dir/NAME, or of three_dir/REST for NAME = `three/REST`; `{{data}}`
/// becomes data_json with `<` escaped (it sits inside a <script> element).
/// Throws InputError naming a missing file (for three.js: how to install it).
std::string assemble_web_page(const std::filesystem::path& web_dir, const std::filesystem::path& three_dir,
                              const std::string& data_json);

}  // namespace starling::render
