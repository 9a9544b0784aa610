// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_COMPATIBLE_INTRINSIC_TRIANGULATION_3_IMPL_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_COMPATIBLE_INTRINSIC_TRIANGULATION_3_IMPL_H

// The private member functions of Compatible_intrinsic_triangulation_3
// (Compatible_intrinsic_triangulation_3.h): one CIT construction from the vertex images (the
// stages of paper Sec. 4 in order, on both sides at once where they are independent), the reset
// of the core, the build of the cached overlay, and the mapping of a point through the overlay
// polygon that contains it.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

template <class TriangleMesh, class Traits_>
Error_code Compatible_intrinsic_triangulation_3<TriangleMesh, Traits_>::build_from_points(
    const std::array<std::vector<Surface_point>, 2>& images,
    const Initialization_options& options) {
  typedef std::chrono::steady_clock Clock;
  const auto t_start = Clock::now();
  invalidate_overlay();
  if(error_code() != OK) {
    m_message = get_error_message(error_code());
    return error_code();
  }
  m_options = options;
  m_built_from = images;
  reset_core(options);
  internal::Cit_core<typename Signpost::Layout>& c = m_core;
  // the images of each model's vertices inserted into the other, and that other model's
  // Delaunay flips: the two directions touch disjoint data, so that they may run at once
  std::array<Error_code, 2> side_error{{OK, OK}};
  std::array<std::string, 2> side_message;
  std::array<int, 2> insertions{{0, 0}}, flips{{0, 0}}, separated{{0, 0}};
  std::array<double, 2> insert_seconds{{0, 0}}, delaunay_seconds{{0, 0}};
  auto insert_and_flip = [&](int from) {
    auto t0 = Clock::now();
    // m_built_from receives the images moved apart (separate_coinciding_images)
    side_error[from] = c.insert_images(from, m_built_from[from], options.separate_coinciding_images,
                                       side_message[from], insertions[from], separated[from]);
    insert_seconds[from] = c.seconds_since(t0);
    if(side_error[from] != OK)
      return;
    t0 = Clock::now();
    flips[from] = c.delaunay(1 - from);
    delaunay_seconds[from] = c.seconds_since(t0);
  };
  internal::run_beside(
      options.threads > 1, [&] { insert_and_flip(0); }, [&] { insert_and_flip(1); });
  for(int s = 0; s < 2; ++s)
    if(side_error[s] != OK) {
      m_message = side_message[s];
      return side_error[s];
    }
  c.stats.insertions = insertions[0] + insertions[1];
  c.stats.separated_images = separated[0] + separated[1];
  c.stats.delaunay_flips = flips[0] + flips[1];
  c.stats.seconds_insert = insert_seconds[0] + insert_seconds[1];
  c.stats.seconds_delaunay = delaunay_seconds[0] + delaunay_seconds[1];
  if(m_sp[0].number_of_vertices() != m_sp[1].number_of_vertices()) {
    m_message = "the vertex-to-vertex images are not mutual: the two intrinsic meshes have " +
                std::to_string(m_sp[0].number_of_vertices()) + " and " +
                std::to_string(m_sp[1].number_of_vertices()) + " vertices";
    return ERROR_INCONSISTENT_VERTEX_IMAGES;
  }
  c.rebuild_maps();
  for(int v = 0; v < c.T(0).vertices_capacity(); ++v)
    if(c.T(0).vertex_alive(v) && !c.vertex_of[1].count(c.id[0][v])) {
      m_message = "a vertex-to-vertex image is not mutual";
      return ERROR_INCONSISTENT_VERTEX_IMAGES;
    }
  if(options.fix_anchors)
    for(int s = 0; s < 2; ++s)
      for(int v = 0; v < c.n[s]; ++v)
        c.anchor[s][v] = c.is_merged(s, v);

  auto t = Clock::now();
  c.merge_nearby_vertex_pairs();
  c.stats.seconds_merge_nearby = c.seconds_since(t);

  c.flip_to_compatible();
  // an anisotropic map: each model in turn flipped toward the other's Delaunay triangulation
  // (cit_metric_flips.h), until two passes in a row flip nothing
  if(options.flip_toward_other_metric)
    for(int pass = 0, idle = 0; pass < 8 && idle < 2 && c.needs_repair(); ++pass) {
      if(c.flip_toward_other_metric(pass % 2) > 0) {
        c.flip_to_compatible();
        idle = 0;
      } else
        ++idle;
    }
  // the repair stages run while an edge or a face is not compatible (a reversed face with
  // compatible edges is repaired by the merge patterns)
  if(c.needs_repair())
    c.explore_variations();
  if(c.needs_repair()) {
    c.merge_inconsistent_vertex_pairs(false);
    c.flip_to_compatible();
  }
  if(c.needs_repair()) {
    c.merge_inconsistent_vertex_pairs(true);
    c.flip_to_compatible();
  }
  if(c.needs_repair()) {
    c.convexify_concave_patches();
    c.flip_to_compatible();
  }

  const int incompatible = c.count_incompatible_edges();
  if(incompatible > 0) {
    const std::vector<int> sizes = c.remaining_patch_sizes();
    m_message = std::to_string(incompatible) + " incompatible edges remain in " +
                std::to_string(sizes.size()) + " incompatible patches (faces per patch:";
    for(int sz : sizes)
      m_message += " " + std::to_string(sz);
    m_message += ")";
    c.stats.seconds_total = c.seconds_since(t_start);
    return ERROR_INCOMPATIBLE_CONNECTIVITY;
  }
  for(int f = 0; f < m_sp[0].face_capacity(); ++f)
    if(m_sp[0].is_face_alive(f) && !c.is_face_compatible(0, f)) {
      m_message = "all edges are compatible but face " + std::to_string(f) + " is not";
      c.stats.seconds_total = c.seconds_since(t_start);
      return ERROR_ORIENTATION_REVERSED;
    }
  t = Clock::now();
  if(!c.split_merged_vertices()) {
    m_message = "a merged vertex could not be split";
    c.stats.seconds_total = c.seconds_since(t_start);
    return ERROR_SPLIT_FAILED;
  }
  c.stats.seconds_split = c.seconds_since(t);
  t = Clock::now();
  c.flip_to_maximize_min_angle();
  if(m_options.energy_flip_margin >= 0)
    c.flip_to_lower_energy(m_options.energy_flip_margin);
  c.stats.seconds_min_angle = c.seconds_since(t);
  c.normalize_orientations();
  c.valid = true;
  m_message.clear();
  c.stats.seconds_total = c.seconds_since(t_start);
  return OK;
}

template <class TriangleMesh, class Traits_>
void Compatible_intrinsic_triangulation_3<TriangleMesh, Traits_>::reset_core(
    const Initialization_options& options) {
  m_sp = m_fresh;
  repoint();
  internal::Cit_core<typename Signpost::Layout>& c = m_core;
  const std::array<internal::Signpost_core<typename Signpost::Layout>*, 2> p = c.tri.p;
  c = internal::Cit_core<typename Signpost::Layout>();
  c.tri.p = p;
  c.flip_eps = options.flip_min_relative_area;
  c.snap_threshold = options.snap_threshold;
  c.straight_angle_tolerance = options.straight_angle_tolerance;
  for(int s = 0; s < 2; ++s) {
    c.n[s] = m_sp[s].number_of_original_vertices();
    c.id[s].assign(c.n[s], -1);
    for(int v = 0; v < c.n[s]; ++v)
      c.id[s][v] = c.plain_id(s, v);
    c.anchor[s].assign(c.n[s], 0);
    c.moved[s].assign(c.n[s], 0);
    c.area_scale[s] = 1 / std::sqrt(m_sp[s].total_area());
    m_sp[s].tolerances().flip_min_relative_area = options.flip_min_relative_area;
  }
}

template <class TriangleMesh, class Traits_>
auto Compatible_intrinsic_triangulation_3<TriangleMesh, Traits_>::build_overlay(
    bool edge_images_only) const -> std::shared_ptr<const Overlay_cache> {
  auto o = std::make_shared<Overlay_cache>();
  if(is_compatible()) {
    const auto t0 = std::chrono::steady_clock::now();
    const internal::Triangulation& A = m_sp[0].core().intrinsic();
    std::vector<int> vb(A.vertices_capacity(), -1), hb(A.halfedges_capacity(), -1);
    for(int v = 0; v < A.vertices_capacity(); ++v)
      if(A.vertex_alive(v))
        vb[v] = corresponding_vertex(0, v);
    for(int h = 0; h < A.halfedges_capacity(); ++h)
      if(A.edge_alive(h >> 1))
        hb[h] = corresponding_halfedge(0, h);
    internal::Overlay_builder<typename Signpost::Layout> builder(m_sp[0].core(), m_sp[1].core(), vb,
                                                                 hb);
    o->error = builder.build(o->data, o->message, edge_images_only);
    o->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else {
    o->message = get_error_message(ERROR_NOT_COMPATIBLE);
  }
  return o;
}

template <class TriangleMesh, class Traits_>
auto Compatible_intrinsic_triangulation_3<TriangleMesh, Traits_>::map_point(
    int P, const Face_location& p) const -> std::optional<Face_location> {
  const Overlay_cache& o = overlay();
  if(o.error != OK || !m_sp[P].is_valid_location(p))
    return std::nullopt;
  const internal::Overlay_data& d = o.data;
  typedef typename Signpost::Layout Layout;
  typedef internal::Signpost_core<Layout> Core;
  const internal::Triangulation& I = m_sp[P].core().input();
  const Surface_point q = m_sp[P].to_surface_point(p);
  // candidate input faces
  std::array<int, 16> small;
  std::vector<int> faces;
  int nf = 0;
  auto add = [&](int f) {
    if(nf < int(small.size()))
      small[nf] = f;
    else
      faces.push_back(f);
    ++nf;
  };
  if(q.is_face())
    add(q.element);
  else if(q.is_edge()) {
    add(I.face(2 * q.element));
    add(I.face(2 * q.element + 1));
  } else {
    const int h0 = I.vertex_halfedge[q.element];
    int h = h0;
    do {
      add(I.face(h));
      h = I.ccw(h);
    } while(h != h0);
  }
  // The overlay triangle holding q: the first fan triangle (in the order of the candidate faces
  // and of their polygons) that contains q by the traits' orientation predicate, in the chart of
  // the face given by the last two barycentric coordinates. The triangles of the fans tile the
  // face in that chart up to the rounding of their corners, so a point may fall in none of
  // them (in a sliver gap between two polygons): then the triangle whose smallest barycentric
  // coordinate of q is largest (the nearest one) is taken.
  const Layout& layout = m_sp[P].core().layout();
  bool contained = false;
  double best = -std::numeric_limits<double>::infinity();
  std::array<double, 3> best_b{{0, 0, 0}};
  int best_face = -1;
  for(int k = 0; k < nf && !contained; ++k) {
    const int F = k < int(small.size()) ? small[k] : faces[k - int(small.size())];
    std::array<double, 3> b;
    if(!Core::in_face(I, q, F, b))
      continue;
    const internal::Vec2 pq(b[1], b[2]);
    for(int j = d.face_polygon_offsets[P][F]; j < d.face_polygon_offsets[P][F + 1] && !contained;
        ++j) {
      const int poly = d.face_polygons[P][j];
      const int c0 = d.polygon_begin(poly), n = d.polygon_size(poly);
      const std::array<double, 3> x0 = d.corner_barycentric(P, poly, c0);
      std::array<double, 3> x1 = d.corner_barycentric(P, poly, c0 + 1);
      for(int i = 1; i + 1 < n; ++i) {
        const std::array<double, 3> x2 = d.corner_barycentric(P, poly, c0 + i + 1);
        const internal::Vec2 p0(x0[1], x0[2]), p1(x1[1], x1[2]), p2(x2[1], x2[2]);
        x1 = x2;
        const CGAL::Orientation turn = layout.orientation(p0, p1, p2);
        if(turn == CGAL::COLLINEAR)
          continue;
        const CGAL::Orientation outside =
            turn == CGAL::LEFT_TURN ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
        contained = layout.orientation(p0, p1, pq) != outside &&
                    layout.orientation(p1, p2, pq) != outside &&
                    layout.orientation(p2, p0, pq) != outside;
        // barycentric coordinates of q in the triangle (double: a construction)
        const double ax = p1.x - p0.x, ay = p1.y - p0.y, bx = p2.x - p0.x, by = p2.y - p0.y;
        const double px = pq.x - p0.x, py = pq.y - p0.y;
        const double det = ax * by - ay * bx;
        const double l1 = (px * by - py * bx) / det, l2 = (ax * py - ay * px) / det;
        const double l0 = 1 - l1 - l2;
        const double score = std::min(l0, std::min(l1, l2));
        if(contained || score > best) {
          best = score;
          best_face = d.polygon_input_face[poly][1 - P];
          const std::array<double, 3> y0 = d.corner_barycentric(1 - P, poly, c0);
          const std::array<double, 3> y1 = d.corner_barycentric(1 - P, poly, c0 + i);
          const std::array<double, 3> y2 = d.corner_barycentric(1 - P, poly, c0 + i + 1);
          const double w0 = std::max(0.0, l0), w1 = std::max(0.0, l1), w2 = std::max(0.0, l2);
          const double sum = w0 + w1 + w2;
          for(int c = 0; c < 3; ++c)
            best_b[c] = (w0 * y0[c] + w1 * y1[c] + w2 * y2[c]) / sum;
        }
        if(contained)
          break;
      }
    }
  }
  if(best_face < 0)
    return std::nullopt;
  typedef typename Traits::FT FT;
  return Face_location(m_sp[1 - P].input_face(best_face),
                       {{FT(best_b[0]), FT(best_b[1]), FT(best_b[2])}});
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_COMPATIBLE_INTRINSIC_TRIANGULATION_3_IMPL_H
