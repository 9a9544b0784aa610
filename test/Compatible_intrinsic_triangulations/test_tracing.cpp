// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_utils.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

using namespace cit_test;

TEST_CASE("tracing along input edges lands on vertices", "[tracing]") {
  Mesh m;
  CIT::make_torus(m, 1.0, 0.4, 16, 8);
  Signpost t(m);
  std::vector<Surface_point> path;
  for(int e = 0; e < t.edge_capacity(); ++e) {
    const int h = 2 * e;
    const Surface_point s = t.location(t.source(h));
    // with the exact signpost the trace runs along the edge and ends exactly at the vertex
    const Surface_point end = t.trace_on_input(s, t.signpost_angle(h), t.edge_length(e), &path);
    REQUIRE(end.is_vertex());
    REQUIRE(end.element == t.target(h));
    REQUIRE(path.size() == 2);
    // through the rescaled tangent vector (rounded) it ends next to the vertex
    const Surface_point end2 = t.trace_on_input(s, t.tangent_vector(h));
    REQUIRE(t.core().distance(end2, Surface_point::vertex(t.target(h))) <=
            1e-12 * t.edge_length(e));
    // half the length ends at the edge's midpoint
    const Surface_point mid = t.trace_on_input(s, t.signpost_angle(h), 0.5 * t.edge_length(e));
    REQUIRE(mid.is_edge());
    REQUIRE(mid.element == e);
    REQUIRE(mid.t() == Approx(0.5).margin(1e-15));
  }
}

TEST_CASE("a geodesic through a vertex continues straight", "[tracing]") {
  // a flat-ish regular torus grid: from vertex (0,0) along the quad diagonal, the geodesic
  // passes exactly through the grid vertices (1,1), (2,2), ...
  Mesh m;
  CIT::make_torus(m, 10.0, 1.0, 64, 16);
  Signpost t(m);
  // the outgoing halfedge of vertex 0 whose target is vertex (1,1) = index 1*16+1
  const int v0 = 0, v11 = 17;
  int h = t.halfedge_of_vertex(v0), h0 = h;
  while(t.target(h) != v11) {
    h = t.next_around_source(h);
    REQUIRE(h != h0);
  }
  std::array<double, 2> d = t.tangent_vector(h);
  // twice the diagonal's length: passes vertex 17 and ends near vertex 34
  d[0] *= 1.5;
  d[1] *= 1.5;
  std::vector<Surface_point> path;
  const Surface_point end = t.trace_on_input(t.location(v0), d, &path);
  REQUIRE(path.size() >= 3);
  bool passed_vertex = false;
  for(const Surface_point& p : path)
    passed_vertex = passed_vertex || (p.is_vertex() && p.element == v11);
  REQUIRE(passed_vertex);
  // the same as leaving vertex 17 with the rescaled direction opposite to the arrival
  const int back = t.opposite(h); // 17 -> 0, its signpost is the arrival direction reversed
  const double a = t.signpost_angle(back) * 2 * M_PI / t.angle_sum(v11) + M_PI;
  const double len = 0.5 * t.edge_length(t.edge(h));
  const Surface_point end2 =
      t.trace_on_input(Surface_point::vertex(v11), {{len * std::cos(a), len * std::sin(a)}});
  REQUIRE(t.core().distance(end, end2) <= 1e-12);
}

TEST_CASE("equivalent points round trip", "[tracing]") {
  Mesh m;
  CIT::make_sliver_mesh(m, 200, 4);
  Signpost t(m);
  std::mt19937 gen(9);
  for(int i = 0; i < 200; ++i)
    t.insert_vertex(random_face_point(gen, int(num_faces(m))));
  t.flip_to_delaunay();
  const double mean_len = mean_edge_length(m);
  for(int i = 0; i < 500; ++i) {
    const Surface_point p = random_face_point(gen, int(num_faces(m)));
    const Surface_point q = t.equivalent_point_on_intrinsic(p);
    const Surface_point r = t.equivalent_point_on_input(q);
    REQUIRE(t.core().distance(p, r) <= 1e-9 * mean_len);
  }
}

TEST_CASE("vase: inserting A's images into B's intrinsic mesh", "[tracing][data]") {
  Mesh a, b;
  if(!load_shared_mesh("vase/A-orig-refined.obj", a) ||
     !load_shared_mesh("vase/B-orig-refined.obj", b))
    return;
  auto images = a.add_property_map<Mesh::Vertex_index, Signpost::Face_location>("v:image").first;
  const auto read = CIT::IO::read_vertex_images(shared_data("vase/AtoB.txt"), a, b, images);
  INFO(read.message);
  REQUIRE(read.ok());
  Signpost t(b);
  REQUIRE(t.error_code() == CIT::OK);
  const double area = t.total_area();
  const std::vector<double> sums = angle_sums(t);
  const double mean_len = mean_edge_length(b);
  std::vector<int> vertex_of(num_vertices(a), -1);
  for(auto v : vertices(a)) {
    const Surface_point p = t.to_surface_point(images[v]);
    vertex_of[v] = t.insert_vertex(p);
    if(p.is_vertex())
      REQUIRE(vertex_of[v] == p.element); // a vertex-to-vertex pair
    else
      REQUIRE(t.location(vertex_of[v]) == p); // stored exactly
  }
  REQUIRE(t.number_of_vertices() ==
          int(num_vertices(b) + num_vertices(a)) - int(read.vertex_pairs.size()));
  require_valid(t);
  t.flip_to_delaunay();
  require_valid(t);
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  const std::vector<double> sums2 = angle_sums(t);
  for(int v = 0; v < int(sums.size()); ++v)
    REQUIRE(sums2[v] == Approx(sums[v]).epsilon(1e-10));
  for(int v = int(sums.size()); v < t.vertex_capacity(); ++v)
    REQUIRE(sums2[v] == Approx(2 * M_PI).epsilon(1e-10));
  // every traced edge lands on its endpoint
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
  Signpost::Edge_traces traces;
  t.trace_all_edges(traces);
  for(int e = 0; e < t.edge_capacity(); ++e) {
    if(!t.is_edge_alive(e))
      continue;
    const int first = traces.offsets[e], last = traces.offsets[e + 1] - 1;
    REQUIRE(last > first);
    REQUIRE(traces.points[first] == t.location(t.source(2 * e)));
    if(!t.location(t.target(2 * e)).is_face())
      REQUIRE(traces.points[last] == t.location(t.target(2 * e)));
    for(int k = first + 1; k < last; ++k)
      REQUIRE(!traces.points[k].is_face());
  }
}

namespace {

// the input faces that hold a point (a vertex's star, an edge's two faces, a face)
std::vector<int> faces_holding(const CIT::internal::Triangulation& I, const Surface_point& p) {
  std::vector<int> faces;
  if(p.is_face())
    faces.push_back(p.element);
  else if(p.is_edge())
    faces = {I.face(2 * p.element), I.face(2 * p.element + 1)};
  else {
    const int h0 = I.vertex_halfedge[p.element];
    int h = h0;
    do {
      faces.push_back(I.face(h));
      h = I.ccw(h);
    } while(h != h0);
  }
  return faces;
}

double distance_3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace

TEST_CASE("straight traces through vertices and along edges of a flat side", "[tracing]") {
  // A box of flat sides (the box sphere's lattice, not projected on the sphere): on a flat
  // side a geodesic is a straight segment, so a trace from a lattice vertex toward another one
  // must end at it. The lattice is symmetric, so many of these segments pass exactly through
  // other vertices or run along edges (the diagonals): ties that the layout's orientation
  // predicate decides. Every trace must give a path of points that lie on the segment, each two
  // consecutive ones in a common face, and end at the expected point; a vertex it passes is a
  // vertex on the segment.
  namespace G = CIT::internal::generators;
  const std::size_t k = 6;
  G::Soup soup = G::box_sphere_soup({{k, k, k}});
  for(auto& p : soup.points) {
    const double m = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    for(double& c : p)
      c /= m;
  }
  Mesh m;
  G::fill_mesh(soup, m);
  Signpost t(m);
  const CIT::internal::Triangulation& I = t.core().input();
  // the vertices of the side x = 1, and those inside it (flat, with the whole star on it)
  std::vector<int> side, inside;
  for(int v = 0; v < t.vertex_capacity(); ++v) {
    const std::array<double, 3> p = t.position(Surface_point::vertex(v));
    if(p[0] != 1.0)
      continue;
    side.push_back(v);
    if(std::abs(p[1]) < 1 && std::abs(p[2]) < 1)
      inside.push_back(v);
  }
  REQUIRE(side.size() == (k + 1) * (k + 1));
  REQUIRE(inside.size() == (k - 1) * (k - 1));
  const auto on_segment = [](const std::array<double, 3>& a, const std::array<double, 3>& b,
                             const std::array<double, 3>& x) {
    // distance from x to the segment [a, b]
    std::array<double, 3> ab, ax;
    for(int i = 0; i < 3; ++i) {
      ab[i] = b[i] - a[i];
      ax[i] = x[i] - a[i];
    }
    const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    const double s = std::clamp((ab[0] * ax[0] + ab[1] * ax[1] + ab[2] * ax[2]) / l2, 0.0, 1.0);
    std::array<double, 3> y;
    for(int i = 0; i < 3; ++i)
      y[i] = a[i] + s * ab[i];
    return distance_3(x, y);
  };
  int traces = 0, through_vertices = 0, vertex_ends = 0;
  double worst_end = 0, worst_off = 0;
  std::vector<Surface_point> path, again;
  for(int u : inside) {
    const std::array<double, 3> pu = t.position(Surface_point::vertex(u));
    REQUIRE(t.core().input().angle_sum(u) == Approx(2 * CGAL_PI).margin(1e-12));
    const int h = t.halfedge_of_vertex(u);
    const std::array<double, 3> ph = t.position(Surface_point::vertex(t.target(h)));
    for(int w : side) {
      if(w == u)
        continue;
      const std::array<double, 3> pw = t.position(Surface_point::vertex(w));
      // the direction toward w in u's polar frame: from h's signpost, counterclockwise around
      // the side's outward normal +x (the y-z plane)
      const double a0 = std::atan2(ph[2] - pu[2], ph[1] - pu[1]);
      const double a1 = std::atan2(pw[2] - pu[2], pw[1] - pu[1]);
      const double angle = t.signpost_angle(h) + (a1 - a0);
      const double length = distance_3(pu, pw);
      for(double fraction : {1.0, 0.5}) {
        std::array<double, 3> target;
        for(int i = 0; i < 3; ++i)
          target[i] = pu[i] + fraction * (pw[i] - pu[i]);
        const Surface_point end =
            t.trace_on_input(Surface_point::vertex(u), angle, fraction * length, &path);
        ++traces;
        INFO("trace from vertex " << u << " toward vertex " << w << ", fraction " << fraction
                                  << ", end " << end.kind << " " << end.element << " ("
                                  << end.coordinates[0] << ", " << end.coordinates[1] << ", "
                                  << end.coordinates[2] << "), " << path.size() << " path points");
        const double end_error = distance_3(t.position(end), target);
        INFO("end error " << end_error);
        worst_end = std::max(worst_end, end_error);
        REQUIRE(end_error <= 1e-11); // rounding over about 10 faces of size 0.3
        if(fraction == 1.0 && end.is_vertex()) {
          REQUIRE(end.element == w);
          ++vertex_ends;
        }
        REQUIRE(path.size() >= 2);
        for(std::size_t i = 0; i < path.size(); ++i) {
          const double off = on_segment(pu, target, t.position(path[i]));
          worst_off = std::max(worst_off, off);
          REQUIRE(off <= 1e-11);
          if(i > 0 && i + 1 < path.size() && path[i].is_vertex())
            ++through_vertices;
          if(i == 0)
            continue;
          const std::vector<int> f0 = faces_holding(I, path[i - 1]), f1 = faces_holding(I, path[i]);
          bool common = false;
          for(int f : f0)
            common = common || std::find(f1.begin(), f1.end(), f) != f1.end();
          REQUIRE(common);
        }
        // the same trace again gives the same path
        const Surface_point end2 =
            t.trace_on_input(Surface_point::vertex(u), angle, fraction * length, &again);
        REQUIRE(end2 == end);
        REQUIRE(again.size() == path.size());
      }
    }
  }
  // the lattice's symmetry gives exact passes through vertices
  CHECK(through_vertices > 0);
  CHECK(vertex_ends > 0);
  WARN("flat-side traces: " << traces << " traces, " << through_vertices
                            << " passes through vertices, " << vertex_ends
                            << " ending exactly on the target vertex, worst end error " << worst_end
                            << ", worst distance from the segment " << worst_off);
}
