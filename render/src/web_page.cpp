#include "starling/render/web_page.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/common/file_text.hpp"

namespace starling::render {

namespace {

std::string read_text(const std::filesystem::path& file, const std::string& hint) {
  if (auto text = read_file_text(file)) return std::move(*text);
  throw InputError(file.string() + ": not found" + hint);
}

/// An inlined script must not end its own <script> element early.
void check_inlinable(const std::filesystem::path& file, const std::string& text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos)
    throw InputError(file.string() + ": contains '</script', cannot be inlined into the page");
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

std::filesystem::path default_web_dir() {
  if (const char* dir = std::getenv("STARLING_ASSET_DIR"); dir && *dir) return std::filesystem::path(dir) / "web";
  return std::filesystem::path(STARLING_ASSET_DIR) / "web";
}

std::filesystem::path default_three_dir() {
  if (const char* dir = std::getenv("STARLING_THREE_DIR"); dir && *dir) return dir;
  return STARLING_THREE_DIR;
}

std::string assemble_web_page(const std::filesystem::path& web_dir, const std::filesystem::path& three_dir,
                              const std::string& data_json) {
  const auto page_file = web_dir / "view.html";
  std::istringstream page(read_text(page_file, " (the page template of `starling view`; set STARLING_ASSET_DIR if assets/ moved)"));
  std::string out, line;
  while (std::getline(page, line)) {
    const std::string t = trimmed(line);
    if (t.rfind("{{include ", 0) == 0 && t.size() > 12 && t.ends_with("}}")) {
      const std::string name = t.substr(10, t.size() - 12);
      const bool three = name.rfind("three/", 0) == 0;
      const auto file = three ? three_dir / name.substr(6) : web_dir / name;
      const std::string text = read_text(
          file, three ? " (three.js from Debian's libjs-three: run scripts/setup, or set STARLING_THREE_DIR)" : "");
      check_inlinable(file, text);
      out += text;
      out += '\n';
    } else if (t == "{{data}}") {
      for (const char c : data_json) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
      out += '\n';
    } else {
      out += line;
      out += '\n';
    }
  }
  return out;
}

}  // namespace starling::render
