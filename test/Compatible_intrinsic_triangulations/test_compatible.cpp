// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <unordered_map>

using namespace cit_test;

namespace {

/// moves every image of `img` to a random point of its face (weights uniform in [0.01, 1],
/// normalized): the two maps of a pair then contradict each other locally
void scramble_in_faces(const Mesh& m,
                       Mesh::Property_map<Mesh::Vertex_index, Cit::Face_location>& img,
                       unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.01, 1);
  for(auto v : vertices(m)) {
    std::array<double, 3> w{{u(gen), u(gen), u(gen)}};
    const double s = w[0] + w[1] + w[2];
    img[v].second = {{w[0] / s, w[1] / s, w[2] / s}};
  }
}

} // namespace

TEST_CASE("vase: a CIT from the reference's vertex images", "[compatible][data]") {
  Mesh a, b;
  if(!load_shared_mesh("vase/A-orig-refined.obj", a) ||
     !load_shared_mesh("vase/B-orig-refined.obj", b))
    return;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/AtoB.txt"), a, b, a_img).ok());
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/BtoA.txt"), b, a, b_img).ok());
  Cit cit(a, b);
  REQUIRE(cit.error_code() == CIT::OK);
  const CIT::Error_code ec = cit.initialize(a_img, b_img);
  const auto& st = cit.statistics();
  INFO("message: " << cit.message() << "; incompatible " << cit.number_of_incompatible_edges()
                   << "; merges " << st.nearby_merges << " simple " << st.simple_flips << " co "
                   << st.simple_co_flips << " fc " << st.flip_compatible << " double "
                   << st.double_flips << " rounds " << st.ftc_rounds << " splits " << st.splits
                   << " total s " << st.seconds_total);
  REQUIRE(ec == CIT::OK);
  std::ostringstream os;
  const bool valid = cit.is_valid(a_img, b_img, &os);
  INFO(os.str());
  REQUIRE(valid);
  REQUIRE(cit.energy() >= 4.0);
  WARN("vase CIT: " << cit.triangulation(0).number_of_vertices() << " vertices, energy "
                    << cit.energy() << ", min angle " << cit.minimum_angle() * 180 / M_PI
                    << " deg, moved " << cit.number_of_moved_vertices(0) << "/"
                    << cit.number_of_moved_vertices(1) << ", merges " << st.nearby_merges
                    << ", FTC flips simple " << st.simple_flips << " co " << st.simple_co_flips
                    << " compatible " << st.flip_compatible << " double " << st.double_flips
                    << ", rounds " << st.ftc_rounds << ", splits " << st.splits
                    << ", min-angle flips " << st.min_angle_flips << ", build " << st.seconds_total
                    << " s");
}

namespace {

template <class MakePair>
void build_demo_cit(MakePair make,
                    const CIT::Demo_pair_options& options,
                    bool fix_anchors = false) {
  Mesh a, b;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  make(a, b, a_img, b_img, options);
  Cit cit(a, b);
  REQUIRE(cit.error_code() == CIT::OK);
  CIT::Initialization_options io;
  io.fix_anchors = fix_anchors;
  const CIT::Error_code ec = cit.initialize(a_img, b_img, io);
  INFO("message: " << cit.message());
  REQUIRE(ec == CIT::OK);
  std::ostringstream os;
  const bool valid = cit.is_valid(a_img, b_img, &os);
  INFO(os.str());
  REQUIRE(valid);
  REQUIRE(cit.energy() >= 4.0 - 1e-9);
  REQUIRE(cit.triangulation(0).number_of_vertices() == cit.triangulation(1).number_of_vertices());
  // current images: at the given image unless moved
  for(auto v : vertices(a))
    if(!cit.core().moved[0][v]) {
      const Cit::Face_location now = cit.current_image(0, int(v));
      const auto p = cit.triangulation(1).position(cit.triangulation(1).to_surface_point(now));
      const auto q = cit.triangulation(1).position(cit.triangulation(1).to_surface_point(a_img[v]));
      REQUIRE(std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) <= 1e-9);
    }
  // every intrinsic vertex is the same input vertex on both sides
  for(int v = 0; v < cit.triangulation(0).vertex_capacity(); ++v)
    if(cit.triangulation(0).is_vertex_alive(v))
      REQUIRE(cit.input_vertex_of(0, v) == cit.input_vertex_of(1, cit.corresponding_vertex(0, v)));
}

} // namespace

TEST_CASE("CITs of generated pairs", "[compatible]") {
  CIT::Demo_pair_options o;
  o.target_faces = 1500;
  SECTION("genus 0") {
    build_demo_cit([](auto&... x) { return CIT::make_demo_pair_genus0(x...); }, o);
  }
  SECTION("genus 1") {
    build_demo_cit([](auto&... x) { return CIT::make_demo_pair_genus1(x...); }, o);
  }
  SECTION("genus 0, equal vertex counts") {
    o.equal_vertex_counts = true;
    build_demo_cit([](auto&... x) { return CIT::make_demo_pair_genus0(x...); }, o);
  }
  SECTION("genus 1, equal vertex counts, vertex-to-vertex images, anchors") {
    o.equal_vertex_counts = true;
    o.offset_parameters = false;
    build_demo_cit([](auto&... x) { return CIT::make_demo_pair_genus1(x...); }, o, true);
  }
}

TEST_CASE("anisotropic maps build through flips toward the other model's Delaunay triangulation",
          "[compatible]") {
  // B is A's surface stretched `stretch` times along x and compressed as much along y: the two
  // models' own Delaunay triangulations of the same points differ almost everywhere, which the
  // paper's construction (and the patch repair) leaves incompatible
  struct Case
  {
    int genus;
    double stretch;
  };
  for(const Case c : {Case{1, 4}, Case{0, 6}}) {
    INFO("genus " << c.genus << ", stretch " << c.stretch);
    Pair p;
    make_generated_pair(p, 3000, c.genus);
    for(auto v : vertices(p.b)) {
      const K::Point_3 q = p.b.point(v);
      p.b.point(v) = K::Point_3(c.stretch * q.x(), q.y() / c.stretch, q.z());
    }
    CIT::Initialization_options paper;
    paper.flip_toward_other_metric = false;
    paper.patch_repair_rounds = 0;
    Cit without(p.a, p.b);
    REQUIRE(without.initialize(p.a_img, p.b_img, paper) == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY);
    CHECK(without.statistics().other_metric_flips == 0);
    if(c.genus == 1) { // the patch repair does not resolve it either
      paper.patch_repair_rounds = 4;
      REQUIRE(without.initialize(p.a_img, p.b_img, paper) == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY);
    }

    CIT::Initialization_options options;
    options.patch_repair_rounds = 0; // the flips alone
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img, options) == CIT::OK);
    CHECK(cit.statistics().other_metric_flips > 0);
    require_valid(cit.triangulation(0));
    require_valid(cit.triangulation(1));
    REQUIRE(cit.core().maps_consistent());
    std::ostringstream os;
    const bool valid = cit.is_valid(p.a_img, p.b_img, &os);
    INFO(os.str());
    REQUIRE(valid);
    CHECK(cit.statistics().repaired_images == 0);
    CHECK(std::isfinite(cit.energy()));
    Mesh overlay;
    check_overlay_tiling(cit, p.a, p.b, overlay);
    // deterministic, and the same with two threads
    options.threads = 2;
    Cit again(p.a, p.b);
    REQUIRE(again.initialize(p.a_img, p.b_img, options) == CIT::OK);
    CHECK(again.energy() == cit.energy());
    CHECK(again.statistics().other_metric_flips == cit.statistics().other_metric_flips);
  }
}

TEST_CASE("two threads build the same CIT", "[compatible]") {
  // Initialization_options::threads inserts the images into both models and flips them at once
  CIT::Demo_pair_options o;
  o.target_faces = 1500;
  Mesh a, b;
  auto ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  CIT::make_demo_pair_genus1(a, b, ai, bi, o);
  Cit one(a, b), two(a, b);
  CIT::Initialization_options options;
  REQUIRE(one.initialize(ai, bi, options) == CIT::OK);
  options.threads = 2;
  REQUIRE(two.initialize(ai, bi, options) == CIT::OK);
  CHECK(one.energy() == two.energy());
  const CIT::Initialization_statistics& s1 = one.statistics();
  const CIT::Initialization_statistics& s2 = two.statistics();
  CHECK(s1.insertions == s2.insertions);
  CHECK(s1.delaunay_flips == s2.delaunay_flips);
  CHECK(s1.min_angle_flips == s2.min_angle_flips);
  for(int side = 0; side < 2; ++side) {
    const auto& t1 = one.core().tri[side].intrinsic();
    const auto& t2 = two.core().tri[side].intrinsic();
    REQUIRE(t1.halfedges_capacity() == t2.halfedges_capacity());
    for(int h = 0; h < t1.halfedges_capacity(); ++h) {
      REQUIRE(t1.target(h) == t2.target(h));
      REQUIRE(t1.length(h) == t2.length(h));
    }
  }
  // a failing side reports the same error either way (two images refused as they are, not
  // moved apart)
  auto bad = bi;
  const auto v0 = *b.vertices().begin(), v1 = *std::next(b.vertices().begin());
  put(bad, v1, get(bad, v0));
  options.separate_coinciding_images = false;
  options.threads = 1;
  const CIT::Error_code e1 = one.initialize(ai, bad, options);
  const std::string m1 = one.message();
  options.threads = 2;
  CHECK(two.initialize(ai, bad, options) == e1);
  CHECK(two.message() == m1);
  CHECK(e1 != CIT::OK);
}

TEST_CASE("energy flips lower the energy of the same images", "[compatible]") {
  // Initialization_options::energy_flip_margin: after the max-min-angle flips, corresponding
  // edges are flipped while that lowers the energy of their two faces
  CIT::Demo_pair_options o;
  o.target_faces = 1500;
  const int genus = GENERATE(0, 1);
  INFO("genus " << genus);
  Mesh a, b;
  auto ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  if(genus == 0)
    CIT::make_demo_pair_genus0(a, b, ai, bi, o);
  else
    CIT::make_demo_pair_genus1(a, b, ai, bi, o);
  Cit paper(a, b), flipped(a, b);
  REQUIRE(paper.initialize(ai, bi) == CIT::OK);
  REQUIRE(paper.statistics().energy_flips == 0);
  CIT::Initialization_options options;
  options.energy_flip_margin = 1e-9;
  REQUIRE(flipped.initialize(ai, bi, options) == CIT::OK);
  std::ostringstream why;
  const bool valid = flipped.is_valid(ai, bi, &why);
  INFO(why.str());
  REQUIRE(valid);
  const CIT::Initialization_statistics& s = flipped.statistics();
  WARN("genus " << genus << ": energy " << paper.energy() << " -> " << flipped.energy() << " with "
                << s.energy_flips << " energy flips");
  // the same pipeline up to the energy flips, each of which lowers the energy
  CHECK(s.min_angle_flips == paper.statistics().min_angle_flips);
  REQUIRE(s.energy_flips > 0);
  REQUIRE(flipped.energy() < paper.energy());
  // a second pass finds nothing to flip: no flippable edge lowers its faces' energy further
  Cit again = flipped;
  again.core().flip_to_lower_energy(1e-9);
  CHECK(again.statistics().energy_flips == s.energy_flips);
  // deterministic: the same images give the same CIT, with one or two threads
  Cit two(a, b);
  options.threads = 2;
  REQUIRE(two.initialize(ai, bi, options) == CIT::OK);
  CHECK(two.energy() == flipped.energy());
  CHECK(two.statistics().energy_flips == s.energy_flips);
  // the vertices and the overlay are those of a CIT: the map is still a bijection
  REQUIRE(flipped.overlay_status() == CIT::OK);
}

TEST_CASE("the energy of the identity map is 4", "[compatible]") {
  Mesh a, b;
  CIT::make_sliver_mesh(a, 120, 3);
  b = a;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  set_identity_images(a, b, a_img, b_img);
  Cit cit(a, b);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  REQUIRE(cit.initialize(a_img, b_img, io) == CIT::OK);
  REQUIRE(cit.energy() == Approx(4.0).epsilon(1e-12));
  for(int v = 0; v < cit.triangulation(0).vertex_capacity(); ++v)
    REQUIRE(cit.vertex_kind(0, v) == Cit::ANCHOR);
}

TEST_CASE("CIT input errors", "[compatible]") {
  Mesh a, b;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  CIT::Demo_pair_options o;
  o.target_faces = 600;
  CIT::make_demo_pair_genus1(a, b, a_img, b_img, o);
  SECTION("genus mismatch") {
    Mesh s;
    CIT::make_icosphere(s, 2);
    Cit cit(a, s);
    REQUIRE(cit.error_code() == CIT::ERROR_GENUS_MISMATCH);
    REQUIRE(cit.initialize(a_img, b_img) == CIT::ERROR_GENUS_MISMATCH);
  }
  SECTION("a vertex-to-vertex image that is not mutual") {
    // A's vertex 0 onto B's vertex 0, but B's vertex 0 keeps its face image
    a_img[*vertices(a).begin()] = vertex_location(b, *vertices(b).begin());
    Cit cit(a, b);
    const CIT::Error_code ec = cit.initialize(a_img, b_img);
    INFO(cit.message());
    REQUIRE(ec == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
    REQUIRE(!cit.message().empty());
  }
  SECTION("two vertices with the same image") {
    auto it = vertices(a).begin();
    const auto v0 = *it++;
    const auto v1 = *it;
    a_img[v1] = a_img[v0];
    // as in the reference: refused
    CIT::Initialization_options strict;
    strict.separate_coinciding_images = false;
    Cit refused(a, b);
    REQUIRE(refused.initialize(a_img, b_img, strict) == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
    // by default the second image moves apart, toward the centroid of its face, and the
    // construction (with its patch repair) goes on from there
    Cit cit(a, b);
    const CIT::Error_code ec = cit.initialize(a_img, b_img);
    INFO(cit.message());
    REQUIRE(ec == CIT::OK);
    CHECK(cit.statistics().separated_images == 1);
    const Cit::Face_location l0 = cit.built_image(0, 0), l1 = cit.built_image(0, 1);
    CHECK((l0.first != l1.first || l0.second != l1.second));
    // valid for the images it was built from, which build it again without moving anything
    auto a_built = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:built").first;
    auto b_built = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:built").first;
    int i = 0;
    for(auto v : vertices(a))
      a_built[v] = cit.built_image(0, i++);
    i = 0;
    for(auto v : vertices(b))
      b_built[v] = cit.built_image(1, i++);
    std::ostringstream why;
    REQUIRE(cit.is_valid(a_built, b_built, &why));
    Cit again(a, b);
    REQUIRE(again.initialize(a_built, b_built) == CIT::OK);
    CHECK(again.statistics().separated_images == 0);
    CHECK(again.energy() == cit.energy());
  }
  SECTION("an image that is not a location on the other mesh") {
    const auto v0 = *vertices(a).begin();
    const Cit::Face_location good = a_img[v0];
    const std::vector<Cit::Face_location> bad = {
        {Mesh::Face_index(), good.second}, // the null face
        {Mesh::Face_index(std::uint32_t((std::max)(num_faces(a), num_faces(b)) + 7)),
         good.second},                    // no such face
        {good.first, {{-0.5, 1.0, 0.5}}}, // a negative weight
        {good.first, {{0.0, 0.0, 0.0}}},  // weights summing to zero
        {good.first, {{std::numeric_limits<double>::quiet_NaN(), 0.5, 0.5}}},
        {good.first, {{std::numeric_limits<double>::infinity(), 0.5, 0.5}}}};
    for(const Cit::Face_location& loc : bad) {
      a_img[v0] = loc;
      Cit cit(a, b);
      const CIT::Error_code ec = cit.initialize(a_img, b_img);
      INFO(cit.message());
      REQUIRE(ec == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
      CHECK(cit.message().find("vertex 0 of A is not a location on B") != std::string::npos);
      CHECK(!cit.is_compatible());
      CHECK(cit.overlay_status() == CIT::ERROR_NOT_COMPATIBLE);
    }
    // a valid CIT refuses to map a point of B that is not a location, and maps the given one
    a_img[v0] = good;
    Cit cit(a, b);
    REQUIRE(cit.initialize(a_img, b_img) == CIT::OK);
    for(const Cit::Face_location& loc : bad)
      CHECK(!cit.map_to_a(loc));
    CHECK(cit.map_to_a(good));
  }
}

TEST_CASE("a failed CIT describes what is left", "[compatible]") {
  // images scrambled inside their faces: the two maps contradict each other locally
  Mesh a, b;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  CIT::Demo_pair_options o;
  o.target_faces = 2000;
  CIT::make_demo_pair_genus1(a, b, a_img, b_img, o);
  scramble_in_faces(a, a_img, 1);
  Cit cit(a, b);
  const CIT::Error_code ec = cit.initialize(a_img, b_img);
  if(ec == CIT::OK) {
    REQUIRE(cit.is_valid(a_img, b_img));
  } else {
    REQUIRE(ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY);
    REQUIRE(cit.number_of_incompatible_edges() > 0);
    REQUIRE(cit.message().find("incompatible patches") != std::string::npos);
    const auto patches = cit.incompatible_patches();
    REQUIRE(!patches.empty());
    for(const auto& P : patches) {
      REQUIRE(!P.faces_a.empty());
      REQUIRE(P.vertices.size() >= 3);
      for(int f : P.faces_a)
        REQUIRE(cit.corresponding_face(0, f) == -1);
    }
    REQUIRE(!cit.is_compatible());
  }
}

TEST_CASE("nearby vertex pairs are merged, then split", "[compatible]") {
  // genus-1 pair whose grids share some parameters: those images are moved just off the
  // vertex they hit, so that insertion creates vertices within the snap threshold of it
  Mesh a, b;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  CIT::Demo_pair_options o;
  o.target_faces = 1500;
  o.offset_parameters = false;
  const auto r = CIT::make_demo_pair_genus1(a, b, a_img, b_img, o);
  REQUIRE(r.vertex_images_a_to_b > 0);
  int moved = 0;
  for(int side = 0; side < 2; ++side) {
    auto& img = side == 0 ? a_img : b_img;
    for(auto v : vertices(side == 0 ? a : b)) {
      std::array<double, 3>& w = img[v].second;
      for(int i = 0; i < 3; ++i)
        if(w[i] == 1) {
          w = {{0.001, 0.001, 0.001}};
          w[i] = 0.997;
          ++moved;
        }
    }
  }
  REQUIRE(moved > 0);
  Cit cit(a, b);
  const CIT::Error_code ec = cit.initialize(a_img, b_img);
  INFO(cit.message());
  REQUIRE(ec == CIT::OK);
  REQUIRE(cit.statistics().nearby_merges > 0);
  REQUIRE(cit.statistics().splits == cit.statistics().nearby_merges);
  REQUIRE(cit.number_of_moved_vertices(0) == int(cit.statistics().nearby_merges));
  std::ostringstream os;
  const bool valid = cit.is_valid(a_img, b_img, &os);
  INFO(os.str());
  REQUIRE(valid);
}

TEST_CASE("FlipFlatPolygon re-triangulates a polygon that differs in B", "[compatible]") {
  // identical meshes, identity images, anchors: the CIT is the mesh itself
  Mesh a;
  CIT::make_icosphere(a, 2);
  Mesh b = a;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  set_identity_images(a, b, a_img, b_img);
  Cit base(a, b);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  REQUIRE(base.initialize(a_img, b_img, io) == CIT::OK);
  int tested = 0;
  for(int e = 0; e < base.triangulation(1).edge_capacity() && tested < 20; e += 7) {
    Cit cit = base;
    auto& c = cit.core();
    // two adjacent flips in B make a pentagon triangulated differently from A
    if(!c.flippable(1, e))
      continue;
    c.do_flip(1, e);
    const auto& B = c.T(1);
    int second = -1;
    for(int g : {B.next(2 * e), B.prev(2 * e), B.next(2 * e + 1), B.prev(2 * e + 1)})
      if(c.flippable(1, g >> 1) && c.is_compatible(1, g >> 1)) {
        second = g >> 1;
        break;
      }
    if(second < 0)
      continue;
    c.do_flip(1, second);
    REQUIRE(c.count_incompatible_edges() == 2);
    const int flips = c.flip_flat_polygons();
    REQUIRE(flips > 0);
    REQUIRE(c.count_incompatible_edges() == 0);
    ++tested;
  }
  REQUIRE(tested >= 10);
}

TEST_CASE("FlipFlatPolygon on flattened polygons with straight corners", "[compatible]") {
  // A box made of flat grid squares (the box sphere's lattice, not projected on the sphere):
  // on B, the two diagonals of two adjacent squares of one side and the grid edge between them
  // are flipped, so that the polygon to re-triangulate is the 2 x 1 rectangle, whose two middle
  // boundary vertices are straight corners (180 degrees, up to the rounding of the layout). The
  // fan apex must see the whole polygon: from a rectangle corner the side through a straight
  // corner is collinear, so it can only be a straight corner, decided by the orientation
  // predicate on a layout that is straight within rounding.
  namespace G = CIT::internal::generators;
  const std::array<std::size_t, 3> k{{4, 4, 4}};
  G::Soup soup = G::box_sphere_soup(k);
  for(auto& p : soup.points) { // back onto the box: flat sides
    const double m = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    for(double& c : p)
      c /= m;
  }
  Mesh a;
  G::fill_mesh(soup, a);
  Mesh b = a;
  auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  set_identity_images(a, b, a_img, b_img);
  Cit base(a, b);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  REQUIRE(base.initialize(a_img, b_img, io) == CIT::OK);
  // the vertex at lattice point (1, y, z) of the high x side, by position
  const auto warp = [](std::size_t i, std::size_t n) {
    return std::tan(CGAL_PI / 4. * (2. * double(i) / double(n) - 1.));
  };
  const auto lattice_vertex = [&](std::size_t s, std::size_t t) {
    const K::Point_3 q(1., warp(s, k[1]), warp(t, k[2]));
    for(auto v : vertices(a)) {
      const K::Point_3& p = a.point(v);
      const double scale = std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
      if(CGAL::squared_distance(p, q) <= 1e-20 * scale)
        return v;
    }
    return Mesh::null_vertex();
  };
  const auto edge_index = [&](Mesh::Vertex_index u, Mesh::Vertex_index w) {
    const auto h = halfedge(u, w, a);
    return h.second ? int(std::size_t(edge(h.first, a))) : -1;
  };
  // flips on B the two diagonals of squares (s, t) and (s + 1, t) and the grid edge between
  // them, (s + 1, t)-(s + 1, t + 1); returns false if one of them cannot be flipped
  const auto make_rectangle = [&](std::size_t s, std::size_t t, Cit& cit,
                                  std::array<int, 3>& flipped) {
    const Mesh::Vertex_index p00 = lattice_vertex(s, t), p10 = lattice_vertex(s + 1, t),
                             p20 = lattice_vertex(s + 2, t), p01 = lattice_vertex(s, t + 1),
                             p11 = lattice_vertex(s + 1, t + 1), p21 = lattice_vertex(s + 2, t + 1);
    REQUIRE(p00 != Mesh::null_vertex());
    REQUIRE(p21 != Mesh::null_vertex());
    flipped = {{std::max(edge_index(p00, p11), edge_index(p10, p01)),
                std::max(edge_index(p10, p21), edge_index(p20, p11)), edge_index(p10, p11)}};
    auto& c = cit.core();
    for(int e : flipped) {
      REQUIRE(e >= 0);
      if(!c.flippable(1, e))
        return false;
      c.do_flip(1, e);
    }
    REQUIRE(c.count_incompatible_edges() == 3);
    return true;
  };
  // calls body(s, t, cit, flipped) on a copy of the base CIT for every rectangle that B's flips
  // could make
  const auto for_each_rectangle = [&](auto&& body) {
    for(std::size_t s = 0; s + 2 <= k[1]; ++s)
      for(std::size_t t = 0; t + 1 <= k[2]; ++t) {
        Cit cit = base;
        std::array<int, 3> flipped;
        if(make_rectangle(s, t, cit, flipped))
          body(s, t, cit, flipped);
      }
  };
  int tested = 0, repeated = 0;
  std::vector<std::vector<int>> fans; // the edges made by each case of the first run
  for(int run = 0; run < 2; ++run)
    for_each_rectangle([&](std::size_t, std::size_t, Cit& cit, const std::array<int, 3>& flipped) {
      auto& c = cit.core();
      REQUIRE(c.flip_flat_polygons() > 0);
      REQUIRE(c.count_incompatible_edges() == 0);
      for(int side = 0; side < 2; ++side)
        REQUIRE(c.tri[side].is_valid());
      std::vector<int> made;
      for(int e : flipped)
        for(int side = 0; side < 2; ++side)
          made.push_back(c.T(side).target(2 * e) * 100000 + c.T(side).source(2 * e));
      if(run == 0)
        fans.push_back(made);
      else
        CHECK(made == fans.at(std::size_t(repeated++)));
      ++tested;
    });
  REQUIRE(tested >= 12); // at least 6 rectangles, twice
  CHECK(repeated * 2 == tested);

  // The rollback: with a flip margin (the smallest area fraction of a new triangle in its
  // diamond) too large for some of B's flips but not for A's, an apex can fan A and then fail
  // on B. Both sides must then be rolled back: the polygon is either fanned from another apex on
  // both sides, or left exactly as it was on both.
  const auto connectivity = [](const Cit& cit) {
    // the two ends of every edge, on both sides (a flip made and undone may swap the ends of
    // the edge's halfedges)
    std::vector<std::pair<int, int>> ends;
    for(int side = 0; side < 2; ++side) {
      const auto& t = cit.core().T(side);
      for(int e = 0; 2 * e < t.halfedges_capacity(); ++e) {
        const int u = t.source(2 * e), w = t.target(2 * e);
        ends.emplace_back(std::min(u, w), std::max(u, w));
      }
    }
    return ends;
  };
  int rolled_back = 0, fanned = 0;
  for(double margin : {0.2, 0.3, 0.35, 0.4, 0.45})
    for_each_rectangle([&](std::size_t s, std::size_t t, Cit& cit, const std::array<int, 3>&) {
      auto& c = cit.core();
      c.flip_eps = margin;
      const auto before = connectivity(cit);
      const long flips_before = c.flip_counter;
      c.flip_flat_polygons();
      for(int side = 0; side < 2; ++side)
        REQUIRE(c.tri[side].is_valid());
      if(c.count_incompatible_edges() == 0) {
        ++fanned;
        return;
      }
      INFO("margin " << margin << ", rectangle (" << s << ", " << t << ")");
      REQUIRE(c.count_incompatible_edges() == 3);
      REQUIRE(connectivity(cit) == before);
      if(c.flip_counter > flips_before) // flips were made on a side, then undone
        ++rolled_back;
    });
  WARN("FlipFlatPolygon with flip margins 0.2 to 0.45: " << fanned << " rectangles fanned, "
                                                         << rolled_back << " rolled back");
  CHECK(rolled_back > 0);
}

TEST_CASE("merge patterns resolve an inconsistent vertex pair", "[compatible]") {
  // identical meshes and identity images, except that vertex k of A and vertex k of B are both
  // mapped to the same point inside one face next to k: the pair is "inconsistent" (a local
  // reflection), which only the merge patterns of Appendix A resolve
  for(int k : {0, 5, 17, 40}) {
    Mesh a;
    CIT::make_icosphere(a, 2);
    Mesh b = a;
    auto a_img = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    auto b_img = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    for(auto v : vertices(a)) {
      Cit::Face_location loc = vertex_location(a, v);
      if(int(v) == k)
        for(double& x : loc.second)
          x = x == 1.0 ? 0.7 : 0.15;
      a_img[v] = loc; // b is a copy of a: the same face and weights on both
      b_img[v] = loc;
    }
    Cit cit(a, b);
    const CIT::Error_code ec = cit.initialize(a_img, b_img);
    INFO("k = " << k << ": " << cit.message());
    REQUIRE(ec == CIT::OK);
    const auto& p = cit.statistics().merge_patterns;
    REQUIRE(p[0] + p[1] + p[2] + p[3] + p[4] > 0);
    REQUIRE(cit.statistics().splits > 0);
    std::ostringstream os;
    const bool valid = cit.is_valid(a_img, b_img, &os);
    INFO(os.str());
    REQUIRE(valid);
  }
}

TEST_CASE("all repair stages keep both triangulations and the correspondence consistent",
          "[compatible]") {
  // strongly scrambled images make every repair stage act; whatever the outcome, the
  // triangulations stay valid and the id and edge maps describe them exactly
  long explored = 0, patterns = 0, relocated = 0, flip_compatible = 0;
  for(int genus = 0; genus < 2; ++genus)
    for(unsigned seed : {1u, 2u, 3u}) {
      Pair p;
      make_generated_pair(p, 3000, genus);
      scramble_in_faces(p.a, p.a_img, seed);
      Cit cit(p.a, p.b);
      const CIT::Error_code ec = cit.initialize(p.a_img, p.b_img);
      INFO("genus " << genus << " seed " << seed << ": " << cit.message());
      REQUIRE((ec == CIT::OK || ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY ||
               ec == CIT::ERROR_SPLIT_FAILED || ec == CIT::ERROR_ORIENTATION_REVERSED));
      require_valid(cit.triangulation(0));
      require_valid(cit.triangulation(1));
      REQUIRE(cit.core().maps_consistent());
      if(ec == CIT::OK)
        REQUIRE(cit.is_valid(p.a_img, p.b_img));
      const auto& st = cit.statistics();
      explored += st.exploration_flips;
      patterns += st.merge_patterns[0] + st.merge_patterns[1] + st.merge_patterns[2] +
                  st.merge_patterns[3] + st.merge_patterns[4];
      relocated += st.relocations;
      flip_compatible += st.flip_compatible;
    }
  WARN("scrambled images: exploration flips " << explored << ", pattern merges " << patterns
                                              << ", relocations " << relocated
                                              << ", FlipCompatible flips " << flip_compatible);
  REQUIRE(relocated > 0);
  REQUIRE(flip_compatible > 0);
}

TEST_CASE("the id and edge hash maps agree with std::unordered_map", "[compatible]") {
  namespace I = CIT::internal;
  // random insertions, overwrites and erasures over a small key range, so that probe runs,
  // wrap-arounds at the end of the table and backward shifts all occur; checked against the
  // standard map after every operation
  std::mt19937 rng(7);
  I::Id_pair_map pairs;
  I::Id_map ids;
  std::unordered_map<I::Id_pair_map::key_type, int, I::Id_pair_hash> pairs_ref;
  std::unordered_map<I::Vertex_id, int> ids_ref;
  std::uniform_int_distribution<int> key(0, 300), op(0, 9);
  for(int round = 0; round < 20000; ++round) {
    const I::Vertex_id a = key(rng), b = key(rng) % 40;
    const I::Id_pair_map::key_type k(std::min(a, b), std::max(a, b));
    const int o = op(rng);
    if(o < 5) {
      pairs[k] = round;
      pairs_ref[k] = round;
      ids[a] = round;
      ids_ref[a] = round;
    } else if(o < 9) {
      auto it = pairs.find(k);
      REQUIRE((it == pairs.end()) == (pairs_ref.count(k) == 0));
      if(it != pairs.end()) {
        CHECK(it->second == pairs_ref[k]);
        pairs.erase(it);
        pairs_ref.erase(k);
      }
      CHECK(ids.erase(a) == ids_ref.erase(a));
    } else {
      pairs.clear();
      pairs_ref.clear();
    }
    REQUIRE(pairs.size() == pairs_ref.size());
    REQUIRE(ids.size() == ids_ref.size());
    if(round % 97 == 0) { // full comparison
      for(const auto& kv : pairs_ref) {
        auto it = pairs.find(kv.first);
        REQUIRE(it != pairs.end());
        CHECK(it->second == kv.second);
      }
      for(const auto& kv : ids_ref)
        CHECK(ids.at(kv.first) == kv.second);
    }
  }
  // lookups of absent keys in a full-ish table end at an empty slot
  I::Id_map dense;
  dense.reserve(1000);
  for(int i = 0; i < 1000; ++i)
    dense[i] = -i;
  CHECK(dense.size() == 1000);
  CHECK(dense.find(1000) == dense.end());
  CHECK(dense.count(999) == 1);
}

TEST_CASE("straight patch corners count as reflex in the merge patterns", "[compatible]") {
  // images moved within their faces, half of them onto an input edge: the patch boundaries
  // then often run along input edges through inserted vertices, whose corners are straight up
  // to rounding. With the reference's rule (at least pi: tolerance 0) many of these quads stay
  // incompatible; with the default tolerance they are merged by pattern 1.
  int built_reference = 0, built_default = 0, cases = 0;
  long pattern1_reference = 0, pattern1_default = 0;
  for(int genus = 0; genus < 2; ++genus)
    for(double noise : {0.05, 0.1, 0.2})
      for(unsigned seed = 1; seed <= 6; ++seed) {
        Pair p;
        make_generated_pair(p, 2000, genus);
        std::mt19937 gen(seed);
        std::uniform_real_distribution<double> shift(-noise, noise), coin(0, 1);
        auto scramble = [&](const Mesh& m, Mesh::Property_map<Mesh::Vertex_index, Loc>& img) {
          for(auto v : vertices(m)) {
            std::array<double, 3>& w = img[v].second;
            if(*std::max_element(w.begin(), w.end()) > 0.999)
              continue; // a vertex-to-vertex image stays (its partner's image is mutual)
            std::array<double, 3> moved = w;
            for(double& x : moved)
              x = std::max(0.0, x + shift(gen));
            if(coin(gen) < 0.5)
              *std::min_element(moved.begin(), moved.end()) = 0; // onto an input edge
            if(std::count(moved.begin(), moved.end(), 0.0) > 1)
              continue; // never onto a vertex
            const double sum = moved[0] + moved[1] + moved[2];
            for(int c = 0; c < 3; ++c)
              w[c] = moved[c] / sum;
          }
        };
        scramble(p.a, p.a_img);
        scramble(p.b, p.b_img);
        for(double tolerance : {0.0, CIT::Initialization_options().straight_angle_tolerance}) {
          Cit cit(p.a, p.b);
          CIT::Initialization_options io;
          io.straight_angle_tolerance = tolerance;
          io.patch_repair_rounds = 0; // the rule alone (the repair builds most of the others)
          const CIT::Error_code ec = cit.initialize(p.a_img, p.b_img, io);
          INFO("genus " << genus << " noise " << noise << " seed " << seed << " tolerance "
                        << tolerance << ": " << cit.message());
          require_valid(cit.triangulation(0));
          require_valid(cit.triangulation(1));
          if(ec == CIT::OK)
            REQUIRE(cit.is_valid(p.a_img, p.b_img));
          (tolerance == 0 ? built_reference : built_default) += ec == CIT::OK;
          (tolerance == 0 ? pattern1_reference : pattern1_default) +=
              cit.statistics().merge_patterns[0];
        }
        ++cases;
      }
  WARN(cases << " scrambled pairs with images on edges: CITs built " << built_reference
             << " with the reference's rule, " << built_default << " with straight corners as "
             << "reflex; pattern-1 merges " << pattern1_reference << " and " << pattern1_default);
  REQUIRE(built_default >= built_reference + cases / 4);
  REQUIRE(pattern1_default > pattern1_reference);
}

TEST_CASE("patch repair builds CITs where flips and merges leave incompatible patches",
          "[compatible][repair]") {
  // strongly scrambled images leave incompatible patches; the repair replaces the images inside
  // them by those of a bijection of the two sides' patches and builds again
  int failed_without = 0, repaired = 0;
  for(int genus = 0; genus < 2; ++genus)
    for(unsigned seed : {1u, 2u, 3u, 4u}) {
      Pair p;
      make_generated_pair(p, 3000, genus);
      scramble_in_faces(p.a, p.a_img, seed);
      CIT::Initialization_options plain;
      plain.patch_repair_rounds = 0;
      Cit reference(p.a, p.b);
      const CIT::Error_code ec0 = reference.initialize(p.a_img, p.b_img, plain);
      if(ec0 != CIT::ERROR_INCOMPATIBLE_CONNECTIVITY)
        continue;
      ++failed_without;
      REQUIRE(reference.statistics().repair_rounds == 0);
      Cit cit(p.a, p.b);
      const CIT::Error_code ec = cit.initialize(p.a_img, p.b_img);
      INFO("genus " << genus << " seed " << seed << ": " << cit.message());
      const auto& st = cit.statistics();
      CHECK(st.repair_rounds >= 1);
      require_valid(cit.triangulation(0));
      require_valid(cit.triangulation(1));
      REQUIRE(cit.core().maps_consistent());
      if(ec != CIT::OK) {
        REQUIRE(ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY);
        REQUIRE(cit.message().find("patch repair round") != std::string::npos);
        continue;
      }
      ++repaired;
      CHECK(st.repaired_images > 0);
      CHECK(st.repaired_patches > 0);
      // valid for the images given: the repaired vertices count as moved
      std::ostringstream os;
      const bool valid = cit.is_valid(p.a_img, p.b_img, &os);
      INFO(os.str());
      REQUIRE(valid);
      CHECK(cit.number_of_moved_vertices(0) + cit.number_of_moved_vertices(1) > 0);
      // the repaired images (built_image) build the same CIT without repair
      auto a2 = p.a.add_property_map<Mesh::Vertex_index, Loc>("v:repaired").first;
      auto b2 = p.b.add_property_map<Mesh::Vertex_index, Loc>("v:repaired").first;
      for(auto v : vertices(p.a))
        a2[v] = cit.built_image(0, int(v));
      for(auto v : vertices(p.b))
        b2[v] = cit.built_image(1, int(v));
      Cit again(p.a, p.b);
      REQUIRE(again.initialize(a2, b2, plain) == CIT::OK);
      CHECK(again.triangulation(0).number_of_vertices() ==
            cit.triangulation(0).number_of_vertices());
      CHECK(again.energy() == Approx(cit.energy()).epsilon(1e-9));
    }
  WARN("scrambled images: " << failed_without << " builds failed without repair, " << repaired
                            << " of them built with it");
  REQUIRE(failed_without > 0);
  REQUIRE(repaired > 0);
}
