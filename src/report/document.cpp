#include "starling/report/document.hpp"

#include <sstream>
#include <stdexcept>

#include "starling/common/file_text.hpp"

namespace starling::report {

void Document::heading(int level, std::string text) {
  Block b;
  b.kind = Block::Kind::heading;
  b.level = level;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::paragraph;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::bullets(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::bullets;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

void Document::table(Table t) {
  Block b;
  b.kind = Block::Kind::table;
  b.table = std::move(t);
  blocks_.push_back(std::move(b));
}

void Document::figure(std::string image, std::string caption) {
  Block b;
  b.kind = Block::Kind::figure;
  b.image = std::move(image);
  b.text = std::move(caption);
  blocks_.push_back(std::move(b));
}

namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

/// Escapes text and turns `code` spans and **bold** spans into elements.
std::string html_inline(const std::string& s) {
  std::string out, run;
  bool in_code = false, in_bold = false;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char c = s[k];
    if (c == '`') {
      out += html_escape(run);
      run.clear();
      out += in_code ? "</code>" : "<code>";
      in_code = !in_code;
    } else if (!in_code && c == '*' && k + 1 < s.size() && s[k + 1] == '*') {
      out += html_escape(run);
      run.clear();
      out += in_bold ? "</strong>" : "<strong>";
      in_bold = !in_bold;
      ++k;
    } else {
      run += c;
    }
  }
  out += html_escape(run);
  if (in_code) out += "</code>";
  if (in_bold) out += "</strong>";
  return out;
}

std::string read_bytes(const std::filesystem::path& p) {
  if (auto bytes = read_file_text(p)) return std::move(*bytes);
  throw std::runtime_error(p.string() + ": cannot read the figure to embed it");
}

constexpr const char* kStyle =
    "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:1250px;margin:2em auto;padding:0 1em;"
    "color:#222;line-height:1.45}"
    "table{border-collapse:collapse;margin:1em 0;font-size:0.92em}"
    "th,td{border:1px solid #ccc;padding:0.25em 0.6em}th{background:#f0f0f0}td.r{text-align:right}"
    "code{background:#f4f4f4;padding:0 0.2em}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
    "figcaption{color:#555;font-size:0.92em}";

}  // namespace

std::string to_markdown(const Document& doc) {
  std::ostringstream s;
  bool first = true;
  for (const Block& b : doc.blocks()) {
    if (!first) s << "\n";
    first = false;
    switch (b.kind) {
      case Block::Kind::heading:
        s << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n";
        break;
      case Block::Kind::paragraph:
        s << b.text << "\n";
        break;
      case Block::Kind::bullets:
        for (const auto& item : b.items) s << "- " << item << "\n";
        break;
      case Block::Kind::table: {
        const Table& t = b.table;
        s << "|";
        for (const auto& h : t.header) s << " " << md_cell(h) << " |";
        s << "\n|";
        for (std::size_t k = 0; k < t.header.size(); ++k)
          s << (k < t.right_aligned.size() && t.right_aligned[k] ? "---:|" : "---|");
        s << "\n";
        for (const auto& row : t.rows) {
          s << "|";
          for (const auto& c : row) s << " " << md_cell(c) << " |";
          s << "\n";
        }
        break;
      }
      case Block::Kind::figure:
        s << "![" << b.text << "](" << b.image << ")\n\n*" << b.text << "*\n";
        break;
    }
  }
  return s.str();
}

std::string to_html(const Document& doc, const std::filesystem::path& base_dir) {
  std::ostringstream s;
  std::string title = "report";
  for (const Block& b : doc.blocks())
    if (b.kind == Block::Kind::heading) {
      title = b.text;
      break;
    }
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
    << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  for (const Block& b : doc.blocks()) {
    switch (b.kind) {
      case Block::Kind::heading:
        s << "<h" << b.level << ">" << html_inline(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::paragraph:
        s << "<p>" << html_inline(b.text) << "</p>\n";
        break;
      case Block::Kind::bullets:
        s << "<ul>\n";
        for (const auto& item : b.items) s << "<li>" << html_inline(item) << "</li>\n";
        s << "</ul>\n";
        break;
      case Block::Kind::table: {
        const Table& t = b.table;
        s << "<table>\n<tr>";
        for (const auto& h : t.header) s << "<th>" << html_inline(h) << "</th>";
        s << "</tr>\n";
        for (const auto& row : t.rows) {
          s << "<tr>";
          for (std::size_t k = 0; k < row.size(); ++k)
            s << (k < t.right_aligned.size() && t.right_aligned[k] ? "<td class=\"r\">" : "<td>") << html_inline(row[k])
              << "</td>";
          s << "</tr>\n";
        }
        s << "</table>\n";
        break;
      }
      case Block::Kind::figure:
        s << "<figure><img alt=\"" << html_escape(b.text) << "\" src=\"data:image/png;base64,"
          << base64(read_bytes(base_dir / b.image)) << "\">\n<figcaption>" << html_inline(b.text)
          << "</figcaption></figure>\n";
        break;
    }
  }
  s << "</body>\n</html>\n";
  return s.str();
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 2 < bytes.size(); k += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8) |
                       static_cast<unsigned char>(bytes[k + 2]);
    out += kAlphabet[v >> 18], out += kAlphabet[(v >> 12) & 63], out += kAlphabet[(v >> 6) & 63],
        out += kAlphabet[v & 63];
  }
  if (k < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[k]) << 16;
    if (k + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[k + 1]) << 8;
    out += kAlphabet[v >> 18], out += kAlphabet[(v >> 12) & 63];
    out += k + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace starling::report
