// SPDX-License-Identifier: GPL-3.0-or-later
// The overlay mesh, edge images and the pointwise map (paper Sec. 5), checked against
// invariants that do not depend on how they are built.
#include "test_pairs.h"

#include "map_distortion.h" // tools/cit_map/render/: the distortion that cit_map draws

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>
#include <cit_support/demo_pairs.h>
#include <cit_support/uv_atlas.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <cmath>
#include <cstring>

using namespace cit_test;
typedef std::array<double, 3> V3;

namespace {

V3 sub(const V3& a, const V3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
V3 cross(const V3& a, const V3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

double mesh_area(const Mesh& m) {
  double s = 0;
  for(auto f : faces(m)) {
    auto h = halfedge(f, m);
    const auto& p = m.point(source(h, m));
    const auto& q = m.point(target(h, m));
    const auto& r = m.point(target(next(h, m), m));
    s += std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, r)));
  }
  return s;
}

double diagonal(const Mesh& m) {
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                   CGAL::square(bb.zmax() - bb.zmin()));
}

// the corners of input face f of side s in PMP order
std::array<V3, 3> face_points(const Cit& cit, int s, int f) {
  const auto& S = cit.triangulation(s);
  const auto& I = S.core().input();
  const std::array<int, 3> c = I.face_vertices(f);
  std::array<V3, 3> r;
  for(int i = 0; i < 3; ++i)
    r[i] = S.core().input_geometry().positions[c[i]];
  return r;
}

V3 combine(const std::array<V3, 3>& p, const std::array<double, 3>& b) {
  V3 r{{0, 0, 0}};
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 3; ++k)
      r[k] += b[i] * p[i][k];
  return r;
}

V3 position(const Cit& cit, int s, const Loc& l) {
  return cit.triangulation(s).position(cit.triangulation(s).to_surface_point(l));
}

// the tiling of overlay data `d` of `cit`: polygon areas on each side sum to the surface areas,
// every polygon is oriented in its input face on both sides and convex; returns the smallest
// polygon area of each side
std::array<double, 2> check_tiling(const Cit& cit,
                                   const CIT::internal::Overlay_data& d,
                                   const Mesh& a,
                                   const Mesh& b,
                                   const char* name) {
  const double area[2] = {mesh_area(a), mesh_area(b)};

  // ---- tiling: polygon areas on each side, orientation in their input face, convexity in
  // their intrinsic face
  double sum[2] = {0, 0};
  double min_signed[2] = {1e300, 1e300};
  double worst_convexity = 0;
  for(int p = 0; p < d.number_of_polygons(); ++p) {
    const int c0 = d.polygon_begin(p), n = d.polygon_size(p);
    REQUIRE(n >= 3);
    for(int s = 0; s < 2; ++s) {
      const std::array<V3, 3> fp = face_points(cit, s, d.polygon_input_face[p][s]);
      const V3 normal = cross(sub(fp[1], fp[0]), sub(fp[2], fp[0]));
      const V3 unit{{normal[0] / norm(normal), normal[1] / norm(normal), normal[2] / norm(normal)}};
      std::vector<V3> q;
      for(int i = 0; i < n; ++i) {
        const std::array<double, 3> w = d.corner_barycentric(s, p, c0 + i);
        // every corner's location is in that face with non-negative weights
        for(double x : w)
          REQUIRE(x >= -1e-12);
        q.push_back(combine(fp, w));
      }
      V3 acc{{0, 0, 0}};
      for(int i = 1; i + 1 < n; ++i) {
        const V3 c = cross(sub(q[i], q[0]), sub(q[i + 1], q[0]));
        for(int k = 0; k < 3; ++k)
          acc[k] += c[k];
      }
      const double signed_area = 0.5 * dot(acc, unit);
      sum[s] += signed_area;
      min_signed[s] = std::min(min_signed[s], signed_area);
      // convex and counterclockwise in the plane of the face, hence in the layout of the
      // intrinsic face too (the two are isometric on the polygon); relative to the face area
      const double face_area2 = norm(normal);
      for(int i = 0; i < n; ++i) {
        const V3 turn = cross(sub(q[(i + 1) % n], q[i]), sub(q[(i + 2) % n], q[(i + 1) % n]));
        worst_convexity = std::min(worst_convexity, dot(turn, unit) / face_area2);
      }
    }
  }
  WARN(name << ": " << d.number_of_polygons() << " polygons, " << d.number_of_vertices()
            << " overlay vertices; area A " << sum[0] << " / " << area[0] << ", B " << sum[1]
            << " / " << area[1] << "; smallest polygon area " << min_signed[0] << " / "
            << min_signed[1] << "; worst convexity turn " << worst_convexity);
  for(int s = 0; s < 2; ++s) {
    REQUIRE(std::abs(sum[s] - area[s]) <= 1e-9 * area[s]);
    REQUIRE(min_signed[s] >= -1e-12 * area[s]);
  }
  REQUIRE(worst_convexity >= -1e-9);
  return {{min_signed[0], min_signed[1]}};
}

// all checks of the overlay of a built CIT
void check_overlay(const Cit& cit, const Mesh& a, const Mesh& b, const char* name) {
  INFO(name << ": " << cit.overlay_message());
  REQUIRE(cit.overlay_status() == CIT::OK);
  const CIT::internal::Overlay_data& d = cit.overlay().data;
  const double area[2] = {mesh_area(a), mesh_area(b)};
  const double diag[2] = {diagonal(a), diagonal(b)};
  check_tiling(cit, d, a, b, name);

  // ---- the overlay mesh: closed, same Euler characteristic as the inputs
  Mesh overlay;
  const Overlay_locations locations = check_overlay_tiling(cit, a, b, overlay);
  const auto &on_a = locations.on_a, &on_b = locations.on_b;
  const auto &c_a = locations.corner_a, &c_b = locations.corner_b;
  REQUIRE(int(num_faces(overlay)) == d.number_of_polygons());
  // vertex and corner locations describe the same points
  for(auto h : halfedges(overlay)) {
    if(is_border(h, overlay))
      continue;
    const auto v = target(h, overlay);
    for(int s = 0; s < 2; ++s) {
      const V3 p = position(cit, s, s == 0 ? c_a[h] : c_b[h]);
      const V3 q = position(cit, s, s == 0 ? on_a[v] : on_b[v]);
      REQUIRE(norm(sub(p, q)) <= 1e-12 * diag[s]);
    }
    const auto& pt = overlay.point(v);
    const V3 pa = position(cit, 0, on_a[v]);
    REQUIRE(std::abs(pt.x() - pa[0]) + std::abs(pt.y() - pa[1]) + std::abs(pt.z() - pa[2]) <=
            1e-12 * diag[0]);
  }

  // positions on B from the locations on B
  auto pos_b = overlay.add_property_map<Mesh::Vertex_index, K::Point_3>("v:position_b").first;
  CIT::compute_overlay_positions(overlay, on_b, b, pos_b);
  for(auto v : vertices(overlay)) {
    const V3 q = position(cit, 1, on_b[v]);
    REQUIRE(std::abs(pos_b[v].x() - q[0]) + std::abs(pos_b[v].y() - q[1]) +
                std::abs(pos_b[v].z() - q[2]) <=
            1e-12 * diag[1]);
  }

  // ---- the distortion per polygon that cit_map draws and writes (map_distortion.h): at least
  // 4 everywhere (an affine map's symmetric Dirichlet density), and its area-weighted sum is
  // the CIT's energy (every CIT face is a union of overlay polygons with the same affine map)
  {
    std::array<std::vector<cit_render::Vec3>, 2> positions;
    std::vector<std::vector<int>> polygons;
    for(auto v : vertices(overlay)) {
      const auto& pa = overlay.point(v);
      positions[0].push_back({{pa.x(), pa.y(), pa.z()}});
      positions[1].push_back({{pos_b[v].x(), pos_b[v].y(), pos_b[v].z()}});
    }
    for(auto f : faces(overlay)) {
      polygons.emplace_back();
      for(auto v : vertices_around_face(halfedge(f, overlay), overlay))
        polygons.back().push_back(int(v));
    }
    std::vector<double> density, share;
    cit_render::map_densities(positions, polygons, density, share);
    double energy = 0, total_share = 0, lowest = HUGE_VAL;
    for(std::size_t i = 0; i < density.size(); ++i) {
      energy += density[i] * share[i];
      total_share += share[i];
      lowest = std::min(lowest, density[i]);
    }
    INFO(name << ": energy from the overlay " << energy << ", CIT " << cit.energy()
              << ", lowest density " << lowest);
    REQUIRE(std::abs(total_share - 1) <= 1e-9);
    REQUIRE(lowest >= 4 * (1 - 1e-9));
    REQUIRE(std::abs(energy - cit.energy()) <= 1e-7 * cit.energy());
    const cit_render::Log_scale scale = cit_render::distortion_scale(density, share);
    REQUIRE(scale.low == 4.);
    REQUIRE(scale.high >= 4.4);
  }

  // ---- the pointwise map agrees with the overlay at every overlay vertex, both ways; in
  // particular the A x B crossings found from A and from B agree
  double worst_vertex = 0, worst_crossing = 0;
  for(auto v : vertices(overlay)) {
    const auto mb = cit.map_to_b(on_a[v]);
    const auto ma = cit.map_to_a(on_b[v]);
    REQUIRE(mb);
    REQUIRE(ma);
    const double eb = norm(sub(position(cit, 1, *mb), position(cit, 1, on_b[v]))) / diag[1];
    const double ea = norm(sub(position(cit, 0, *ma), position(cit, 0, on_a[v]))) / diag[0];
    worst_vertex = std::max(worst_vertex, std::max(ea, eb));
  }
  for(int w = 0; w < d.number_of_vertices(); ++w)
    if(d.kind[w] == CIT::internal::Overlay_data::AB_CROSSING) {
      const Loc la = cit.triangulation(0).to_face_location(d.location[w][0]);
      const Loc lb = cit.triangulation(1).to_face_location(d.location[w][1]);
      const double e =
          norm(sub(position(cit, 1, *cit.map_to_b(la)), position(cit, 1, lb))) / diag[1];
      worst_crossing = std::max(worst_crossing, e);
    }
  WARN(name << ": map vs overlay at vertices " << worst_vertex << ", at A x B crossings "
            << worst_crossing << " (relative to the diagonal)");
  REQUIRE(worst_vertex <= 1e-9);
  REQUIRE(worst_crossing <= 1e-9);

  // ---- round trip on random points of A and of B
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_round = 0;
  for(int s = 0; s < 2; ++s) {
    const Mesh& m = s == 0 ? a : b;
    std::vector<Mesh::Face_index> fs(faces(m).begin(), faces(m).end());
    for(int k = 0; k < 2000; ++k) {
      const auto f = fs[std::size_t(u(gen) * double(fs.size())) % fs.size()];
      double w0 = u(gen), w1 = u(gen);
      if(w0 + w1 > 1) {
        w0 = 1 - w0;
        w1 = 1 - w1;
      }
      const Loc p(f, {{w0, w1, 1 - w0 - w1}});
      const auto q = s == 0 ? cit.map_to_b(p) : cit.map_to_a(p);
      REQUIRE(q);
      const auto r = s == 0 ? cit.map_to_a(*q) : cit.map_to_b(*q);
      REQUIRE(r);
      worst_round =
          std::max(worst_round, norm(sub(position(cit, s, *r), position(cit, s, p))) / diag[s]);
    }
  }
  WARN(name << ": round trip " << worst_round);
  REQUIRE(worst_round <= 1e-10);

  // ---- edge images: one connected polyline from the image of the source to that of the
  // target, consecutive points in a common face of the other mesh
  for(int s = 0; s < 2; ++s) {
    const Mesh& m = s == 0 ? a : b;
    const auto& Q = cit.triangulation(1 - s);
    int e_index = 0;
    for(auto e : edges(m)) {
      std::vector<Loc> img;
      REQUIRE(cit.edge_image(s, e_index, std::back_inserter(img)) == CIT::OK);
      REQUIRE(img.size() >= 2);
      // ends: the images of the edge's endpoints (the locations of their CIT vertices)
      const auto h = halfedge(e, m);
      const int src = int(source(h, m)), dst = int(target(h, m));
      const int vs = cit.corresponding_vertex(s, src), vt = cit.corresponding_vertex(s, dst);
      REQUIRE(norm(sub(position(cit, 1 - s, img.front()), Q.position(Q.location(vs)))) <=
              1e-12 * diag[1 - s]);
      REQUIRE(norm(sub(position(cit, 1 - s, img.back()), Q.position(Q.location(vt)))) <=
              1e-12 * diag[1 - s]);
      for(std::size_t k = 0; k + 1 < img.size(); ++k) {
        const Surface_point p = Q.to_surface_point(img[k]);
        const Surface_point q = Q.to_surface_point(img[k + 1]);
        REQUIRE((Q.core().adjacent(p, q) || p == q));
      }
      ++e_index;
    }
  }

  // ---- energy from the overlay polygons (corners on A vs on B, areas scaled to 1)
  double E = 0;
  const double sa = 1 / std::sqrt(area[0]), sb = 1 / std::sqrt(area[1]);
  for(int p = 0; p < d.number_of_polygons(); ++p) {
    const int c0 = d.polygon_begin(p), n = d.polygon_size(p);
    std::array<std::array<V3, 3>, 2> fp;
    for(int s = 0; s < 2; ++s)
      fp[s] = face_points(cit, s, d.polygon_input_face[p][s]);
    // the best-shaped fan triangle gives J; the polygon's areas weight it
    double best = -1;
    double e_poly = 0;
    double areas[2] = {0, 0};
    std::array<std::vector<V3>, 2> q;
    for(int s = 0; s < 2; ++s)
      for(int i = 0; i < n; ++i) {
        V3 x = combine(fp[s], d.corner_barycentric(s, p, c0 + i));
        for(double& c : x)
          c *= s == 0 ? sa : sb;
        q[s].push_back(x);
      }
    for(int s = 0; s < 2; ++s)
      for(int i = 1; i + 1 < n; ++i)
        areas[s] += 0.5 * norm(cross(sub(q[s][i], q[s][0]), sub(q[s][i + 1], q[s][0])));
    for(int i = 1; i + 1 < n; ++i) {
      // 2D frames of the triangle (0, i, i+1) on both sides
      std::array<std::array<double, 4>, 2> D; // [x1 x2; y1 y2]
      double area_t[2];
      for(int s = 0; s < 2; ++s) {
        const V3 e1 = sub(q[s][i], q[s][0]), e2 = sub(q[s][i + 1], q[s][0]);
        const double l1 = norm(e1);
        const V3 ux{{e1[0] / l1, e1[1] / l1, e1[2] / l1}};
        const double x2 = dot(e2, ux);
        const double y2 = norm(cross(ux, e2));
        D[s] = {{l1, x2, 0, y2}};
        area_t[s] = 0.5 * l1 * y2;
      }
      const double quality = std::min(area_t[0], area_t[1]);
      if(quality <= best)
        continue;
      best = quality;
      // J = DB DA^-1
      const auto& A2 = D[0];
      const auto& B2 = D[1];
      const double det = A2[0] * A2[3] - A2[1] * A2[2];
      const double i00 = A2[3] / det, i01 = -A2[1] / det, i10 = -A2[2] / det, i11 = A2[0] / det;
      const double j00 = B2[0] * i00 + B2[1] * i10, j01 = B2[0] * i01 + B2[1] * i11;
      const double j10 = B2[2] * i00 + B2[3] * i10, j11 = B2[2] * i01 + B2[3] * i11;
      const double J2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
      const double dJ = j00 * j11 - j01 * j10;
      e_poly = areas[1] * J2 + areas[0] * J2 / (dJ * dJ);
    }
    if(best > 0)
      E += e_poly;
  }
  WARN(name << ": energy from the overlay " << E << ", CIT energy " << cit.energy());
  REQUIRE(std::abs(E - cit.energy()) <= 1e-8 * cit.energy());
}

typedef Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> Uv_map;

// barycentric coordinates of 3D point x in the triangle (p0, p1, p2), by projection
std::array<double, 3> barycentric_3d(const std::array<V3, 3>& p, const V3& x) {
  const V3 e1 = sub(p[1], p[0]), e2 = sub(p[2], p[0]), d = sub(x, p[0]);
  const double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), u = dot(d, e1), v = dot(d, e2);
  const double det = a * c - b * b;
  const double l1 = (c * u - b * v) / det, l2 = (a * v - b * u) / det;
  return {{1 - l1 - l2, l1, l2}};
}

// B's texture carried to the overlay through the corner locations: seams survive, every
// corner's texture coordinate is the one of its own face of B, and a lookup through the
// overlay equals a lookup through the pointwise map
void check_texture(const Cit& cit,
                   const Mesh& a,
                   const Mesh& b,
                   Uv_map uv_b,
                   const char* name,
                   bool every_edge_is_a_seam) {
  Mesh overlay;
  auto on_a = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_a").first;
  auto on_b = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_b").first;
  auto c_a = overlay.add_property_map<Mesh::Halfedge_index, Loc>("h:on_a").first;
  auto c_b = overlay.add_property_map<Mesh::Halfedge_index, Loc>("h:on_b").first;
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b, c_a, c_b) == CIT::OK);
  auto uv = overlay.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  double worst_chart = 0;
  for(auto h : halfedges(overlay)) {
    if(is_border(h, overlay))
      continue;
    uv[h] = CIT::interpolate_corner(c_b[h], b, uv_b);
    // independent: the corner's 3D position on B, projected into the face of its polygon
    const auto fb = c_b[h].first;
    const auto hb = halfedge(fb, b);
    std::array<V3, 3> tri;
    std::array<K::Point_2, 3> uvt{{uv_b[prev(hb, b)], uv_b[hb], uv_b[next(hb, b)]}};
    int i = 0;
    for(auto v : {source(hb, b), target(hb, b), target(next(hb, b), b)}) {
      const auto& q = b.point(v);
      tri[i++] = {{q.x(), q.y(), q.z()}};
    }
    const std::array<double, 3> w = barycentric_3d(tri, position(cit, 1, on_b[target(h, overlay)]));
    const double eu = w[0] * uvt[0].x() + w[1] * uvt[1].x() + w[2] * uvt[2].x() - uv[h].x();
    const double ev = w[0] * uvt[0].y() + w[1] * uvt[1].y() + w[2] * uvt[2].y() - uv[h].y();
    worst_chart = std::max(worst_chart, std::abs(eu) + std::abs(ev));
    for(double x : w)
      REQUIRE(x >= -1e-9);
  }
  // seams: overlay vertices on B's input edges with several texture coordinates
  std::size_t seam_vertices = 0;
  for(auto v : vertices(overlay)) {
    const Surface_point p = cit.triangulation(1).to_surface_point(on_b[v]);
    std::vector<K::Point_2> values;
    for(auto h : CGAL::halfedges_around_target(v, overlay))
      if(!is_border(h, overlay))
        values.push_back(uv[h]);
    std::sort(values.begin(), values.end());
    const bool several = std::unique(values.begin(), values.end()) - values.begin() > 1;
    seam_vertices += several;
    if(every_edge_is_a_seam && !p.is_face())
      REQUIRE(several);
    if(p.is_face())
      REQUIRE(!several); // inside a face of B a vertex has one texture coordinate
  }
  // a texture lookup through the overlay (linear in each polygon) equals one through the map
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.05, 1);
  double worst_lookup = 0;
  for(auto f : faces(overlay)) {
    std::vector<Mesh::Halfedge_index> hs;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, overlay), overlay))
      hs.push_back(h);
    // a random interior point: positive weights on the corners
    std::vector<double> w(hs.size());
    double sw = 0;
    for(double& x : w)
      sw += (x = u(gen));
    std::array<double, 3> bary_a{{0, 0, 0}};
    double pu = 0, pv = 0;
    for(std::size_t k = 0; k < hs.size(); ++k) {
      const double x = w[k] / sw;
      for(int c = 0; c < 3; ++c)
        bary_a[c] += x * c_a[hs[k]].second[c];
      pu += x * uv[hs[k]].x();
      pv += x * uv[hs[k]].y();
    }
    const auto q = cit.map_to_b(Loc(c_a[hs[0]].first, bary_a));
    REQUIRE(q);
    const K::Point_2 t = CIT::interpolate_corner(*q, b, uv_b);
    if(q->first == c_b[hs[0]].first)
      worst_lookup = std::max(worst_lookup, std::abs(t.x() - pu) + std::abs(t.y() - pv));
  }
  WARN(name << ": texture: " << seam_vertices << " seam vertices, corner chart error "
            << worst_chart << ", lookup overlay vs map " << worst_lookup);
  REQUIRE(seam_vertices > 0);
  REQUIRE(worst_chart <= 1e-9);
  REQUIRE(worst_lookup <= 1e-9);
  (void)a;
}

template <class MakePair>
void check_demo(MakePair make,
                const CIT::Demo_pair_options& o,
                const char* name,
                const CIT::Initialization_options& io = CIT::Initialization_options()) {
  Pair p;
  make(p.a, p.b, p.a_img, p.b_img, o);
  Cit cit(p.a, p.b);
  INFO(name);
  REQUIRE(cit.initialize(p.a_img, p.b_img, io) == CIT::OK);
  if(io.energy_flip_margin >= 0)
    REQUIRE(cit.statistics().energy_flips > 0);
  check_overlay(cit, p.a, p.b, name);
}

} // namespace

TEST_CASE("overlay of the vase", "[overlay][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  check_overlay(cit, p.a, p.b, "vase");
}

TEST_CASE("overlay of generated pairs", "[overlay]") {
  CIT::Demo_pair_options o;
  o.target_faces = 2000;
  SECTION("genus 0") {
    check_demo([](auto&... x) { return CIT::make_demo_pair_genus0(x...); }, o, "genus 0");
  }
  SECTION("genus 1") {
    check_demo([](auto&... x) { return CIT::make_demo_pair_genus1(x...); }, o, "genus 1");
  }
  SECTION("genus 1, equal vertex counts, vertex-to-vertex images") {
    o.equal_vertex_counts = true;
    o.offset_parameters = false;
    check_demo([](auto&... x) { return CIT::make_demo_pair_genus1(x...); }, o, "anchored");
  }
  SECTION("genus 1, energy flips") {
    CIT::Initialization_options io;
    io.energy_flip_margin = 1e-9;
    check_demo([](auto&... x) { return CIT::make_demo_pair_genus1(x...); }, o, "energy flips", io);
  }
}

// Every third image that lies near one edge of its face (smallest weight below 0.05, the other
// two above) is moved to `distance` (a barycentric weight) from that edge: a vertex within
// rounding of an input edge, whose traces can cross the edge within rounding of the vertex.
void move_images_near_edges(Mesh& m,
                            Mesh::Property_map<Mesh::Vertex_index, Loc> images,
                            double distance) {
  int i = 0;
  for(auto v : m.vertices()) {
    if(i++ % 3 != 0)
      continue;
    Loc l = images[v];
    int k = 0;
    for(int j = 1; j < 3; ++j)
      if(l.second[j] < l.second[k])
        k = j;
    if(l.second[k] > 0.05 || l.second[(k + 1) % 3] < 0.05 || l.second[(k + 2) % 3] < 0.05)
      continue;
    const double rest = 1 - l.second[k];
    for(int j = 0; j < 3; ++j)
      l.second[j] = j == k ? distance : l.second[j] * (1 - distance) / rest;
    images[v] = l;
  }
}

// moves every third image that lies near a corner of its face to within `distance` (in
// barycentric weight) of that corner: weights (1 - 2 distance, distance, distance)
void move_images_near_vertices(Mesh& m,
                               Mesh::Property_map<Mesh::Vertex_index, Loc> images,
                               double distance) {
  int i = 0;
  for(auto v : m.vertices()) {
    if(i++ % 3 != 1)
      continue;
    Loc l = images[v];
    int k = 0;
    for(int j = 1; j < 3; ++j)
      if(l.second[j] > l.second[k])
        k = j;
    if(l.second[k] < 0.9)
      continue;
    for(int j = 0; j < 3; ++j)
      l.second[j] = j == k ? 1 - 2 * distance : distance;
    images[v] = l;
  }
}

TEST_CASE("overlay of images within rounding of input vertices", "[overlay]") {
  // An image 1e-12 or 1e-14 (in barycentric weight) from a vertex of its face: without the
  // snapping of small weights (zero_weight 0) it is a distinct point a rounding away from that
  // vertex (which the construction may merge with it, see snap_threshold); with the default
  // snapping it is the vertex. Either way the CIT must be valid, the overlay a tiling, and two
  // builds must agree.
  for(int genus = 0; genus < 2; ++genus)
    for(double distance : {1e-12, 1e-14}) {
      Pair p;
      make_generated_pair(p, 4000, genus);
      move_images_near_vertices(p.a, p.a_img, distance);
      move_images_near_vertices(p.b, p.b_img, distance);
      INFO("genus " << genus << ", distance " << distance);
      CIT::Initialization_options exact;
      exact.zero_weight = 0;
      for(const CIT::Initialization_options& io : {exact, CIT::Initialization_options()}) {
        Cit cit(p.a, p.b);
        const CIT::Error_code built = cit.initialize(p.a_img, p.b_img, io);
        INFO(cit.message() << (io.zero_weight == 0 ? " (no snapping)" : " (snapping)"));
        REQUIRE(built == CIT::OK);
        REQUIRE(cit.is_valid(p.a_img, p.b_img));
        check_tiling(cit, cit.overlay().data, p.a, p.b, "images near vertices");
        Mesh overlay;
        check_overlay_tiling(cit, p.a, p.b, overlay);
        Cit again(p.a, p.b);
        REQUIRE(again.initialize(p.a_img, p.b_img, io) == CIT::OK);
        CHECK(again.energy() == cit.energy());
        CHECK(again.overlay().data.number_of_polygons() == cit.overlay().data.number_of_polygons());
      }
    }
}

TEST_CASE("overlay of images within rounding of input edges", "[overlay]") {
  // The traces from such a vertex cross the input edge at once, so that a crossing lies within
  // rounding of a corner of the intrinsic face: the corner opposite the crossing's side pairs
  // with it, pieces of no length join the edge images, regions between two segments joining the
  // same two points are no polygons. Before, every one of these pairs failed ("an overlay
  // polygon has fewer than three corners", "lies in two input faces", "the image of an input
  // edge is not connected").
  for(int genus = 0; genus < 2; ++genus)
    for(double distance : {1e-9, 1e-11, 1e-14}) {
      Pair p;
      make_generated_pair(p, 4000, genus);
      move_images_near_edges(p.a, p.a_img, distance);
      move_images_near_edges(p.b, p.b_img, distance);
      INFO("genus " << genus << ", distance " << distance);
      // without snapping: the overlay itself copes; with the default snapping, the images
      // are on the edges
      CIT::Initialization_options exact;
      exact.zero_weight = 0;
      for(const CIT::Initialization_options& io : {exact, CIT::Initialization_options()}) {
        Cit cit(p.a, p.b);
        REQUIRE(cit.initialize(p.a_img, p.b_img, io) == CIT::OK);
        Mesh overlay;
        check_overlay_tiling(cit, p.a, p.b, overlay);
      }
      // snapped, every check (the unsnapped vertices a rounding away from an edge make slivers
      // whose own corners do not determine their affine maps to 1e-9)
      Cit snapped(p.a, p.b);
      REQUIRE(snapped.initialize(p.a_img, p.b_img) == CIT::OK);
      check_overlay(snapped, p.a, p.b, "images near edges, snapped");
    }
}

TEST_CASE("texture transfer keeps seams", "[overlay]") {
  CIT::Demo_pair_options o;
  o.target_faces = 1500;
  for(int atlas = 0; atlas < 2; ++atlas) {
    Pair p;
    CIT::make_demo_pair_genus1(p.a, p.b, p.a_img, p.b_img, o);
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
    Uv_map uv_b = p.b.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
    if(atlas == 0)
      REQUIRE(CIT::compute_per_face_uv_atlas(p.b, uv_b));
    else
      REQUIRE(CIT::compute_cylindrical_uv_atlas(p.b, uv_b));
    check_texture(cit, p.a, p.b, uv_b, atlas == 0 ? "per-face atlas" : "cylindrical atlas",
                  atlas == 0);
  }
}

TEST_CASE("texture transfer on the vase", "[overlay][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  Uv_map uv_b = p.b.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  REQUIRE(CIT::compute_cylindrical_uv_atlas(p.b, uv_b));
  check_texture(cit, p.a, p.b, uv_b, "vase, cylindrical atlas", false);
}

TEST_CASE("overlay of an uninitialized CIT", "[overlay]") {
  Pair p;
  CIT::Demo_pair_options o;
  o.target_faces = 300;
  CIT::make_demo_pair_genus0(p.a, p.b, p.a_img, p.b_img, o);
  Cit cit(p.a, p.b);
  REQUIRE(cit.overlay_status() == CIT::ERROR_NOT_COMPATIBLE);
  REQUIRE(!cit.map_to_b(p.b_img[*vertices(p.b).begin()]));
  Mesh overlay;
  auto on_a = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_a").first;
  auto on_b = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_b").first;
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b) == CIT::ERROR_NOT_COMPATIBLE);
  // after initialize() the overlay is available
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b) == CIT::OK);
  REQUIRE(num_faces(overlay) > num_faces(p.a));
}

TEST_CASE("images moved inside a CIT keep it valid and its overlay a tiling", "[overlay]") {
  // relocate_images_from_points(), the incremental trials of the optimizer: every image moves
  // inside the star of its vertex (pair flips open the star where it lies just beyond), the
  // connectivity kept
  const int genus = GENERATE(0, 1);
  const double scale = GENERATE(0.02, 0.3);
  INFO("genus " << genus << ", displacement scale " << scale);
  Pair p;
  make_generated_pair(p, 1500, genus);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  std::mt19937 rng(7 + genus);
  std::uniform_real_distribution<double> u(-1, 1);
  std::array<std::vector<CIT::Surface_point>, 2> y;
  int moved = 0;
  for(int s = 0; s < 2; ++s) {
    const int n = cit.triangulation(s).number_of_original_vertices();
    for(int i = 0; i < n; ++i) {
      CIT::Surface_point q = cit.core().tri[1 - s].location(cit.corresponding_vertex(s, i));
      if(q.is_face()) {
        // a move inside the face, toward a random point of it
        std::array<double, 3> w{{0, 0, 0}};
        double sum = 0;
        for(double& c : w)
          sum += (c = 1 + u(rng));
        for(int k = 0; k < 3; ++k)
          q.coordinates[k] = (1 - scale) * q.coordinates[k] + scale * w[k] / sum;
        const int k = int(std::min_element(q.coordinates.begin(), q.coordinates.end()) -
                          q.coordinates.begin());
        if(q.coordinates[k] < 0.05) {
          // onto the edge of its face, as the optimizer snaps images near an edge
          q.coordinates[k] = 0;
          const double rest = q.coordinates[0] + q.coordinates[1] + q.coordinates[2];
          for(double& c : q.coordinates)
            c /= rest;
          const auto& tri = cit.core().tri[1 - s];
          q = tri.reduce(tri.input(), q);
        }
        ++moved;
      }
      y[s].push_back(q);
    }
  }
  const double before = cit.energy();
  // all images moved, or a failure that leaves an object that is not compatible
  Cit strict = cit;
  const CIT::Error_code ec = strict.relocate_images_from_points(y);
  REQUIRE((ec == CIT::OK || ec == CIT::ERROR_INFEASIBLE_OPERATION));
  REQUIRE(strict.is_compatible() == (ec == CIT::OK));
  // a partial move: the images that cannot reach their targets stay where they were
  Cit next = cit;
  int held = -1;
  REQUIRE(next.relocate_images_from_points(y, &held) == CIT::OK);
  WARN("genus " << genus << ", scale " << scale << ": " << moved
                << " images moved: " << CIT::get_error_message(ec) << "; partially: " << held
                << " held back, energy " << before << " -> " << next.energy());
  REQUIRE(held >= 0);
  REQUIRE((held == 0) == (ec == CIT::OK));
  if(scale < 0.05)
    REQUIRE(held * 100 <= moved); // small moves nearly all stay inside the stars
  REQUIRE(next.is_compatible());
  // every vertex at its new image exactly, or where it was
  int at_old = 0;
  for(int s = 0; s < 2; ++s)
    for(std::size_t i = 0; i < y[s].size(); ++i) {
      const CIT::Surface_point now =
          next.core().tri[1 - s].location(next.corresponding_vertex(s, int(i)));
      const CIT::Surface_point old =
          cit.core().tri[1 - s].location(cit.corresponding_vertex(s, int(i)));
      if(now != y[s][i]) {
        REQUIRE(now == old);
        ++at_old;
      }
    }
  CHECK(at_old == held);
  auto ai = p.a.add_property_map<Mesh::Vertex_index, Loc>("v:moved").first;
  auto bi = p.b.add_property_map<Mesh::Vertex_index, Loc>("v:moved").first;
  for(auto v : vertices(p.a))
    ai[v] = next.current_image(0, int(v));
  for(auto v : vertices(p.b))
    bi[v] = next.current_image(1, int(v));
  std::ostringstream why;
  const bool valid = next.is_valid(ai, bi, &why);
  INFO(why.str());
  REQUIRE(valid);
  REQUIRE(std::isfinite(next.energy()));
  check_overlay(next, p.a, p.b, "moved images");
  // the original CIT is untouched
  CHECK(cit.energy() == before);

  // the state written and read back (the optimizer's checkpoints): the same CIT exactly,
  // which a build from its images need not give
  std::ostringstream os;
  next.write_state(os);
  const std::string bytes = os.str();
  std::array<std::vector<CIT::Surface_point>, 2> built;
  for(int s = 0; s < 2; ++s)
    for(std::size_t i = 0; i < y[s].size(); ++i)
      built[s].push_back(next.built_from(s, int(i)));
  Cit back(p.a, p.b);
  std::istringstream is(bytes);
  REQUIRE(back.read_state(is, built, next.initialization_options()));
  REQUIRE(back.is_compatible());
  CHECK(back.energy() == next.energy());
  std::ostringstream why2;
  const bool valid2 = back.is_valid(ai, bi, &why2);
  INFO(why2.str());
  REQUIRE(valid2);
  REQUIRE(back.overlay_status() == CIT::OK);
  CHECK(back.overlay().data.number_of_polygons() == next.overlay().data.number_of_polygons());
  // truncated data are refused
  std::istringstream cut(bytes.substr(0, bytes.size() / 2));
  Cit refused(p.a, p.b);
  REQUIRE_FALSE(refused.read_state(cut, built, next.initialization_options()));
  REQUIRE_FALSE(refused.is_compatible());
  // an out-of-range index is refused (the first block: the halfedges' next indices)
  std::string damaged = bytes;
  const int huge = 1 << 30;
  std::memcpy(&damaged[sizeof(std::uint64_t)], &huge, sizeof huge);
  std::istringstream bad(damaged);
  REQUIRE_FALSE(refused.read_state(bad, built, next.initialization_options()));
}

// ---------------------------------------------------------------------------------------------
// Near ties (issue 19, parts 3 and 4)

namespace {

// B = A split 1-to-4 at its edge midpoints: the same surface, B's edges along A's. The map is
// the identity: A's vertices on B's vertices, B's on A's vertices and edge midpoints. Every
// intrinsic edge flipped across an edge of A then crosses that edge on A and the half of it
// that is an edge of B on B at the same point, up to the rounding of two traces on different
// surfaces: A- and B-crossings within about 1e-15 of each other along the edge.
void make_subdivided_pair(Pair& p, std::size_t target_faces) {
  Pair generated;
  make_generated_pair(generated, target_faces, 1);
  for(auto v : vertices(generated.a))
    p.a.add_vertex(generated.a.point(v));
  for(auto f : faces(generated.a)) {
    std::vector<Mesh::Vertex_index> c;
    for(auto v : vertices_around_face(halfedge(f, generated.a), generated.a))
      c.push_back(v);
    p.a.add_face(c);
  }
  const Mesh& a = p.a;
  for(auto v : vertices(a))
    p.b.add_vertex(a.point(v));
  std::vector<Mesh::Vertex_index> midpoint(num_edges(a));
  for(auto e : edges(a)) {
    const auto h = halfedge(e, a);
    midpoint[std::size_t(e)] =
        p.b.add_vertex(CGAL::midpoint(a.point(source(h, a)), a.point(target(h, a))));
  }
  for(auto f : faces(a)) {
    std::array<Mesh::Vertex_index, 3> v, m;
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, a), a)) {
      v[std::size_t(k)] = source(h, a);
      m[std::size_t(k)] = midpoint[std::size_t(edge(h, a))];
      ++k;
    }
    // m[k] is the midpoint of the edge from v[k] to v[k+1]
    p.b.add_face(v[0], m[0], m[2]);
    p.b.add_face(v[1], m[1], m[0]);
    p.b.add_face(v[2], m[2], m[1]);
    p.b.add_face(m[0], m[1], m[2]);
  }
  // A's vertices are B's first vertices, mapped onto each other; B's midpoints onto A's edges
  for(auto v : vertices(a)) {
    p.a_img[v] = vertex_location(p.b, v);
    p.b_img[v] = vertex_location(a, v);
  }
  for(auto e : edges(a)) {
    const auto h = halfedge(e, a);
    const auto f = face(h, a);
    std::array<double, 3> w{{0, 0, 0}};
    int k = 0;
    for(auto g : CGAL::halfedges_around_face(halfedge(f, a), a)) {
      if(source(g, a) == source(h, a) || source(g, a) == target(h, a))
        w[std::size_t(k)] = 0.5;
      ++k;
    }
    p.b_img[midpoint[std::size_t(e)]] = Loc(f, w);
  }
}

// the overlay data of `cit` built with the tie rule (window, b_first); `ties` receives the
// number of pairs met within the window
CIT::Error_code build_overlay_with_tie_rule(
    const Cit& cit, double window, bool b_first, CIT::internal::Overlay_data& d, int& ties) {
  const auto& A = cit.triangulation(0);
  std::vector<int> vb(A.vertex_capacity(), -1), hb(2 * A.edge_capacity(), -1);
  for(int v = 0; v < A.vertex_capacity(); ++v)
    if(A.is_vertex_alive(v))
      vb[std::size_t(v)] = cit.corresponding_vertex(0, v);
  for(int h = 0; h < 2 * A.edge_capacity(); ++h)
    if(A.is_edge_alive(h >> 1))
      hb[std::size_t(h)] = cit.corresponding_halfedge(0, h);
  CIT::internal::Overlay_builder<Cit::Signpost::Layout> builder(
      cit.triangulation(0).core(), cit.triangulation(1).core(), vb, hb);
  builder.set_tie_rule(window, b_first);
  std::string message;
  const CIT::Error_code ec = builder.build(d, message);
  INFO(message);
  ties = builder.number_of_ties();
  return ec;
}

} // namespace

TEST_CASE("either order of near-tied A- and B-crossings gives a valid tiling", "[overlay]") {
  // The A- and B-crossing parameters along an intrinsic edge come from traces on different
  // surfaces: no predicate orders them, they are compared as numbers, and exact ties put A's
  // first. On the subdivided pair, many pairs are within rounding of each other; taking every
  // pair within 1e-15 (then 1e-13) in the other order must still tile both surfaces.
  Pair p;
  make_subdivided_pair(p, 1500);
  Cit cit(p.a, p.b);
  CIT::Initialization_options io;
  io.fix_anchors = true; // keep the vertex-to-vertex pairs merged: B's connectivity on both sides
  REQUIRE(cit.initialize(p.a_img, p.b_img, io) == CIT::OK);
  REQUIRE(cit.is_valid(p.a_img, p.b_img));
  CHECK(cit.energy() == Approx(4.0).epsilon(1e-9)); // the identity
  // Where an intrinsic edge crosses an edge of A, that edge and the edge of B along it are one
  // curve: the polygons between their two chords have no area (they are tested to be no more
  // negative than -1e-12 of the surface; the distortion drawn by cit_map is not defined on
  // them, so check_overlay() is not used here)
  check_tiling(cit, cit.overlay().data, p.a, p.b, "subdivided pair, A first on exact ties");
  Mesh overlay;
  check_overlay_tiling(cit, p.a, p.b, overlay);
  // the same overlay from a second build of the same images
  {
    Cit again(p.a, p.b);
    REQUIRE(again.initialize(p.a_img, p.b_img, io) == CIT::OK);
    CHECK(again.energy() == cit.energy());
    CHECK(again.overlay().data.number_of_polygons() == cit.overlay().data.number_of_polygons());
    CHECK(again.overlay().data.number_of_vertices() == cit.overlay().data.number_of_vertices());
  }
  int near_ties = 0;
  for(double window : {1e-15, 1e-13}) {
    for(bool b_first : {false, true}) {
      INFO("window " << window << (b_first ? ", B first" : ", A first"));
      CIT::internal::Overlay_data d;
      int ties = 0;
      REQUIRE(build_overlay_with_tie_rule(cit, window, b_first, d, ties) == CIT::OK);
      check_tiling(cit, d, p.a, p.b, "subdivided pair, tie rule changed");
      WARN("A- and B-crossing pairs within " << window << " along an intrinsic edge: " << ties);
      near_ties = std::max(near_ties, ties);
    }
  }
  CHECK(near_ties > 0); // the construction does make near ties
}
