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
