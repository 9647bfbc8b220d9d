#include "overlay.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "starling/render/palette.hpp"

namespace starling::render {

namespace {

constexpr Colour kPanel{0.08f, 0.09f, 0.12f};
constexpr Colour kText{1.0f, 1.0f, 1.0f};
constexpr float kPanelAlpha = 0.62f;

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

void draw_overlay(Image& image, const SceneSnapshot& s, const TextPainter& text, double grid_m) {
  const int pad = std::max(4, text.line_height() / 2);
  const int lh = text.line_height();

  // Status panel, top left.
  const std::vector<std::string> lines = {
      "t = " + format("%.2f", s.t) + " s",
      "scenario: " + s.scenario,
      "controller: " + s.controller,
      "order " + format("%.3f", s.order) + "   safety " + format("%.3f", s.safety),
      "grid " + format("%g", grid_m) + " m, bold " + format("%g", 10.0 * grid_m) + " m",
  };
  int w = 0;
  for (const auto& l : lines) w = std::max(w, text.width(l));
  const int h = static_cast<int>(lines.size()) * lh;
  fill_rect(image, pad, pad, w + 2 * pad, h + pad, kPanel, kPanelAlpha);
  for (std::size_t i = 0; i < lines.size(); ++i)
    text.draw(image, 2 * pad, pad + pad / 2 + text.ascent() + static_cast<int>(i) * lh, lines[i], kText);

  // Legend, bottom left: a swatch per colour.
  struct Entry {
    Colour c;
    const char* label;
  };
  std::vector<Entry> legend = {{mode_colour(Mode::collective), "collective"},
                               {mode_colour(Mode::evasion), "evasion"},
                               {mode_colour(Mode::following), "following"},
                               {kLeader, "leader"},
                               {kThreat, "moving obstacle"}};
  if (s.watched_uav >= 0 && !s.rays.empty()) legend.push_back({kRayHit, "ray hit"});
  // Entries that would not fit the image's width are left out.
  const int swatch = std::max(6, lh / 2);
  const int gap = lh;
  int lw = pad;
  std::size_t shown = 0;
  for (const Entry& e : legend) {
    const int entry = swatch + pad / 2 + text.width(e.label);
    if (3 * pad + lw + entry > image.width) break;
    lw += entry + gap;
    ++shown;
  }
  if (shown == 0) return;
  lw += pad - gap;
  const int y0 = image.height - pad - lh - pad / 2;
  fill_rect(image, pad, y0, lw, lh + pad / 2, kPanel, kPanelAlpha);
  int x = 2 * pad;
  const int baseline = y0 + pad / 4 + text.ascent();
  for (std::size_t i = 0; i < shown; ++i) {
    const Entry& e = legend[i];
    fill_rect(image, x, baseline - swatch, swatch, swatch, e.c, 1.0f);
    x += swatch + pad / 2;
    text.draw(image, x, baseline, e.label, kText);
    x += text.width(e.label) + gap;
  }
}

}  // namespace starling::render
