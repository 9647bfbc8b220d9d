// Report documents: base64 against RFC 4648 vectors, Markdown table escaping,
// and HTML with figures embedded and text escaped.

#include "starling/report/document.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/test_support.hpp"

namespace starling::report {
namespace {

TEST(Document, Base64MatchesTheRfcVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(Document, MarkdownTablesAlignAndEscape) {
  Document d;
  d.heading(2, "Numbers");
  d.table({{"metric", "value"}, {{"a|b", "1.0"}}, {false, true}});
  EXPECT_EQ(to_markdown(d), "## Numbers\n\n| metric | value |\n|---|---:|\n| a\\|b | 1.0 |\n");
}

TEST(Document, HtmlEmbedsFiguresAndEscapesText) {
  const auto dir = test::scratch_dir();
  std::ofstream(dir / "f.png", std::ios::binary) << "foo";
  Document d;
  d.heading(1, "A <title>");
  d.paragraph("uses `x < y` and **bold** & more");
  d.figure("f.png", "caption");
  const std::string html = to_html(d, dir);
  EXPECT_NE(html.find("<title>A &lt;title&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<p>uses <code>x &lt; y</code> and <strong>bold</strong> &amp; more</p>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("src=\"data:image/png;base64,Zm9v\""), std::string::npos);
  Document missing;
  missing.figure("nope.png", "x");
  EXPECT_THROW(to_html(missing, dir), std::runtime_error);
}

}  // namespace
}  // namespace starling::report
