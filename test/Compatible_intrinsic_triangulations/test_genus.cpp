// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surfaces of genus 2 and more (demo_pair_of_genus.h): the generated meshes are closed, valid
// and of the requested genus, their images are valid and close to their vertices, anchors are
// mutual vertex images; the CIT builds and is valid; the overlay is a closed mesh of Euler
// characteristic 2 - 2g whose polygons tile both surfaces (areas to 1e-9); the energy never
// increases over 10 optimizer steps; anchors stay exact with fix_anchors; the images survive a
// write/read round trip and build the same CIT again.

#include "test_pairs.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/demo_pair_of_genus.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace fs = std::filesystem;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using F = Mesh::Face_index;
using Cit = CIT::Compatible_intrinsic_triangulation_3<Mesh>;
using Location = Cit::Face_location;
using Image_map = Mesh::Property_map<V, Location>;

long long euler_characteristic(const Mesh& m) {
  return (long long)num_vertices(m) - (long long)num_edges(m) + (long long)num_faces(m);
}

struct Genus_pair
{
  Mesh a, b;
  Image_map a_to_b, b_to_a;
  CIT::Demo_pair_of_genus_result result;

  Genus_pair(int genus, std::size_t faces, std::size_t anchors) {
    a_to_b = a.add_property_map<V, Location>("v:image", Location()).first;
    b_to_a = b.add_property_map<V, Location>("v:image", Location()).first;
    CIT::Demo_pair_of_genus_options o;
    o.genus = genus;
    o.target_faces = faces;
    o.anchors = anchors;
    result = CIT::make_demo_pair_of_genus(a, b, a_to_b, b_to_a, o);
  }
};

// The vertex of `m` that a location with a weight exactly 1 stands for, if any.
bool vertex_of(const Mesh& m, const Location& loc, V& v) {
  const Mesh::Halfedge_index h = m.halfedge(loc.first);
  const std::array<V, 3> c{m.source(h), m.target(h), m.target(m.next(h))};
  for(int k = 0; k < 3; ++k)
    if(loc.second[k] == 1.) {
      v = c[k];
      return true;
    }
  return false;
}

// Every image is a face of the other mesh with weights in [0, 1] summing to 1; returns the
// number of vertex images, which must be mutual.
std::size_t check_images(const Mesh& from, const Mesh& to, Image_map images, Image_map back) {
  std::size_t vertex_images = 0;
  for(V v : from.vertices()) {
    const Location& loc = images[v];
    REQUIRE(std::size_t(loc.first) < num_faces(to));
    double sum = 0.;
    for(double w : loc.second) {
      REQUIRE(w >= 0.);
      REQUIRE(w <= 1.);
      sum += w;
    }
    REQUIRE(std::abs(sum - 1.) < 1e-12);
    V w;
    if(vertex_of(to, loc, w)) {
      ++vertex_images;
      V u;
      REQUIRE(vertex_of(from, back[w], u));
      REQUIRE(u == v);
    }
  }
  return vertex_images;
}

// The overlay mesh tiles both surfaces (test_pairs.h) and has Euler characteristic 2 - 2g.
void check_overlay(const Cit& cit, const Genus_pair& p, int genus) {
  Mesh overlay;
  cit_test::check_overlay_tiling(cit, p.a, p.b, overlay);
  CHECK(euler_characteristic(overlay) == 2 - 2 * genus);
}

void check_pair(int genus, std::size_t faces) {
  Genus_pair p(genus, faces, 4);
  INFO(p.result.description);
  for(const Mesh* m : {&p.a, &p.b}) {
    REQUIRE(m->is_valid());
    REQUIRE(CGAL::is_closed(*m));
    REQUIRE(CGAL::is_triangle_mesh(*m));
    REQUIRE(euler_characteristic(*m) == 2 - 2 * genus);
  }
  // A has about the requested size, B about 15 % more
  CHECK(double(num_faces(p.a)) > 0.85 * double(faces));
  CHECK(double(num_faces(p.a)) < 1.15 * double(faces));
  CHECK(num_faces(p.b) > num_faces(p.a));
  CHECK(p.result.genus == genus);
  CHECK(p.result.vertex_images == 4);
  CHECK(p.result.max_image_distance < 0.5);
  CHECK(p.result.min_normal_cosine > 0.);
  CHECK(check_images(p.a, p.b, p.a_to_b, p.b_to_a) == 4);
  CHECK(check_images(p.b, p.a, p.b_to_a, p.a_to_b) == 4);

  // the CIT, with the anchors kept
  Cit cit(p.a, p.b);
  REQUIRE(cit.error_code(0) == CIT::OK);
  REQUIRE(cit.error_code(1) == CIT::OK);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  REQUIRE(cit.initialize(p.a_to_b, p.b_to_a, io) == CIT::OK);
  std::ostringstream why;
  REQUIRE(cit.is_valid(p.a_to_b, p.b_to_a, &why));
  const double initial = cit.energy();
  CHECK(initial >= 4.);
  CHECK(initial < 10.);
  check_overlay(cit, p, genus);

  // 10 optimizer steps: the energy never increases
  std::vector<double> energies;
  CIT::Optimization_settings s;
  s.max_steps = 10;
  s.callback = [&](const CIT::Optimization_step& r) {
    energies.push_back(r.energy);
    return true;
  };
  CIT::optimize(cit, s);
  REQUIRE(energies.size() >= 2);
  for(std::size_t i = 1; i < energies.size(); ++i)
    CHECK(energies[i] <= energies[i - 1]);
  CHECK(cit.energy() < initial);
  Image_map moved_a = p.a.add_property_map<V, Location>("v:moved", Location()).first;
  Image_map moved_b = p.b.add_property_map<V, Location>("v:moved", Location()).first;
  for(V v : p.a.vertices())
    moved_a[v] = cit.current_image(0, int(v));
  for(V v : p.b.vertices())
    moved_b[v] = cit.current_image(1, int(v));
  CHECK(cit.is_valid(moved_a, moved_b, &why));
  check_overlay(cit, p, genus);

  // the anchors are still exact: vertex images of each other
  std::size_t anchors = 0;
  for(V v : p.a.vertices()) {
    V w;
    if(!vertex_of(p.b, p.a_to_b[v], w))
      continue;
    ++anchors;
    V image;
    REQUIRE(vertex_of(p.b, cit.current_image(0, int(v)), image));
    CHECK(image == w);
    REQUIRE(vertex_of(p.a, cit.current_image(1, int(w)), image));
    CHECK(image == v);
  }
  CHECK(anchors == 4);

  // the images written and read back build the same CIT
  std::random_device rd;
  const fs::path dir =
      fs::temp_directory_path() / ("cit_test_genus_" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir);
  const std::string fa = (dir / "AtoB.txt").string(), fb = (dir / "BtoA.txt").string();
  REQUIRE(CIT::IO::write_vertex_images(fa, p.a, p.b, p.a_to_b));
  REQUIRE(CIT::IO::write_vertex_images(fb, p.b, p.a, p.b_to_a));
  Image_map ra = p.a.add_property_map<V, Location>("v:read", Location()).first;
  Image_map rb = p.b.add_property_map<V, Location>("v:read", Location()).first;
  CIT::IO::Vertex_image_options no_snap;
  no_snap.snap_threshold = 0.;
  const auto r1 = CIT::IO::read_vertex_images(fa, p.a, p.b, ra, no_snap);
  const auto r2 = CIT::IO::read_vertex_images(fb, p.b, p.a, rb, no_snap);
  std::error_code ec;
  fs::remove_all(dir, ec);
  REQUIRE(r1.ok());
  REQUIRE(r2.ok());
  // the same points (an image on an edge may come back in the other face of the edge)
  const auto diagonal = [](const Mesh& m) {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
    return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin()));
  };
  double worst = 0.;
  for(V v : p.a.vertices())
    worst =
        std::max(worst, std::sqrt(CGAL::squared_distance(cit_test::point_of(p.b, ra[v]),
                                                         cit_test::point_of(p.b, p.a_to_b[v]))) /
                            diagonal(p.b));
  for(V v : p.b.vertices())
    worst =
        std::max(worst, std::sqrt(CGAL::squared_distance(cit_test::point_of(p.a, rb[v]),
                                                         cit_test::point_of(p.a, p.b_to_a[v]))) /
                            diagonal(p.a));
  CHECK(worst < 1e-14);
  Cit again(p.a, p.b);
  REQUIRE(again.initialize(ra, rb, io) == CIT::OK);
  CHECK(again.is_valid(ra, rb, &why));
  CHECK(std::abs(again.energy() - initial) <= 1e-9 * initial);
}

} // namespace

TEST_CASE("genus-2 pair: CIT, overlay, optimization, anchors, round trip", "[genus]") {
  check_pair(2, 1500);
}

TEST_CASE("genus-3 pair: CIT, overlay, optimization, anchors, round trip", "[genus]") {
  check_pair(3, 1500);
}

TEST_CASE("genus-5 pair: the CIT builds and is valid", "[genus]") {
  Genus_pair p(5, 1500, 0);
  INFO(p.result.description);
  REQUIRE(euler_characteristic(p.a) == -8);
  REQUIRE(euler_characteristic(p.b) == -8);
  CHECK(check_images(p.a, p.b, p.a_to_b, p.b_to_a) == 0);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_to_b, p.b_to_a) == CIT::OK);
  std::ostringstream why;
  CHECK(cit.is_valid(p.a_to_b, p.b_to_a, &why));
  check_overlay(cit, p, 5);
}

TEST_CASE("the smallest pairs of genus 2 to 20 build", "[genus]") {
  for(int genus : {2, 3, 4, 6, 8, 12, 20}) {
    Genus_pair p(genus, CIT::demo_pair_of_genus_minimum_faces(genus), 4);
    INFO(p.result.description);
    REQUIRE(euler_characteristic(p.a) == 2 - 2 * genus);
    REQUIRE(euler_characteristic(p.b) == 2 - 2 * genus);
    CHECK(check_images(p.a, p.b, p.a_to_b, p.b_to_a) == p.result.vertex_images);
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_to_b, p.b_to_a) == CIT::OK);
    std::ostringstream why;
    CHECK(cit.is_valid(p.a_to_b, p.b_to_a, &why));
  }
}

TEST_CASE("genus-0 and genus-1 plates", "[genus]") {
  for(int genus : {0, 1}) {
    Genus_pair p(genus, 800, 2);
    INFO(p.result.description);
    REQUIRE(euler_characteristic(p.a) == 2 - 2 * genus);
    REQUIRE(euler_characteristic(p.b) == 2 - 2 * genus);
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_to_b, p.b_to_a) == CIT::OK);
    check_overlay(cit, p, genus);
  }
}

TEST_CASE("a genus mismatch is refused", "[genus]") {
  Genus_pair two(2, 600, 0), three(3, 600, 0);
  Cit cit(two.a, three.b);
  CHECK(cit.error_code(1) == CIT::ERROR_GENUS_MISMATCH);
  CHECK(cit.initialize(two.a_to_b, three.b_to_a) != CIT::OK);
}
