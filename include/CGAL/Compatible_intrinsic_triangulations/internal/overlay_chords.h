// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CHORDS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CHORDS_H

// Step 2 of the overlay (paper Sec. 5.2): the chords along which the input edges of one side cut
// an intrinsic face, their ends paired along each input edge's parameter (events on the border
// of the face, or corners of the face lying on the input edge). Member functions of
// Overlay_builder (internal/overlay_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Overlay_builder<Layout>::find_chords(int P, std::string& message) {
  collect_chord_ends(P);
  if(m_items.empty())
    return true;
  // per input edge: with one entering and one leaving event (the usual case, also when the
  // two crossings are within rounding of each other near a corner) they pair whatever their
  // parameters; a single event pairs with a corner on the edge; otherwise the parameter
  // order along the edge decides
  for(std::size_t g0 = 0; g0 < m_items.size();) {
    std::size_t g1 = g0;
    int n_plus = 0, n_minus = 0;
    while(g1 < m_items.size() && m_items[g1].E == m_items[g0].E) {
      n_plus += m_items[g1].dir == +1;
      n_minus += m_items[g1].dir == -1;
      ++g1;
    }
    const int E = m_items[g0].E;
    if(n_plus == 1 && n_minus == 1) {
      const Item *in = nullptr, *out = nullptr;
      for(std::size_t k = g0; k < g1; ++k) {
        if(m_items[k].dir == +1)
          in = &m_items[k];
        else if(m_items[k].dir == -1)
          out = &m_items[k];
      }
      m_chords.push_back(Chord{P, E, in->b, out->b, in->t, out->t});
    } else if(n_plus + n_minus == 1) {
      if(!pair_single_event(P, g0, g1))
        return inconsistent_chords(message);
    } else if(!pair_by_parameter(P, g0, g1))
      return inconsistent_chords(message);
    g0 = g1;
  }
  return true;
}

template <class Layout>
void Overlay_builder<Layout>::collect_chord_ends(int P) {
  const int m = int(m_border.size());
  m_items.clear();
  for(int b = 0; b < m; ++b)
    if(m_border[b].corner < 0 && m_border[b].side == P)
      m_items.push_back(Item{m_border[b].E, m_border[b].t, b, m_border[b].dir});
  if(m_items.empty())
    return;
  // corners lying on one of the input edges seen
  const std::size_t n_events = m_items.size();
  m_edges_seen.clear();
  for(std::size_t k = 0; k < n_events; ++k)
    m_edges_seen.push_back(m_items[k].E);
  std::sort(m_edges_seen.begin(), m_edges_seen.end());
  m_edges_seen.erase(std::unique(m_edges_seen.begin(), m_edges_seen.end()), m_edges_seen.end());
  for(int b = 0; b < m; ++b) {
    if(m_border[b].corner < 0)
      continue;
    const Surface_point& loc = m_out->location[m_border[b].vertex][P];
    for(int E : m_edges_seen)
      if(std::optional<double> t = parameter_near_input_edge(input(P), loc, E))
        m_items.push_back(Item{E, *t, b, 0});
  }
  std::sort(m_items.begin(), m_items.end(),
            [](const Item& x, const Item& y) { return x.E != y.E ? x.E < y.E : x.t < y.t; });
}

template <class Layout>
bool Overlay_builder<Layout>::inconsistent_chords(std::string& message) {
  return fail(message, "an input edge enters an intrinsic face without leaving it "
                       "(inconsistent crossings)");
}

template <class Layout>
bool Overlay_builder<Layout>::pair_single_event(int P, std::size_t g0, std::size_t g1) {
  const int E = m_items[g0].E;
  const Item* x = nullptr;
  for(std::size_t k = g0; k < g1; ++k)
    if(m_items[k].dir != 0)
      x = &m_items[k];
  // the corner next to the event in the direction the edge goes into the face, or the
  // nearest corner if rounding put all corners on the other side. A straight input edge
  // through a corner cannot cross a side at that corner anywhere but at the corner itself,
  // so the corner opposite the event's side comes first: an event within rounding of a
  // corner of its own side (a vertex within rounding of the input edge, whose trace
  // crosses the edge at once) would otherwise pair with that corner, a chord of no length
  // that puts the region next to it in the wrong input face.
  const int x_side = m_border[x->b].f_side;
  const auto opposite = [&](const Item& c) {
    const int k = m_border[c.b].corner;
    return k != x_side && k != (x_side + 1) % 3;
  };
  const Item* best = nullptr;
  double best_gap = 0;
  bool best_ahead = false, best_opposite = false;
  for(std::size_t k = g0; k < g1; ++k) {
    const Item& c = m_items[k];
    if(c.dir != 0)
      continue;
    const double gap = (c.t - x->t) * x->dir;
    const bool ahead = gap > 0, opp = opposite(c);
    const bool better =
        !best || (opp && !best_opposite) ||
        (opp == best_opposite &&
         ((ahead && !best_ahead) || (ahead == best_ahead && std::abs(gap) < best_gap)));
    if(better) {
      best = &c;
      best_gap = std::abs(gap);
      best_ahead = ahead;
      best_opposite = opp;
    }
  }
  if(!best)
    return false;
  if(x->dir == +1)
    m_chords.push_back(Chord{P, E, x->b, best->b, x->t, best->t});
  else
    m_chords.push_back(Chord{P, E, best->b, x->b, best->t, x->t});
  return true;
}

template <class Layout>
bool Overlay_builder<Layout>::pair_by_parameter(int P, std::size_t g0, std::size_t g1) {
  const int E = m_items[g0].E;
  for(std::size_t k = g0; k < g1; ++k) {
    const Item& it = m_items[k];
    if(it.dir == +1) {
      if(k + 1 >= g1 || m_items[k + 1].dir == +1)
        return false;
      const Item& o = m_items[k + 1];
      m_chords.push_back(Chord{P, E, it.b, o.b, it.t, o.t});
    } else if(it.dir == -1) {
      if(k == g0 || m_items[k - 1].dir == -1)
        return false;
      const Item& o = m_items[k - 1];
      if(o.dir == 0)
        m_chords.push_back(Chord{P, E, o.b, it.b, o.t, it.t});
    }
  }
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CHORDS_H
