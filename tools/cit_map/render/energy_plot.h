// SPDX-License-Identifier: GPL-3.0-or-later
//
// energy_plot.h: the picture of an optimization run that cit_map writes as energy.png (not part
// of the library): the energy per accepted step on a logarithmic scale above 4 (the energy of
// an isometry, so that the last digits of a converging run stay visible), the accepted step
// size on a logarithmic scale below it, the steps in second-order mode in blue and those in
// first-order mode in orange, and a dashed line at every switch between the two modes.

#ifndef CIT_EXAMPLES_ENERGY_PLOT_H
#define CIT_EXAMPLES_ENERGY_PLOT_H

#include "picture_annotations.h"
#include "render_png.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cit_render {

/// One row of energy.csv.
struct Energy_row
{
  int step = 0;
  double energy = 0.;
  double step_size = 0.; ///< 0 for the initial state
  bool first_order = false;
};

namespace detail {

struct Plot_frame
{
  int left, top, right, bottom; // pixels of the plotting area
  double x0, x1, y0, y1;        // data range (y already transformed)
  double x(double v) const { return left + (v - x0) / (x1 - x0) * (right - left); }
  double y(double v) const { return bottom - (v - y0) / (y1 - y0) * (bottom - top); }
};

inline void frame_box(Picture& p, const Plot_frame& f) {
  const Colour grey{{120, 120, 120}};
  draw_line(p, f.left, f.top, f.right, f.top, 1, grey);
  draw_line(p, f.left, f.bottom, f.right, f.bottom, 1, grey);
  draw_line(p, f.left, f.top, f.left, f.bottom, 1, grey);
  draw_line(p, f.right, f.top, f.right, f.bottom, 1, grey);
}

// decades of a log10 range [lo, hi], at most about 8 of them
inline std::vector<int> decades(double lo, double hi) {
  std::vector<int> d;
  const int a = static_cast<int>(std::ceil(lo - 1e-9)), b = static_cast<int>(std::floor(hi + 1e-9));
  const int stride = (std::max)(1, (b - a + 7) / 8);
  for(int k = a; k <= b; k += stride)
    d.push_back(k);
  return d;
}

} // namespace detail

/// Draws the plot of `rows` (in step order, row 0 the initial state) into a `width` x `height`
/// picture. Returns false if there is nothing to plot (no row with a finite energy).
inline bool plot_energy(const std::vector<Energy_row>& rows, int width, int height, Picture& p) {
  std::vector<const Energy_row*> good;
  for(const Energy_row& r : rows)
    if(std::isfinite(r.energy))
      good.push_back(&r);
  if(good.empty() || width < 200 || height < 200)
    return false;
  p.width = width;
  p.height = height;
  p.rgb.assign(std::size_t(width) * std::size_t(height) * 3, 255);
  const Colour black{{20, 20, 20}}, blue{{40, 90, 200}}, orange{{230, 120, 30}},
      light{{225, 225, 225}}, grey{{150, 150, 150}};
  const int s = 2; // text scale
  // the energy above 4, floored where a rounding error would put it at or below 4
  auto excess = [](double e) { return std::log10((std::max)(e - 4., 1e-12)); };
  double e_lo = HUGE_VAL, e_hi = -HUGE_VAL, s_lo = HUGE_VAL, s_hi = -HUGE_VAL;
  for(const Energy_row* r : good) {
    e_lo = (std::min)(e_lo, excess(r->energy));
    e_hi = (std::max)(e_hi, excess(r->energy));
    if(r->step_size > 0.) {
      s_lo = (std::min)(s_lo, std::log10(r->step_size));
      s_hi = (std::max)(s_hi, std::log10(r->step_size));
    }
  }
  e_lo = std::floor(e_lo);
  e_hi = (std::max)(e_lo + 1., std::ceil(e_hi));
  const bool has_steps = s_lo <= s_hi;
  if(has_steps) {
    s_lo = std::floor(s_lo);
    s_hi = (std::max)(s_lo + 1., std::ceil(s_hi));
  }
  const double x1 = (std::max)(1., double(good.back()->step));
  const int left = 14 * 6 * s / 2 + 40, right = width - 30;
  const int gap = 60, top = 70, bottom = height - 50;
  const int split = top + (bottom - top - gap) * 2 / 3;
  detail::Plot_frame fe{left, top, right, split, 0., x1, e_lo, e_hi};
  detail::Plot_frame fs{left, split + gap, right, bottom, 0., x1, s_lo, s_hi};
  // grid lines and labels
  // energy ticks at 4 + m 10^k, m = 1 (and 2, 5 over at most three decades)
  const bool fine = e_hi - e_lo <= 3.;
  for(int k : detail::decades(e_lo, e_hi + 1.))
    for(double m : {1., 2., 5.}) {
      const double v = k + std::log10(m);
      if((m != 1. && !fine) || v < e_lo - 1e-9 || v > e_hi + 1e-9)
        continue;
      const double y = fe.y(v);
      draw_line(p, left, y, right, y, 1, light);
      const std::string label = short_number(4. + std::pow(10., v), 4);
      draw_text(p, left - 8 - text_width(label, s), int(y) - text_height(s) / 2, label, s, black);
    }
  if(has_steps)
    for(int k : detail::decades(s_lo, s_hi)) {
      const double y = fs.y(k);
      draw_line(p, left, y, right, y, 1, light);
      const std::string label = "1e" + std::to_string(k);
      draw_text(p, left - 8 - text_width(label, s), int(y) - text_height(s) / 2, label, s, black);
    }
  // mode switches
  for(std::size_t i = 1; i < good.size(); ++i)
    if(good[i]->step > 0 && good[i - 1]->step > 0 &&
       good[i]->first_order != good[i - 1]->first_order) {
      const double x = fe.x(good[i]->step - 0.5);
      draw_line(p, x, top, x, split, 1, grey, 6.);
      draw_line(p, x, fs.top, x, bottom, 1, grey, 6.);
    }
  detail::frame_box(p, fe);
  if(has_steps)
    detail::frame_box(p, fs);
  // the curves, coloured by the mode of the step that ends a segment
  for(std::size_t i = 1; i < good.size(); ++i) {
    const Colour& c = good[i]->first_order ? orange : blue;
    draw_line(p, fe.x(good[i - 1]->step), fe.y(excess(good[i - 1]->energy)), fe.x(good[i]->step),
              fe.y(excess(good[i]->energy)), 3, c);
  }
  if(good.size() == 1)
    draw_line(p, fe.x(0) - 3, fe.y(excess(good[0]->energy)), fe.x(0) + 3,
              fe.y(excess(good[0]->energy)), 5, blue);
  if(has_steps)
    for(const Energy_row* r : good)
      if(r->step > 0 && r->step_size > 0.) {
        const double x = fs.x(r->step), y = fs.y(std::log10(r->step_size));
        draw_line(p, x - 2, y, x + 2, y, 5, r->first_order ? orange : blue);
      }
  // x ticks
  const int stride = (std::max)(1, static_cast<int>(std::ceil(x1 / 10.)));
  for(int k = 0; k <= int(x1); k += stride) {
    const std::string label = std::to_string(k);
    draw_text(p, int(fs.x(k)) - text_width(label, s) / 2, bottom + 8, label, s, black);
    draw_line(p, fs.x(k), bottom, fs.x(k), bottom + 4, 1, black);
  }
  // titles
  const Energy_row& last = *good.back();
  draw_text(p, left, 12,
            "energy (log scale above 4): " + short_number(good.front()->energy, 6) + " -> " +
                short_number(last.energy, 6) + " in " + std::to_string(last.step) + " steps",
            s, black);
  draw_text(p, left, split + gap - text_height(s) - 8, "step size", s, black);
  const std::string legend_a = "second order", legend_b = "first order", legend_c = "mode switch";
  const int legend_y = 12 + text_height(s) + 10;
  int x = left;
  draw_line(p, x, legend_y + text_height(s) / 2, x + 24, legend_y + text_height(s) / 2, 3, blue);
  draw_text(p, x + 30, legend_y, legend_a, s, black);
  x += 30 + text_width(legend_a, s) + 10;
  draw_line(p, x, legend_y + text_height(s) / 2, x + 24, legend_y + text_height(s) / 2, 3, orange);
  draw_text(p, x + 30, legend_y, legend_b, s, black);
  x += 30 + text_width(legend_b, s) + 10;
  draw_line(p, x + 12, legend_y - 4, x + 12, legend_y + text_height(s) + 4, 1, grey, 4.);
  draw_text(p, x + 30, legend_y, legend_c, s, black);
  draw_text(p, (left + right) / 2 - text_width("step", s) / 2, height - text_height(s) - 4, "step",
            s, black);
  return true;
}

} // namespace cit_render

#endif // CIT_EXAMPLES_ENERGY_PLOT_H
