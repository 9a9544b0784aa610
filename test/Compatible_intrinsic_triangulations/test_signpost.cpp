// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_utils.h"

using namespace cit_test;

// every member compiles
template class CGAL::Compatible_intrinsic_triangulations::Signpost_intrinsic_triangulation_3<Mesh>;

namespace {

void check_initial(const Mesh& m) {
  Signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  REQUIRE(t.number_of_vertices() == int(num_vertices(m)));
  REQUIRE(t.number_of_faces() == int(num_faces(m)));
  require_valid(t);
  for(int e = 0; e < t.edge_capacity(); ++e)
    REQUIRE(t.is_original_edge(e));
  REQUIRE(max_trace_error(t) <= 1e-12 * mean_edge_length(m));
}

void delaunay_invariants(Signpost& t, double mean_len) {
  const double area = t.total_area();
  const std::vector<double> sums = angle_sums(t);
  const int flips = t.flip_to_delaunay();
  INFO("flips: " << flips);
  require_valid(t);
  for(int e = 0; e < t.edge_capacity(); ++e)
    if(t.is_edge_alive(e) && t.core().is_combinatorially_flippable(e))
      REQUIRE(t.is_delaunay(e));
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  const std::vector<double> sums2 = angle_sums(t);
  for(int v = 0; v < t.vertex_capacity(); ++v)
    if(t.is_vertex_alive(v))
      REQUIRE(sums2[v] == Approx(sums[v]).epsilon(1e-10));
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
}

} // namespace

TEST_CASE("construction on generated meshes", "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 3);
  check_initial(m);
  CIT::make_torus(m, 1.0, 0.35, 24, 12, 0.5);
  check_initial(m);
  CIT::make_sliver_mesh(m, 400, 7);
  check_initial(m);
}

TEST_CASE("Delaunay flipping keeps area and angle sums", "[signpost]") {
  Mesh m;
  SECTION("sliver mesh") { CIT::make_sliver_mesh(m, 800, 3); }
  SECTION("torus") { CIT::make_torus(m, 1.0, 0.3, 40, 8, 3.0); }
  Signpost t(m);
  delaunay_invariants(t, mean_edge_length(m));
}

TEST_CASE("Delaunay flipping on shared meshes", "[signpost][data]") {
  Mesh m;
  SECTION("vase B") {
    if(!load_shared_mesh("vase/B-orig-refined.obj", m))
      return;
  }
  SECTION("shrec 381") {
    if(!load_shared_mesh("shrec/381.off", m))
      return;
  }
  Signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  delaunay_invariants(t, mean_edge_length(m));
}

TEST_CASE("random insertions, flips and removals", "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 2);
  Signpost t(m);
  const double area = t.total_area();
  const double mean_len = mean_edge_length(m);
  std::mt19937 gen(42);
  std::vector<int> inserted;
  for(int i = 0; i < 300; ++i) {
    const Surface_point p = random_face_point(gen, int(num_faces(m)));
    const int v = t.insert_vertex(p);
    REQUIRE(!t.is_original_vertex(v));
    inserted.push_back(v);
    REQUIRE(t.core().distance(t.location(v), p) <= 1e-9 * mean_len);
    require_valid(t);
  }
  require_valid(t);
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
  t.flip_to_delaunay();
  require_valid(t);
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
  for(int v : inserted)
    REQUIRE(t.remove_vertex(v) == CIT::OK);
  require_valid(t);
  REQUIRE(t.number_of_vertices() == int(num_vertices(m)));
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
}

TEST_CASE("1000 random face and edge points inserted then removed", "[signpost]") {
  Mesh m;
  CIT::make_torus(m, 1.0, 0.4, 30, 14, 0.7);
  Signpost t(m);
  const double area = t.total_area();
  const double mean_len = mean_edge_length(m);
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> ed(0, int(num_edges(m)) - 1);
  std::uniform_real_distribution<double> ud(0.05, 0.95);
  std::vector<int> inserted;
  for(int i = 0; i < 1000; ++i) {
    Surface_point p;
    if(i % 2 == 0)
      p = random_face_point(gen, int(num_faces(m)));
    else
      p = Surface_point::edge(ed(gen), ud(gen));
    const int v = t.insert_vertex(p);
    if(t.is_original_vertex(v))
      continue;
    if(std::find(inserted.begin(), inserted.end(), v) != inserted.end())
      continue; // the same point twice
    inserted.push_back(v);
    if(p.is_edge() && t.location(v).is_edge()) {
      // a point on a preserved input edge is stored exactly
      REQUIRE(t.location(v) == p);
    }
    REQUIRE(t.core().distance(t.location(v), p) <= 1e-9 * mean_len);
    require_valid(t);
  }
  require_valid(t);
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
  std::shuffle(inserted.begin(), inserted.end(), gen);
  int k = 0;
  for(int v : inserted) {
    REQUIRE(t.remove_vertex(v) == CIT::OK);
    ++k;
    require_valid(t);
  }
  require_valid(t);
  REQUIRE(t.number_of_vertices() == int(num_vertices(m)));
  for(int v = 0; v < t.vertex_capacity(); ++v)
    if(t.is_vertex_alive(v))
      REQUIRE(t.is_original_vertex(v));
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
}

TEST_CASE("flipping an edge twice restores lengths and signposts", "[signpost]") {
  Mesh m;
  int min_well_conditioned = 0;
  SECTION("sliver mesh") { CIT::make_sliver_mesh(m, 300, 11); }
  SECTION("torus") {
    CIT::make_torus(m, 1.0, 0.4, 24, 12);
    min_well_conditioned = 50;
  }
  Signpost t(m);
  std::mt19937 gen(5);
  for(int i = 0; i < 40; ++i)
    t.insert_vertex(random_face_point(gen, int(num_faces(m))));
  int tested = 0, well_conditioned = 0;
  for(int e = 0; e < t.edge_capacity(); ++e) {
    if(!t.is_edge_alive(e) || !t.is_flippable(e))
      continue;
    const int a = t.source(2 * e), b = t.target(2 * e);
    const double len = t.edge_length(e);
    const double phi_ab = t.signpost_angle(2 * e), phi_ba = t.signpost_angle(2 * e + 1);
    auto diamond_min_angle = [&]() {
      double m = 180;
      for(int h : {2 * e, 2 * e + 1})
        for(int g : {h, t.next(h), t.prev(h)})
          m = std::min(m, t.corner_angle(g) * 180 / M_PI);
      return m;
    };
    double min_angle_deg = diamond_min_angle();
    REQUIRE(t.flip_edge(e) == CIT::OK);
    min_angle_deg = std::min(min_angle_deg, diamond_min_angle());
    require_valid(t);
    REQUIRE(t.flip_edge(e) == CIT::OK);
    require_valid(t);
    // round-off grows with the ill-conditioning of the diamond: 1e-12 is required for diamonds
    // whose triangles (before and after the flip) have no angle below five degrees
    const double rel = std::abs(t.edge_length(e) - len) / len;
    INFO("edge " << e << " relative change " << rel << " min angle " << min_angle_deg);
    REQUIRE(rel <= (min_angle_deg >= 5.0 ? 1e-12 : 1e-9));
    const int h_ab = t.source(2 * e) == a ? 2 * e : 2 * e + 1;
    REQUIRE(t.source(h_ab) == a);
    REQUIRE(t.target(h_ab) == b);
    const double tol = min_angle_deg >= 5.0 ? 1e-12 : 1e-9;
    INFO("signpost changes " << angle_difference(t.signpost_angle(h_ab), phi_ab, t.angle_sum(a))
                             << " "
                             << angle_difference(t.signpost_angle(h_ab ^ 1), phi_ba,
                                                 t.angle_sum(b)));
    REQUIRE(angle_difference(t.signpost_angle(h_ab), phi_ab, t.angle_sum(a)) <= tol);
    REQUIRE(angle_difference(t.signpost_angle(h_ab ^ 1), phi_ba, t.angle_sum(b)) <= tol);
    well_conditioned += min_angle_deg >= 5.0;
    ++tested;
  }
  REQUIRE(tested > 100);
  REQUIRE(well_conditioned >= min_well_conditioned);
}

TEST_CASE("collapse then split round trip", "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 2);
  Signpost t(m);
  const double area = t.total_area();
  const double mean_len = mean_edge_length(m);
  int rounds = 0;
  for(int f = 0; f < 40; ++f) {
    // a vertex near corner 0 of face f
    const int v = t.insert_vertex(Surface_point::face(f, 0.8, 0.1, 0.1));
    require_valid(t);
    const int u = t.source(t.halfedge_of_face(f)); // original corner
    // the intrinsic halfedge u -> v
    int h = t.halfedge_of_vertex(u), h0 = h;
    while(t.target(h) != v) {
      h = t.next_around_source(h);
      REQUIRE(h != h0);
    }
    const int nv = t.number_of_vertices();
    REQUIRE(t.collapse_edge(h, true) == CIT::OK);
    REQUIRE(t.collapse_edge(h) == CIT::OK);
    require_valid(t);
    REQUIRE(t.number_of_vertices() == nv - 1);
    REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
    // split u again: between two consecutive spokes, toward their bisector
    const int s0 = t.halfedge_of_vertex(u);
    const int s1 = t.next_around_source(s0);
    const double a0 = t.signpost_angle(s0) * 2 * M_PI / t.angle_sum(u);
    double a1 = t.signpost_angle(s1) * 2 * M_PI / t.angle_sum(u);
    if(a1 < a0)
      a1 += 2 * M_PI;
    const double ab = 0.5 * (a0 + a1);
    const double r = 0.2 * std::min(t.edge_length(t.edge(s0)), t.edge_length(t.edge(s1))) *
                     std::sin(0.5 * (a1 - a0) * t.angle_sum(u) / (2 * M_PI));
    const std::array<double, 2> dd = {{r * std::cos(ab), r * std::sin(ab)}};
    CIT::Error_code ec = CIT::OK;
    const int hn = t.split_vertex(s0, s1, dd, &ec);
    INFO(CIT::get_error_message(ec));
    REQUIRE(hn != Signpost::null_index());
    require_valid(t);
    REQUIRE(t.number_of_vertices() == nv);
    REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
    REQUIRE(t.edge_length(t.edge(hn)) == Approx(r).epsilon(1e-12));
    REQUIRE(t.core().signpost_error(t.edge(hn)) <= 1e-9 * mean_len);
    const int n = t.target(hn);
    REQUIRE(t.degree(n) == 3);
    // and collapse it back
    REQUIRE(t.collapse_edge(hn) == CIT::OK);
    require_valid(t);
    REQUIRE(t.number_of_vertices() == nv - 1);
    ++rounds;
  }
  REQUIRE(rounds == 40);
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
}

TEST_CASE("relocating inserted vertices", "[signpost]") {
  Mesh m;
  CIT::make_torus(m, 1.0, 0.4, 20, 10);
  Signpost t(m);
  const double area = t.total_area();
  const double mean_len = mean_edge_length(m);
  std::mt19937 gen(3);
  std::vector<int> vs;
  for(int i = 0; i < 50; ++i)
    vs.push_back(t.insert_vertex(random_face_point(gen, int(num_faces(m)))));
  t.flip_to_delaunay();
  int moved = 0;
  for(int v : vs) {
    // move v a little into one of its faces
    const int h = t.halfedge_of_vertex(v);
    const int f = t.face(h);
    std::array<double, 3> b{{0.1, 0.1, 0.1}};
    // weight 0.8 at v's corner
    const int r = t.halfedge_of_face(f);
    const int corner = r == h ? 0 : (t.next(r) == h ? 1 : 2);
    b[corner] = 0.8;
    const Surface_point p = Surface_point::face(f, b[0], b[1], b[2]);
    const Surface_point p_in = t.equivalent_point_on_input(p);
    if(t.relocate_vertex(v, p) == CIT::OK) {
      ++moved;
      require_valid(t);
      REQUIRE(t.core().distance(t.location(v), p_in) <= 1e-8 * mean_len);
    }
  }
  REQUIRE(moved > 40);
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-9));
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
}

TEST_CASE("originality queries", "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 2);
  Signpost t(m);
  for(int E = 0; E < int(num_edges(m)); ++E)
    REQUIRE(t.is_input_edge_preserved(E));
  // split input edge 0 at t = 0.3: the two halves are partially original
  const int v = t.insert_vertex(Surface_point::edge(0, 0.3));
  REQUIRE(t.location(v) == Surface_point::edge(0, 0.3));
  REQUIRE(!t.is_input_edge_preserved(0));
  const std::optional<Surface_point> q = t.preserved_input_edge_point(0, 0.6);
  REQUIRE(q);
  REQUIRE(q->is_edge());
  const std::optional<CIT::Input_edge_segment> seg = t.partially_original_segment(q->element);
  REQUIRE(seg);
  REQUIRE(seg->input_edge == 0);
  REQUIRE(t.equivalent_point_on_input(*q) == Surface_point::edge(0, 0.6));
  // the point maps back onto the intrinsic edge
  REQUIRE(t.equivalent_point_on_intrinsic(Surface_point::edge(0, 0.6)) == *q);
  // flipping one half away makes that part not preserved
  const int e = q->element;
  if(t.flip_edge(e) == CIT::OK) {
    REQUIRE(!t.preserved_input_edge_point(0, 0.6));
    REQUIRE(!t.is_original_edge(e));
  }
  require_valid(t);
}

TEST_CASE("bad input meshes are rejected with an error", "[signpost]") {
  typedef Mesh::Vertex_index V;
  SECTION("open mesh") {
    Mesh m;
    V a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 0, 0)),
      c = m.add_vertex(K::Point_3(0, 1, 0));
    m.add_face(a, b, c);
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_NOT_CLOSED);
  }
  SECTION("a face removed with the low-level remove_face(), its halfedges kept") {
    // the halfedges still name the removed face: reported, not read out of bounds
    Mesh m;
    CIT::make_icosphere(m, 1);
    m.remove_face(*faces(m).begin());
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_INVALID_COMBINATORICS);
  }
  SECTION("empty mesh") {
    Mesh m;
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_EMPTY_MESH);
  }
  SECTION("non-triangle face") {
    Mesh m;
    // a cube with quad faces
    std::vector<V> v;
    for(int i = 0; i < 8; ++i)
      v.push_back(m.add_vertex(K::Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
    m.add_face(v[0], v[2], v[3], v[1]);
    m.add_face(v[4], v[5], v[7], v[6]);
    m.add_face(v[0], v[1], v[5], v[4]);
    m.add_face(v[2], v[6], v[7], v[3]);
    m.add_face(v[0], v[4], v[6], v[2]);
    m.add_face(v[1], v[3], v[7], v[5]);
    REQUIRE(CGAL::is_closed(m));
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_NOT_TRIANGLE_MESH);
  }
  SECTION("degenerate face") {
    Mesh m;
    CIT::make_icosphere(m, 1);
    // move vertex 0 onto the midpoint of the other two corners of one of its faces
    const V v0(0);
    const auto h = halfedge(v0, m); // incoming to v0
    const V a = source(h, m), w = target(next(h, m), m);
    m.point(v0) = CGAL::midpoint(m.point(a), m.point(w));
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_DEGENERATE_FACE);
  }
  SECTION("non-finite coordinate") {
    Mesh m;
    CIT::make_icosphere(m, 1);
    m.point(V(3)) = K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_NON_FINITE_POINT);
  }
  SECTION("non-manifold vertex") {
    // two tetrahedra sharing one vertex
    Mesh m;
    V o = m.add_vertex(K::Point_3(0, 0, 0));
    for(int s : {1, -1}) {
      V a = m.add_vertex(K::Point_3(s, 0, 0)), b = m.add_vertex(K::Point_3(s, s, 0)),
        c = m.add_vertex(K::Point_3(s, 0, s));
      std::array<V, 4> q{{o, a, b, c}};
      // consistently oriented tetrahedron (orientation irrelevant for the test)
      m.add_face(q[0], q[2], q[1]);
      m.add_face(q[0], q[1], q[3]);
      m.add_face(q[0], q[3], q[2]);
      m.add_face(q[1], q[2], q[3]);
    }
    Signpost t(m);
    INFO(CIT::get_error_message(t.error_code()));
    // Surface_mesh::add_face() refuses some of the faces at the shared vertex, which leaves
    // holes: "not closed" here; a face graph that holds such a vertex gets ERROR_NON_MANIFOLD
    REQUIRE(t.error_code() != CIT::OK);
  }
  // a closed tetrahedron (o, a, b, c), consistently oriented
  auto add_tetrahedron = [](Mesh& m, const std::array<K::Point_3, 4>& p) {
    std::array<V, 4> q;
    for(int i = 0; i < 4; ++i)
      q[i] = m.add_vertex(p[i]);
    m.add_face(q[0], q[2], q[1]);
    m.add_face(q[0], q[1], q[3]);
    m.add_face(q[0], q[3], q[2]);
    m.add_face(q[1], q[2], q[3]);
  };
  SECTION("two connected components: a torus and a tetrahedron") {
    Mesh m;
    CIT::make_torus(m, 1.0, 0.4, 12, 8);
    add_tetrahedron(
        m, {{K::Point_3(3, 0, 0), K::Point_3(4, 0, 0), K::Point_3(3, 1, 0), K::Point_3(3, 0, 1)}});
    REQUIRE(CGAL::is_closed(m));
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_DISCONNECTED_MESH);
  }
  SECTION("duplicate vertices: an edge of zero length") {
    Mesh m;
    CIT::make_icosphere(m, 1);
    const V v0(0);
    m.point(v0) = m.point(source(halfedge(v0, m), m));
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_DUPLICATE_VERTEX);
  }
  SECTION("a face not collinear, but too flat for double lengths") {
    // corners (0,0,0), (1,0,0), (0.5,1e-17,0): not collinear (exactly), but the two short
    // sides round to 0.5 each, so that the lengths are 1, 0.5, 0.5
    Mesh m;
    add_tetrahedron(m, {{K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0.5, 1e-17, 0),
                         K::Point_3(0.5, 0.3, 1)}});
    Signpost t(m);
    REQUIRE(t.error_code() == CIT::ERROR_DEGENERATE_EDGE_LENGTHS);
  }
}

TEST_CASE("insertions that would break the strict triangle inequality change nothing",
          "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 1);
  Signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  const int vertices = t.number_of_vertices();
  // in double precision at a corner of the face, or on an end of the edge
  REQUIRE(t.insert_vertex_in_face(0, {{1, 1e-300, 1e-300}}) == -1);
  REQUIRE(t.insert_vertex_on_edge(0, 1e-300) == -1);
  // (not at the other end: 1 - 1e-17 rounds to 1, outside the precondition 0 < s < 1, and the
  // insertion at the last double below 1 gives valid triangles)
  REQUIRE(t.number_of_vertices() == vertices);
  require_valid(t);
  // on an edge of the face in double precision: refused in the face
  REQUIRE(t.insert_vertex_in_face(0, {{0.5, 0.5, 1e-300}}) == -1);
  REQUIRE(t.number_of_vertices() == vertices);
  // a little further inside, the insertions go through with valid triangles
  for(double eps : {1e-6, 1e-9, 1e-12}) {
    const int f = 0;
    const int v = t.insert_vertex_in_face(f, {{1, eps, eps}});
    INFO("eps " << eps);
    if(v == -1)
      continue; // refused: nothing changed, checked below
    REQUIRE(t.is_vertex_alive(v));
  }
  require_valid(t);
}

TEST_CASE("signpost error measurement and correction", "[signpost]") {
  Mesh m;
  CIT::make_torus(m, 1.0, 0.4, 24, 12, 0.3);
  Signpost t(m);
  const double mean_len = mean_edge_length(m);
  std::mt19937 gen(21);
  for(int i = 0; i < 300; ++i)
    t.insert_vertex(random_face_point(gen, int(num_faces(m))));
  t.flip_to_delaunay();
  REQUIRE(t.max_signpost_error() <= 1e-9 * mean_len);
  // perturb every signpost and length slightly: traces now miss their targets
  CIT::internal::Triangulation& T = t.core().intrinsic_data_for_testing();
  std::uniform_real_distribution<double> noise(-1e-6, 1e-6);
  for(int h = 0; h < T.halfedges_capacity(); ++h)
    if(T.next_halfedge[h] != -1)
      T.signpost[h] =
          CIT::internal::standardize_angle(T.signpost[h] + noise(gen), T.angle_sum(T.source(h)));
  for(int e = 0; e < T.edges_capacity(); ++e)
    if(T.edge_alive(e))
      T.edge_length[e] *= 1 + noise(gen);
  const double before = t.max_signpost_error();
  REQUIRE(before > 1e-8 * mean_len);
  const int corrected = t.correct_signposts(1e-12 * mean_len);
  REQUIRE(corrected > 0);
  const double after = t.max_signpost_error();
  INFO("max signpost error before " << before << " after " << after);
  REQUIRE(after <= 1e-10 * mean_len);
  REQUIRE(after < 1e-3 * before);
  // edges along input edges got their exact lengths
  for(int e = 0; e < t.edge_capacity(); ++e)
    if(t.is_edge_alive(e))
      if(const auto seg = t.partially_original_segment(e)) {
        const double len = std::abs(seg->t_target - seg->t_source) *
                           std::sqrt(CGAL::to_double(CGAL::squared_distance(
                               m.point(source(Mesh::Edge_index(seg->input_edge), m)),
                               m.point(target(Mesh::Edge_index(seg->input_edge), m)))));
        REQUIRE(t.edge_length(e) == Approx(len).epsilon(1e-12));
      }
}

TEST_CASE("a surface mesh with removed elements uses iteration-order indices", "[signpost]") {
  Mesh m;
  CIT::make_icosphere(m, 1);
  // add and remove a disconnected tetrahedron: its slots stay as garbage
  typedef Mesh::Vertex_index V;
  V a = m.add_vertex(K::Point_3(5, 0, 0)), b = m.add_vertex(K::Point_3(6, 0, 0)),
    c = m.add_vertex(K::Point_3(5, 1, 0)), d = m.add_vertex(K::Point_3(5, 0, 1));
  std::vector<Mesh::Face_index> fs = {m.add_face(a, c, b), m.add_face(a, b, d), m.add_face(a, d, c),
                                      m.add_face(b, c, d)};
  // remove the first icosphere vertex's neighbourhood? keep it simple: remove the tetrahedron
  for(auto f : fs)
    CGAL::Euler::remove_face(halfedge(f, m), m);
  REQUIRE(m.has_garbage());
  Signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  REQUIRE(t.number_of_vertices() == int(m.number_of_vertices()));
  REQUIRE(t.number_of_faces() == int(m.number_of_faces()));
  require_valid(t);
  t.flip_to_delaunay();
  require_valid(t);
}

TEST_CASE("switching the canonical halfedge of edges", "[signpost]") {
  Mesh m;
  CIT::make_torus(m, 1.0, 0.4, 16, 8);
  Signpost t(m);
  std::mt19937 gen(2);
  for(int i = 0; i < 60; ++i)
    t.insert_vertex(random_face_point(gen, int(num_faces(m))));
  t.flip_to_delaunay();
  const double mean_len = mean_edge_length(m);
  for(int e = 0; e < t.edge_capacity(); e += 3) {
    if(!t.is_edge_alive(e))
      continue;
    const int a = t.source(2 * e), b = t.target(2 * e);
    const double phi_ab = t.signpost_angle(2 * e), phi_ba = t.signpost_angle(2 * e + 1);
    const int fa = t.face(2 * e), fb = t.face(2 * e + 1);
    t.switch_halfedge_sides(e);
    require_valid(t);
    REQUIRE(t.source(2 * e) == b);
    REQUIRE(t.target(2 * e) == a);
    REQUIRE(t.signpost_angle(2 * e) == phi_ba);
    REQUIRE(t.signpost_angle(2 * e + 1) == phi_ab);
    REQUIRE(t.face(2 * e) == fb);
    REQUIRE(t.face(2 * e + 1) == fa);
  }
  REQUIRE(max_trace_error(t) <= 1e-8 * mean_len);
  REQUIRE(t.flip_to_delaunay() == 0);
}
