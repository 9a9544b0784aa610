// SPDX-License-Identifier: GPL-3.0-or-later
//
// picture_annotations.h: what the example pictures write on top of a rendering (not part of the
// library): text in a 5 x 7 pixel font (scaled), rectangles, lines, a sequential colour map and
// a colour bar with its scale. Works on cit_render::Picture (render_png.h).

#ifndef CIT_EXAMPLES_PICTURE_ANNOTATIONS_H
#define CIT_EXAMPLES_PICTURE_ANNOTATIONS_H

#include "map_distortion.h"
#include "render_png.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace cit_render {

namespace detail {

// 5 x 7 glyphs, one row per byte, bit 4 the leftmost pixel; lower case is drawn as upper case,
// unknown characters as a box
inline const std::array<std::uint8_t, 7>& glyph(char c) {
  struct Entry
  {
    char c;
    std::array<std::uint8_t, 7> rows;
  };
  static const Entry table[] = {
      {' ', {{0, 0, 0, 0, 0, 0, 0}}},
      {'0', {{0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}}},
      {'1', {{0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}}},
      {'2', {{0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}}},
      {'3', {{0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110}}},
      {'4', {{0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}}},
      {'5', {{0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}}},
      {'6', {{0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}}},
      {'7', {{0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}}},
      {'8', {{0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}}},
      {'9', {{0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}}},
      {'A', {{0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}}},
      {'B', {{0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110}}},
      {'C', {{0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110}}},
      {'D', {{0b11100, 0b10010, 0b10001, 0b10001, 0b10001, 0b10010, 0b11100}}},
      {'E', {{0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111}}},
      {'F', {{0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000}}},
      {'G', {{0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111}}},
      {'H', {{0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}}},
      {'I', {{0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}}},
      {'J', {{0b00111, 0b00010, 0b00010, 0b00010, 0b00010, 0b10010, 0b01100}}},
      {'K', {{0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001}}},
      {'L', {{0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111}}},
      {'M', {{0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001}}},
      {'N', {{0b10001, 0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001}}},
      {'O', {{0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}}},
      {'P', {{0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000}}},
      {'Q', {{0b01110, 0b10001, 0b10001, 0b10001, 0b10101, 0b10010, 0b01101}}},
      {'R', {{0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001}}},
      {'S', {{0b01111, 0b10000, 0b10000, 0b01110, 0b00001, 0b00001, 0b11110}}},
      {'T', {{0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100}}},
      {'U', {{0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}}},
      {'V', {{0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100}}},
      {'W', {{0b10001, 0b10001, 0b10001, 0b10101, 0b10101, 0b10101, 0b01010}}},
      {'X', {{0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001}}},
      {'Y', {{0b10001, 0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100}}},
      {'Z', {{0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111}}},
      {'.', {{0, 0, 0, 0, 0, 0b01100, 0b01100}}},
      {',', {{0, 0, 0, 0, 0b01100, 0b00100, 0b01000}}},
      {'-', {{0, 0, 0, 0b11111, 0, 0, 0}}},
      {'+', {{0, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0}}},
      {'=', {{0, 0, 0b11111, 0, 0b11111, 0, 0}}},
      {':', {{0, 0b01100, 0b01100, 0, 0b01100, 0b01100, 0}}},
      {'/', {{0, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0}}},
      {'(', {{0b00010, 0b00100, 0b01000, 0b01000, 0b01000, 0b00100, 0b00010}}},
      {')', {{0b01000, 0b00100, 0b00010, 0b00010, 0b00010, 0b00100, 0b01000}}},
      {'%', {{0b11000, 0b11001, 0b00010, 0b00100, 0b01000, 0b10011, 0b00011}}},
      {'_', {{0, 0, 0, 0, 0, 0, 0b11111}}},
      {'<', {{0b00010, 0b00100, 0b01000, 0b10000, 0b01000, 0b00100, 0b00010}}},
      {'>', {{0b01000, 0b00100, 0b00010, 0b00001, 0b00010, 0b00100, 0b01000}}},
      {'^', {{0b00100, 0b01010, 0b10001, 0, 0, 0, 0}}},
      {'#', {{0b01010, 0b01010, 0b11111, 0b01010, 0b11111, 0b01010, 0b01010}}},
  };
  static const std::array<std::uint8_t, 7> box = {
      {0b11111, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b11111}};
  if(c >= 'a' && c <= 'z')
    c = char(c - 'a' + 'A');
  for(const Entry& e : table)
    if(e.c == c)
      return e.rows;
  return box;
}

inline void put_pixel(Picture& p, int x, int y, const Colour& c) {
  if(x < 0 || y < 0 || x >= p.width || y >= p.height)
    return;
  const std::size_t i =
      3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(p.width) + std::size_t(x));
  p.rgb[i] = c[0];
  p.rgb[i + 1] = c[1];
  p.rgb[i + 2] = c[2];
}

} // namespace detail

/// the height in pixels of a line of text at `scale`
inline int text_height(int scale) { return 8 * scale; }
/// the width in pixels of the longest line of `text` drawn at `scale` (each glyph 6 x 8 cells
/// of `scale` pixels)
inline int text_width(const std::string& text, int scale) {
  std::size_t longest = 0, current = 0;
  for(char c : text) {
    current = c == '\n' ? 0 : current + 1;
    longest = (std::max)(longest, current);
  }
  return static_cast<int>(longest) * 6 * scale;
}
/// the number of lines of `text`
inline int text_lines(const std::string& text) {
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// `p` widened by `extra` columns of `colour` on its right
inline Picture widened(const Picture& p, int extra, const Colour& colour) {
  Picture q;
  q.width = p.width + extra;
  q.height = p.height;
  q.rgb.resize(static_cast<std::size_t>(q.width) * static_cast<std::size_t>(q.height) * 3);
  for(int y = 0; y < q.height; ++y)
    for(int x = 0; x < q.width; ++x)
      for(int k = 0; k < 3; ++k)
        q.rgb[3 * (static_cast<std::size_t>(y) * std::size_t(q.width) + std::size_t(x)) +
              std::size_t(k)] =
            x < p.width
                ? p.rgb[3 * (static_cast<std::size_t>(y) * std::size_t(p.width) + std::size_t(x)) +
                        std::size_t(k)]
                : colour[std::size_t(k)];
  return q;
}

/// draws `text` with its top-left corner at (x, y); '\n' starts a new line
inline void
draw_text(Picture& p, int x, int y, const std::string& text, int scale, const Colour& colour) {
  int column = 0;
  for(std::size_t k = 0; k < text.size(); ++k, ++column) {
    if(text[k] == '\n') {
      y += text_height(scale) + scale;
      column = -1;
      continue;
    }
    const auto& rows = detail::glyph(text[k]);
    const int x0 = x + column * 6 * scale;
    for(int r = 0; r < 7; ++r)
      for(int c = 0; c < 5; ++c)
        if(rows[std::size_t(r)] & (1u << (4 - c)))
          for(int dy = 0; dy < scale; ++dy)
            for(int dx = 0; dx < scale; ++dx)
              detail::put_pixel(p, x0 + c * scale + dx, y + r * scale + dy, colour);
  }
}

/// fills the rectangle [x0, x1) x [y0, y1)
inline void fill_rectangle(Picture& p, int x0, int y0, int x1, int y1, const Colour& colour) {
  for(int y = (std::max)(0, y0); y < (std::min)(p.height, y1); ++y)
    for(int x = (std::max)(0, x0); x < (std::min)(p.width, x1); ++x)
      detail::put_pixel(p, x, y, colour);
}

/// draws a segment `width` pixels wide (a dashed one if `dash` > 0: dashes and gaps of `dash`
/// pixels)
inline void draw_line(Picture& p,
                      double x0,
                      double y0,
                      double x1,
                      double y1,
                      double width,
                      const Colour& colour,
                      double dash = 0.) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = (std::max)(1, static_cast<int>(std::ceil(2. * length)));
  const int half = (std::max)(0, static_cast<int>(std::floor(0.5 * (width - 1.))));
  for(int i = 0; i <= steps; ++i) {
    const double t = double(i) / steps;
    if(dash > 0. && static_cast<long long>(std::floor(t * length / dash)) % 2 == 1)
      continue;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for(int dy = -half; dy <= half; ++dy)
      for(int dx = -half; dx <= half; ++dx)
        detail::put_pixel(p, x + dx, y + dy, colour);
  }
}

/// draws a vertical colour bar of `heat_colour()` over the logarithmic `scale`, in a white box
/// with its top-right corner at (right, top): a title line, then the bar with ticks at about five
/// values of the scale, labelled
inline void draw_colour_bar(Picture& p,
                            int right,
                            int top,
                            int bar_height,
                            const Log_scale& scale,
                            const std::string& title,
                            int text_scale = 2) {
  const int bar_width = 10 * text_scale;
  const int pad = 4 * text_scale;
  // tick values: the ends and three logarithmically spaced values between, rounded
  std::vector<double> ticks;
  for(int i = 0; i <= 4; ++i) {
    const double v = scale.low * std::pow(scale.high / scale.low, i / 4.);
    ticks.push_back(std::stod(short_number(v, 2)));
  }
  ticks.front() = scale.low;
  ticks.back() = scale.high;
  int label_width = 0;
  for(double v : ticks)
    label_width = (std::max)(label_width, text_width(short_number(v), text_scale));
  const int width =
      (std::max)(text_width(title, text_scale), bar_width + pad + label_width) + 2 * pad;
  const int title_height = text_lines(title) * (text_height(text_scale) + text_scale);
  const int height = title_height + bar_height + 2 * pad + text_height(text_scale);
  const int left = right - width;
  const Colour white{{255, 255, 255}}, black{{20, 20, 20}};
  fill_rectangle(p, left, top, right, top + height, white);
  draw_text(p, left + pad, top + pad, title, text_scale, black);
  const int bar_top = top + pad + title_height + text_height(text_scale) / 2;
  for(int y = 0; y < bar_height; ++y) {
    const double t = 1. - (y + 0.5) / bar_height;
    fill_rectangle(p, left + pad, bar_top + y, left + pad + bar_width, bar_top + y + 1,
                   heat_colour(t));
  }
  for(double v : ticks) {
    const int y = bar_top + static_cast<int>(std::lround((1. - scale(v)) * (bar_height - 1)));
    fill_rectangle(p, left + pad + bar_width, y, left + pad + bar_width + pad / 2, y + 1, black);
    draw_text(p, left + 2 * pad + bar_width, y - text_height(text_scale) / 2 + text_scale,
              short_number(v), text_scale, black);
  }
}

} // namespace cit_render

#endif // CIT_EXAMPLES_PICTURE_ANNOTATIONS_H
