#pragma once
// A small report document (headings, paragraphs, lists, tables, figures) and
// its two renderings: Markdown, and a self-contained HTML page with the
// figures embedded as base64 data URIs. Text may hold `code` and **bold** spans.

#include <filesystem>
#include <string>
#include <vector>

namespace starling::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> right_aligned;  ///< per column; missing entries are left-aligned
};

struct Block {
  enum class Kind { heading, paragraph, bullets, table, figure } kind = Kind::paragraph;
  int level = 2;                   ///< heading level 1-4
  std::string text;                ///< heading / paragraph text, figure caption
  std::vector<std::string> items;  ///< bullets
  Table table;
  std::string image;  ///< figure: path relative to the report's directory
};

class Document {
 public:
  void heading(int level, std::string text);
  void paragraph(std::string text);
  void bullets(std::vector<std::string> items);
  void table(Table t);
  void figure(std::string image, std::string caption);
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

std::string to_markdown(const Document& doc);
/// Reads each figure from `base_dir / image`. @throws std::runtime_error if one cannot be read.
std::string to_html(const Document& doc, const std::filesystem::path& base_dir);

/// RFC 4648 base64 of `bytes`.
std::string base64(const std::string& bytes);

}  // namespace starling::report
