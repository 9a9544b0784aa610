// SPDX-License-Identifier: GPL-3.0-or-later
// Orbifold Tutte initial maps from landmarks (issue 6): image validity, consistency of the two
// directions through the embeddings, exact cones, CIT construction, landmark file errors.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>

#include "test_utils.h"

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <filesystem>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace cit_test;

namespace {

typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Face_location;
typedef Mesh::Property_map<Mesh::Vertex_index, Face_location> Image_map;
namespace O = CIT::internal::Orbifold;
namespace SMP = CGAL::Surface_mesh_parameterization;

struct Shrec
{
  Mesh mesh;
  std::vector<std::size_t> landmarks;
};

bool load_shrec(int id, Shrec& s) {
  if(!load_shared_mesh("shrec/" + std::to_string(id) + ".off", s.mesh))
    return false;
  const CIT::IO::Landmark_read_result r =
      CIT::IO::read_landmarks(shared_data("shrec/" + std::to_string(id) + ".vts"), s.mesh);
  INFO(r.message);
  REQUIRE(r.ok());
  REQUIRE(r.format == CIT::IO::LANDMARK_FORMAT_SHREC_VTS);
  s.landmarks = r.indices;
  return true;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("cit_orbifold_test_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

void check_images(const Mesh& src, const Mesh& dst, const Image_map& img) {
  for(auto v : vertices(src)) {
    const Face_location& l = img[v];
    REQUIRE(l.first != Mesh::null_face());
    REQUIRE(std::size_t(l.first) < num_faces(dst));
    double s = 0;
    for(double w : l.second) {
      REQUIRE(w >= 0.);
      REQUIRE(w <= 1.);
      s += w;
    }
    REQUIRE(s == Approx(1.).margin(1e-12));
  }
}

} // namespace

TEST_CASE("landmark files: formats and errors", "[orbifold]") {
  Mesh m;
  CIT::make_icosphere(m, 1);
  const std::size_t nv = num_vertices(m);
  {
    const auto r = CIT::IO::read_landmarks(write_temp("index.txt", "0\n# comment\n\n5\n7\n"), m);
    REQUIRE(r.ok());
    CHECK(r.format == CIT::IO::LANDMARK_FORMAT_INDEX);
    CHECK(r.indices == std::vector<std::size_t>{0, 5, 7});
  }
  {
    const auto p = m.point(Mesh::Vertex_index(3));
    std::ostringstream os;
    os << "3 " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    const auto r = CIT::IO::read_landmarks(write_temp("ok.vts", os.str()), m);
    REQUIRE(r.ok());
    CHECK(r.format == CIT::IO::LANDMARK_FORMAT_SHREC_VTS);
    // the same coordinates under index 4: a 1-based file
    std::ostringstream os1;
    os1 << "4 " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    const auto r1 = CIT::IO::read_landmarks(write_temp("one_based.vts", os1.str()), m);
    REQUIRE(!r1.ok());
    CHECK(r1.message.find("one_based.vts:1:") != std::string::npos);
    CHECK(r1.message.find("0-based") != std::string::npos);
  }
  const std::pair<std::string, std::string> bad[] = {
      {"range.txt", "1\n" + std::to_string(nv) + "\n"},
      {"word.txt", "1\nfoo\n"},
      {"fields.txt", "1 2\n"},
      {"mixed.txt", "1\n2 0 0 0\n"},
      {"empty.txt", "\n# nothing\n"},
      {"negative.txt", "1\n-3\n"},
      {"huge.txt", "1\n123456789012345678901234567890\n"},
  };
  for(const auto& b : bad) {
    const auto r = CIT::IO::read_landmarks(write_temp(b.first, b.second), m);
    INFO(b.first << ": " << r.message);
    CHECK(!r.ok());
    CHECK(r.error == CIT::ERROR_INVALID_FILE);
    CHECK(r.message.find(b.first) != std::string::npos);
    if(b.first != "empty.txt")
      CHECK(r.message.find(":2:") + r.message.find(":1:") != 2 * std::string::npos);
  }
  CHECK(CIT::IO::read_landmarks("no_such_file.txt", m).error == CIT::ERROR_CANNOT_OPEN_FILE);
  {
    // coordinates that strtod would read as vertex 3's: a hexadecimal float, and bytes after an
    // embedded NUL; both are refused as coordinates, like a non-finite one
    const auto p = m.point(Mesh::Vertex_index(3));
    std::ostringstream y_z;
    y_z.precision(17);
    y_z << ' ' << p.y() << ' ' << p.z() << '\n';
    std::ostringstream hex, decimal;
    hex << std::hexfloat << p.x();
    decimal.precision(17);
    decimal << p.x();
    const std::pair<std::string, std::string> bad_coordinates[] = {
        {"hex.vts", "3 " + hex.str() + y_z.str()},
        {"nul.vts", "3 " + decimal.str() + std::string(1, '\0') + "junk" + y_z.str()},
        {"inf.vts", "3 inf" + y_z.str()},
    };
    CHECK(CIT::IO::read_landmarks(write_temp("decimal.vts", "3 " + decimal.str() + y_z.str()), m)
              .ok());
    for(const auto& b : bad_coordinates) {
      const auto r = CIT::IO::read_landmarks(write_temp(b.first, b.second), m);
      INFO(b.first << ": " << r.message);
      CHECK(!r.ok());
      CHECK(r.message.find(b.first + ":1: ") != std::string::npos);
      CHECK(r.message.find("is not a finite coordinate") != std::string::npos);
    }
  }
}

TEST_CASE("invalid inputs give errors", "[orbifold]") {
  Mesh a, b;
  CIT::make_icosphere(a, 2);
  CIT::make_icosphere(b, 2);
  Image_map ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Image_map ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  auto call = [&](const std::vector<std::size_t>& la, const std::vector<std::size_t>& lb,
                  const CIT::Orbifold_initialization_options& o) {
    return CIT::compute_orbifold_initial_images(a, b, la, lb, ab, ba, o);
  };
  const CIT::Orbifold_initialization_options o;
  CHECK(call({0, 1, 2, 3}, {0, 1, 2}, o).error == CIT::ERROR_INVALID_LANDMARKS);
  CHECK(call({0, 1}, {0, 1}, o).error == CIT::ERROR_INVALID_LANDMARKS);
  CHECK(call({0, 1, 2, 1}, {0, 1, 2, 3}, o).error == CIT::ERROR_INVALID_LANDMARKS);
  CHECK(call({0, 1, 2, 100000}, {0, 1, 2, 3}, o).error == CIT::ERROR_INVALID_LANDMARKS);
  CIT::Orbifold_initialization_options bad_cones;
  bad_cones.cones = {0, 1, 2};
  CHECK(call({0, 5, 10, 20, 30}, {0, 5, 10, 20, 30}, bad_cones).error == CIT::ERROR_INVALID_CONES);
  bad_cones.cones = {0, 1, 2, 2};
  CHECK(call({0, 5, 10, 20, 30}, {0, 5, 10, 20, 30}, bad_cones).error == CIT::ERROR_INVALID_CONES);
  bad_cones.cones = {0, 1, 2, 7};
  CHECK(call({0, 5, 10, 20, 30}, {0, 5, 10, 20, 30}, bad_cones).error == CIT::ERROR_INVALID_CONES);
  Mesh torus;
  CIT::make_torus(torus, 1.0, 0.4, 24, 12);
  Image_map tb = torus.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  const auto r =
      CIT::compute_orbifold_initial_images(torus, b, {0, 5, 10, 20}, {0, 5, 10, 20}, tb, ba, o);
  CHECK(r.error == CIT::ERROR_NOT_GENUS_ZERO);
  CHECK(r.message.find("genus 0") != std::string::npos);
  // the input checks of the CIT apply: an open mesh, and one with two components
  {
    Mesh open = b;
    CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
    Image_map to = open.add_property_map<Mesh::Vertex_index, Face_location>("v:img2").first;
    const auto r_open =
        CIT::compute_orbifold_initial_images(a, open, {0, 1, 2, 3}, {0, 1, 2, 3}, ab, to, o);
    CHECK(r_open.error == CIT::ERROR_NOT_CLOSED);
    CHECK(r_open.message.rfind("mesh B: ", 0) == 0);
    Mesh two = a, small;
    CIT::make_icosphere(small, 1, 0.5);
    CGAL::copy_face_graph(small, two); // a second sphere in the same mesh
    Image_map tt = two.add_property_map<Mesh::Vertex_index, Face_location>("v:img2").first;
    const auto r_two =
        CIT::compute_orbifold_initial_images(two, b, {0, 1, 2, 3}, {0, 1, 2, 3}, tt, ba, o);
    CHECK(r_two.error == CIT::ERROR_DISCONNECTED_MESH);
    CHECK(r_two.message.rfind("mesh A: ", 0) == 0);
  }
  // a correct call on two spheres
  const auto ok = call({0, 1, 2, 3}, {0, 1, 2, 3}, o);
  INFO(ok.message);
  CHECK(ok.ok());

  // initialize_from_landmarks: the orbifold errors come through, with no CIT build
  {
    Cit cit(a, b);
    const auto bad = CIT::initialize_from_landmarks(cit, a, b, {0, 1, 2, 1}, {0, 1, 2, 3}, ab, ba);
    CHECK(!bad.ok());
    CHECK(bad.orbifold.error == CIT::ERROR_INVALID_LANDMARKS);
    CHECK(bad.error == CIT::ERROR_INVALID_LANDMARKS);
    CHECK(bad.message == bad.orbifold.message);
    CHECK(bad.cit_builds == 0);
    CHECK(bad.cit_status != CIT::OK);
    CHECK(!cit.is_compatible());
  }
  // and a correct call builds the CIT at once, the cones being anchors
  {
    Cit cit(a, b);
    CIT::Initialization_options io;
    io.fix_anchors = true;
    const auto good =
        CIT::initialize_from_landmarks(cit, a, b, {0, 1, 2, 3}, {0, 1, 2, 3}, ab, ba, o, io);
    INFO(good.orbifold.message << " " << cit.message());
    REQUIRE(good.ok());
    CHECK(good.message.empty());
    CHECK(good.cit_status == CIT::OK);
    CHECK(good.cit_builds == 1);
    CHECK(good.reweighting_fallbacks == 0);
    CHECK(good.cone_retries == 0);
    CHECK(good.reweighting_target_area_ratio == o.reweighting_target_area_ratio);
    CHECK(cit.is_valid(ab, ba, &std::cerr));
    CHECK(good.seconds >= good.orbifold.seconds);
  }
  // the progress reports: one per CIT build, in order, the last one the result's
  for(bool minimize : {false, true}) {
    Cit cit(a, b);
    CIT::Initialization_options io;
    io.fix_anchors = true;
    CIT::Orbifold_initialization_options po;
    po.minimize_distortion = minimize;
    std::vector<CIT::Landmark_initialization_progress> reports;
    po.cit_build_progress = [&](const CIT::Landmark_initialization_progress& p) {
      reports.push_back(p);
    };
    const auto r =
        CIT::initialize_from_landmarks(cit, a, b, {0, 1, 2, 3}, {0, 1, 2, 3}, ab, ba, po, io);
    INFO("minimize_distortion " << minimize << ": " << r.message);
    REQUIRE(r.ok());
    REQUIRE(reports.size() == r.cit_builds);
    for(std::size_t i = 0; i < reports.size(); ++i) {
      CHECK(reports[i].cit_builds == i + 1);
      CHECK(reports[i].distortion_minimization == minimize);
      CHECK(reports[i].cone_subset == 0);
      CHECK(reports[i].reweighting_target_area_ratio == po.reweighting_target_area_ratio);
      if(i > 0)
        CHECK(reports[i].seconds >= reports[i - 1].seconds);
      if(reports[i].cit_status == CIT::OK)
        CHECK(reports[i].cit_energy > 0);
      else
        CHECK(reports[i].cit_energy == 0);
    }
    CHECK(reports.back().cit_status == CIT::OK);
    CHECK(reports.back().seconds <= r.seconds);
    if(reports.size() == 1) // the last build is the result's CIT
      CHECK(reports.back().cit_energy == cit.energy());
  }
}

TEST_CASE("landmarks that cannot all be matched are left unmatched", "[orbifold][distortion]") {
  // two equal spheres and a correspondence that exchanges two distant landmarks: a bijection
  // that matches both must twist the whole sphere around the cones
  Mesh a, b;
  CIT::make_icosphere(a, 2);
  CIT::make_icosphere(b, 2);
  const std::size_t v = 4;
  std::size_t w = 0;
  double farthest = 0;
  for(auto u : vertices(a)) {
    const double d = CGAL::squared_distance(a.point(u), a.point(Mesh::Vertex_index(4)));
    if(std::size_t(u) > 3 && d > farthest) {
      farthest = d;
      w = std::size_t(u);
    }
  }
  const std::vector<std::size_t> la = {0, 1, 2, 3, v, w}, lb = {0, 1, 2, 3, w, v};
  Image_map ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Image_map ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  auto at_partner = [&](std::size_t k) { // the weight of landmark k's image at its partner
    const Face_location l = ab[Mesh::Vertex_index(std::uint32_t(la[k]))];
    const auto h = halfedge(l.first, b);
    const Mesh::Vertex_index corner[3] = {source(h, b), target(h, b), target(next(h, b), b)};
    for(int c = 0; c < 3; ++c)
      if(std::size_t(corner[c]) == lb[k])
        return l.second[std::size_t(c)];
    return 0.;
  };
  CIT::Initialization_options io;
  io.fix_anchors = true;
  for(std::size_t rounds : {3, 0}) {
    CIT::Orbifold_initialization_options o;
    o.cones = {0, 1, 2, 3};
    o.minimize_distortion = true;
    o.landmark_unmatching_rounds = rounds;
    std::vector<CIT::Landmark_initialization_progress> reports;
    o.cit_build_progress = [&](const CIT::Landmark_initialization_progress& p) {
      reports.push_back(p);
    };
    Cit cit(a, b);
    const auto r = CIT::initialize_from_landmarks(cit, a, b, la, lb, ab, ba, o, io);
    INFO("unmatching rounds " << rounds << ": " << r.message);
    REQUIRE(r.ok());
    CHECK(!r.distortion_minimization_abandoned);
    CHECK(cit.is_valid(ab, ba, &std::cerr));
    // the reports: first the stages with every landmark matched, none built, then those of the
    // next attempt, the last one built
    REQUIRE(reports.size() == r.cit_builds);
    REQUIRE(reports.size() >= 2);
    std::size_t all_matched = 0;
    while(all_matched < reports.size() && reports[all_matched].landmarks_matched &&
          reports[all_matched].unmatched_landmarks == 0)
      ++all_matched;
    CHECK(all_matched >= 1);
    for(std::size_t i = 0; i < reports.size(); ++i) {
      CHECK(reports[i].distortion_minimization);
      if(i < all_matched)
        CHECK(reports[i].cit_status != CIT::OK);
    }
    CHECK(reports.back().cit_status == CIT::OK);
    for(std::size_t k = 0; k < 4; ++k) // the cones are anchors
      CHECK(at_partner(k) == 1.0);
    if(rounds > 0) {
      // the exchanged landmarks were anchors of the incompatible patches: they, and only they,
      // are left unmatched, and the others stay matched exactly
      CHECK(!r.landmark_matching_abandoned);
      CHECK(r.unmatching_rounds >= 1);
      REQUIRE(!r.unmatched_landmarks.empty());
      for(std::size_t k : r.unmatched_landmarks)
        CHECK((k == 4 || k == 5));
      CHECK(r.orbifold.matched_landmarks == 6 - r.unmatched_landmarks.size());
      for(std::size_t k = 4; k < 6; ++k)
        if(std::find(r.unmatched_landmarks.begin(), r.unmatched_landmarks.end(), k) ==
           r.unmatched_landmarks.end())
          CHECK(at_partner(k) == 1.0);
      CHECK(reports.back().landmarks_matched);
      CHECK(reports.back().unmatched_landmarks == r.unmatched_landmarks.size());
    } else {
      // without the rounds: the cones only are matched
      CHECK(r.landmark_matching_abandoned);
      CHECK(r.unmatching_rounds == 0);
      CHECK(r.unmatched_landmarks.empty());
      CHECK(r.orbifold.matched_landmarks == 4);
      for(std::size_t i = all_matched; i < reports.size(); ++i)
        CHECK(!reports[i].landmarks_matched);
    }
  }
  // an unmatched landmark that is not in the lists is refused
  CIT::Orbifold_initialization_options bad;
  bad.minimize_distortion = true;
  bad.cones = {0, 1, 2, 3};
  bad.unmatched_landmarks = {6};
  const auto r = CIT::compute_orbifold_initial_images(a, b, la, lb, ab, ba, bad);
  CHECK(r.error == CIT::ERROR_INVALID_LANDMARKS);
  CHECK(r.message.find("unmatched landmark 6 is out of range") != std::string::npos);
}

TEST_CASE("SHREC pairs: consistent images and CIT", "[orbifold][shrec]") {
  const std::pair<int, int> pairs[] = {{381, 382}, {383, 384}, {381, 385}};
  std::vector<std::size_t> cones; // chosen automatically on the first pair
  for(const auto& pr : pairs) {
    Shrec a, b;
    if(!load_shrec(pr.first, a) || !load_shrec(pr.second, b))
      return;
    CIT::Orbifold_initialization_options o;
    o.cones = cones;
    Image_map ab = a.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
    Image_map ba = b.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
    // the images and the CIT, with the fallbacks of initialize_from_landmarks
    const auto t = std::chrono::steady_clock::now();
    Cit cit(a.mesh, b.mesh);
    REQUIRE(cit.error_code() == CIT::OK);
    CIT::Initialization_options io;
    io.fix_anchors = true;
    const CIT::Landmark_initialization_result lr = CIT::initialize_from_landmarks(
        cit, a.mesh, b.mesh, a.landmarks, b.landmarks, ab, ba, o, io);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    const CIT::Orbifold_initialization_result& r = lr.orbifold;
    INFO(pr.first << "-" << pr.second << ": " << r.message);
    REQUIRE(r.ok());
    if(cones.empty()) {
      CHECK(r.cones_chosen_automatically);
      cones = r.cones;
    }
    std::cout << "orbifold " << pr.first << "-" << pr.second << ": cones";
    for(std::size_t c : r.cones)
      std::cout << ' ' << c;
    std::cout << " (" << r.cone_trials << " trials), flipped " << r.flipped_triangles[0] << "/"
              << r.flipped_triangles[1] << ", collapsed " << r.collapsed_triangles[0] << "/"
              << r.collapsed_triangles[1] << ", min area ratio " << r.min_area_ratio[0] << "/"
              << r.min_area_ratio[1] << " (collapsed before reweighting "
              << r.collapsed_before_reweighting[0] << "/" << r.collapsed_before_reweighting[1]
              << ", " << r.reweighting_iterations[0] << "/" << r.reweighting_iterations[1]
              << " conductivity updates), unlocated " << r.unlocated_points[0] << "/"
              << r.unlocated_points[1] << ", landmark error mean " << r.landmark_error_mean
              << " max " << r.landmark_error_max << ", " << r.seconds << " s\n";
    check_images(a.mesh, b.mesh, ab);
    check_images(b.mesh, a.mesh, ba);
    // cones map exactly onto each other
    for(std::size_t c : r.cones) {
      const Face_location& l = ab[Mesh::Vertex_index(a.landmarks[c])];
      const auto h = halfedge(l.first, b.mesh);
      const Mesh::Vertex_index corners[3] = {source(h, b.mesh), target(h, b.mesh),
                                             target(next(h, b.mesh), b.mesh)};
      bool exact = false;
      for(int k = 0; k < 3; ++k)
        exact = exact || (l.second[k] == 1. && std::size_t(corners[k]) == b.landmarks[c]);
      CHECK(exact);
    }

    // A -> B -> A through the embeddings is the identity away from collapsed regions
    {
      O::Plain_mesh pm[2];
      REQUIRE(O::copy_mesh(a.mesh, get(CGAL::vertex_point, a.mesh), Cit::Traits(), pm[0]).ok());
      REQUIRE(O::copy_mesh(b.mesh, get(CGAL::vertex_point, b.mesh), Cit::Traits(), pm[1]).ok());
      O::Embedding emb[2];
      const Shrec* sh[2] = {&a, &b};
      // the embeddings of the images used (a fallback may have lowered the reweighting target)
      CIT::Orbifold_initialization_options used = o;
      used.reweighting_target_area_ratio = lr.reweighting_target_area_ratio;
      for(int s = 0; s < 2; ++s) {
        std::vector<int> c;
        for(std::size_t i : r.cones)
          c.push_back(int(sh[s]->landmarks[i]));
        CIT::Error_code st;
        REQUIRE(O::embed(pm[s], c, used, emb[s], st).empty());
      }
      for(int s = 0; s < 2; ++s) {
        std::vector<std::pair<int, std::array<double, 3>>> img;
        O::map_vertices(emb[s], emb[1 - s], {}, img);
        // faces of small relative area around each vertex of the source
        const double small = 1e-8;
        const double mean = [&] {
          double t = 0;
          for(double x : emb[s].area)
            t += std::abs(x);
          return t / double(emb[s].area.size());
        }();
        std::vector<char> near_collapse(img.size(), 0);
        for(std::size_t f = 0; f < emb[s].area.size(); ++f)
          if(std::abs(emb[s].area[f]) < small * mean)
            for(int v : pm[s].corners[f])
              near_collapse[std::size_t(v)] = 1;
        const double mean_other = [&] {
          double t = 0;
          for(double x : emb[1 - s].area)
            t += std::abs(x);
          return t / double(emb[1 - s].area.size());
        }();
        std::size_t checked = 0, skipped = 0;
        double worst = 0;
        for(std::size_t v = 0; v < img.size(); ++v) {
          const int f = img[v].first;
          if(near_collapse[v] || std::abs(emb[1 - s].area[std::size_t(f)]) < small * mean_other) {
            ++skipped;
            continue;
          }
          const auto q = emb[1 - s].point(f, img[v].second);
          int g = -1;
          std::array<double, 3> w = {{1, 0, 0}};
          emb[s].locate(q[0], q[1], g, w);
          const O::P3 p = O::point_on(pm[s], g, w);
          worst = (std::max)(worst,
                             std::sqrt(CGAL::squared_distance(p, pm[s].sm.point(O::Sv(int(v))))) /
                                 pm[s].diagonal);
          ++checked;
        }
        std::cout << "  composition " << (s == 0 ? "A->B->A" : "B->A->B") << ": " << checked
                  << " vertices checked, " << skipped << " near collapsed triangles skipped, "
                  << "max error " << worst << " of the diagonal\n";
        CHECK(worst <= 1e-9);
        CHECK(skipped * 20 < img.size());
      }
    }

    std::cout << "  CIT: " << CIT::get_error_message(lr.cit_status) << " " << cit.message() << " ("
              << lr.cit_builds << " build(s), " << lr.reweighting_fallbacks
              << " reweighting fallback(s), reweighting target " << lr.reweighting_target_area_ratio
              << ", energy " << cit.energy() << ", " << seconds << " s)\n";
    // the conductivity updates remove the collapsed triangles of protrusions without a cone
    CHECK(r.collapsed_triangles[0] + r.collapsed_triangles[1] == 0);
    CHECK(lr.ok());
    CHECK(cit.is_valid(ab, ba, &std::cerr));
    CHECK(lr.cone_retries == 0); // the preferred cones of the first pair work for all three
  }
}

TEST_CASE("SHREC stress images: the CIT builds from uneven initializer images",
          "[orbifold][shrec][repair]") {
  // images of the initializer that leave incompatible patches after flips and merges (issue 18,
  // part 2): the plain Tutte images of 382/384 (82 incompatible edges) and the reweighted ones of
  // 381/384 (8); the patch repair builds the CIT from both
  struct Case
  {
    int a, b;
    bool reweighted;
  };
  for(const Case& k : {Case{381, 384, true}, Case{382, 384, false}}) {
    Shrec a, b;
    if(!load_shrec(k.a, a) || !load_shrec(k.b, b))
      return;
    CIT::Orbifold_initialization_options o;
    if(!k.reweighted)
      o.max_reweighting_iterations = 0;
    Image_map ab = a.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
    Image_map ba = b.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
    const CIT::Orbifold_initialization_result r = CIT::compute_orbifold_initial_images(
        a.mesh, b.mesh, a.landmarks, b.landmarks, ab, ba, o, get(CGAL::vertex_point, a.mesh),
        get(CGAL::vertex_point, b.mesh));
    INFO(k.a << "-" << k.b << (k.reweighted ? " reweighted: " : " tutte: ") << r.message);
    REQUIRE(r.ok());
    Cit cit(a.mesh, b.mesh);
    CIT::Initialization_options io;
    io.fix_anchors = true;
    const CIT::Error_code ec = cit.initialize(ab, ba, io);
    INFO(cit.message());
    REQUIRE(ec == CIT::OK);
    std::ostringstream os;
    const bool valid = cit.is_valid(ab, ba, &os);
    INFO(os.str());
    CHECK(valid);
    const auto& st = cit.statistics();
    WARN(k.a << "-" << k.b << (k.reweighted ? " reweighted" : " tutte") << ": " << st.repair_rounds
             << " repair round(s), " << st.repaired_images << " images repaired, energy "
             << cit.energy());
    // the cones stay anchors at their partners
    for(std::size_t c : r.cones) {
      const int v = int(a.landmarks[c]);
      CHECK(cit.corresponding_vertex(0, v) == int(b.landmarks[c]));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Lowering the distortion of the orbifold embeddings (internal/seamless_distortion.h)

namespace {

// Checks a density's gradient and projected Hessian against finite differences at Jacobians
// where its Hessian is positive definite (the projection then leaves it unchanged) and
// elsewhere (the projection is then positive semi-definite).
template <class Density>
void check_density_derivatives(const Density& density) {
  const std::array<double, 4> points[] = {
      {{1.1, 0.05, -0.02, 0.95}}, {{0.8, 0.1, 0.0, 1.3}}, {{3.0, 2.5, 0.1, 0.2}}};
  for(const auto& j : points) {
    double f = 0;
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
    REQUIRE(density(j, f, &g, &H));
    const double h = 1e-6;
    Eigen::Matrix4d H_fd;
    for(int i = 0; i < 4; ++i) {
      std::array<double, 4> jp = j, jm = j;
      jp[std::size_t(i)] += h;
      jm[std::size_t(i)] -= h;
      double fp = 0, fm = 0;
      Eigen::Vector4d gp = Eigen::Vector4d::Zero(), gm = Eigen::Vector4d::Zero();
      REQUIRE(density(jp, fp, &gp, nullptr));
      REQUIRE(density(jm, fm, &gm, nullptr));
      CHECK((fp - fm) / (2 * h) == Approx(g[i]).epsilon(1e-6).margin(1e-7));
      H_fd.col(i) = (gp - gm) / (2 * h);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> exact(0.5 * (H_fd + H_fd.transpose()));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> projected(H);
    CHECK(projected.eigenvalues().minCoeff() >= -1e-9);
    if(exact.eigenvalues().minCoeff() > 1e-6) {
      INFO("J = " << j[0] << " " << j[1] << " " << j[2] << " " << j[3]);
      CHECK((H - H_fd).norm() <= 1e-5 * H.norm());
    }
  }
}

} // namespace

TEST_CASE("symmetric Dirichlet density: value, gradient and Hessian", "[orbifold][distortion]") {
  namespace O = CIT::internal::Orbifold;
  double f = 0;
  // the identity and any rotation: the minimum 4 with a zero gradient
  for(double angle : {0., 0.7, 2.5}) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    REQUIRE(O::symmetric_dirichlet_density({{c, -s, s, c}}, f, &g, nullptr));
    CHECK(f == Approx(4.));
    CHECK(g.norm() == Approx(0.).margin(1e-12));
  }
  // flipped and collapsed Jacobians are refused
  CHECK(!O::symmetric_dirichlet_density({{1, 0, 0, -1}}, f, nullptr, nullptr));
  CHECK(!O::symmetric_dirichlet_density({{1, 2, 2, 4}}, f, nullptr, nullptr));
  check_density_derivatives(
      [](const std::array<double, 4>& j, double& v, Eigen::Vector4d* g, Eigen::Matrix4d* H) {
        return O::symmetric_dirichlet_density(j, v, g, H);
      });
}

TEST_CASE("conformal density: value, gradient and Hessian", "[orbifold][distortion]") {
  namespace O = CIT::internal::Orbifold;
  double f = 0;
  for(double w : {0., 0.1, 1.}) {
    // a similarity: MIPS 2, the area term 2 w at unit area, zero gradient there
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    REQUIRE(O::conformal_density({{0.6, -0.8, 0.8, 0.6}}, w, f, &g, nullptr));
    CHECK(f == Approx(2 + 2 * w));
    CHECK(g.norm() == Approx(0.).margin(1e-12));
    // a scaled rotation keeps MIPS at 2
    REQUIRE(O::conformal_density({{2, 0, 0, 2}}, w, f, nullptr, nullptr));
    CHECK(f == Approx(2 + w * (4 + 0.25)));
    CHECK(!O::conformal_density({{1, 0, 0, -1}}, w, f, nullptr, nullptr));
    check_density_derivatives(
        [w](const std::array<double, 4>& j, double& v, Eigen::Vector4d* g, Eigen::Matrix4d* H) {
          return O::conformal_density(j, w, v, g, H);
        });
  }
}

namespace {

// A planar n x n grid of unit squares as a seamless mesh: boundary vertices are constants, the
// interior ones variables (numbered from `first`), started displaced by `shear` (a valid,
// distorted layout).
void make_grid(int n,
               int first,
               double shear,
               CIT::internal::Orbifold::Seamless_mesh& m,
               std::vector<double>& start,
               std::vector<int>& variable_of) {
  namespace O = CIT::internal::Orbifold;
  auto index = [n](int i, int j) { return j * (n + 1) + i; };
  variable_of.assign(std::size_t((n + 1) * (n + 1)), -1);
  int count = 0;
  for(int j = 1; j < n; ++j)
    for(int i = 1; i < n; ++i)
      variable_of[std::size_t(index(i, j))] = first + count++;
  start.assign(2 * std::size_t(count), 0.);
  auto position = [&](int i, int j) {
    const bool inside = i > 0 && j > 0 && i < n && j < n;
    const double x = i, y = j;
    // inside: a smooth shear that keeps the layout valid
    return std::array<double, 2>{
        {x + (inside ? shear * std::sin(3.14159 * y / n) * std::sin(3.14159 * x / n) : 0.), y}};
  };
  for(int j = 1; j < n; ++j)
    for(int i = 1; i < n; ++i) {
      const int v = variable_of[std::size_t(index(i, j))] - first;
      const auto p = position(i, j);
      start[2 * std::size_t(v)] = p[0];
      start[2 * std::size_t(v) + 1] = p[1];
    }
  m.corners.clear();
  m.inverse_reference.clear();
  m.weight.clear();
  auto corner = [&](int i, int j) {
    O::Seam_corner c;
    c.variable = variable_of[std::size_t(index(i, j))];
    if(c.variable < 0) {
      c.motion.tx = i;
      c.motion.ty = j;
    }
    return c;
  };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      // two triangles per square, reference: the undistorted grid (legs 1, 1)
      m.corners.push_back({{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1)}});
      m.inverse_reference.push_back({{1, -1, 0, 1}}); // inverse of [[1, 1], [0, 1]]
      m.corners.push_back({{corner(i, j), corner(i + 1, j + 1), corner(i, j + 1)}});
      m.inverse_reference.push_back({{1, 0, -1, 1}}); // inverse of [[1, 0], [1, 1]]
    }
  m.weight.assign(m.corners.size(), 1. / double(m.corners.size()));
  m.length_scale = n;
}

} // namespace

TEST_CASE("seamless distortion minimizer: no flips, lower energy, exact links",
          "[orbifold][distortion]") {
  namespace O = CIT::internal::Orbifold;
  O::Seamless_mesh m[2];
  std::vector<double> start[2];
  std::vector<int> variable_of[2];
  const int n = 8;
  make_grid(n, 0, 0.9, m[0], start[0], variable_of[0]);
  const int count = int(start[0].size() / 2);
  make_grid(n, count, -0.7, m[1], start[1], variable_of[1]);
  Eigen::VectorXd x(2 * 2 * count);
  for(int k = 0; k < 2 * count; ++k) {
    x[k] = start[0][std::size_t(k)];
    x[2 * count + k] = start[1][std::size_t(k)];
  }
  // one link: grid 1's vertex (5, 4) onto grid 0's vertex (3, 3)
  O::Landmark_link link;
  link.a = variable_of[0][std::size_t(3 * (n + 1) + 3)];
  link.b = variable_of[1][std::size_t(4 * (n + 1) + 5)];
  link.length_scale = n;
  O::Seamless_distortion_minimizer minimizer({&m[0], &m[1]}, {link}, std::size_t(2 * count));
  const double e0 = minimizer.mesh_energy(0, x), e1 = minimizer.mesh_energy(1, x);
  REQUIRE(std::isfinite(e0));
  REQUIRE(std::isfinite(e1));
  CHECK(e0 > 4 + 1e-3);
  const O::Distortion_report report = minimizer.minimize(x, O::Distortion_options());
  REQUIRE(report.ok);
  CHECK(report.initial_energy == Approx(e0 + e1));
  CHECK(report.links_snapped == 1);
  CHECK(minimizer.link_residual(link, x) == 0.);
  CHECK(report.penalty_stages >= 1);
  // every triangle positively oriented, the energies finite and at least 4
  for(int k = 0; k < 2; ++k) {
    CHECK(report.mesh_energy[std::size_t(k)] >= 4.);
    CHECK(std::isfinite(report.mesh_energy[std::size_t(k)]));
  }
  // grid 0 alone would go back to the undistorted grid (energy 4); with the link its energy
  // stays above, but the sum is below the start
  CHECK(report.energy < e0 + e1);
  // without links: both grids relax to the reference (energy 4 each)
  Eigen::VectorXd y(2 * count);
  for(int k = 0; k < 2 * count; ++k)
    y[k] = start[0][std::size_t(k)];
  O::Seamless_distortion_minimizer alone({&m[0]}, {}, std::size_t(count));
  const O::Distortion_report r0 = alone.minimize(y, O::Distortion_options());
  REQUIRE(r0.ok);
  CHECK(r0.energy == Approx(4.).epsilon(1e-6));
  CHECK(r0.links_snapped == 0);
}

TEST_CASE("distortion stages: the usable stage of lowest cost is the result",
          "[orbifold][distortion]") {
  Mesh a, b;
  CIT::make_ellipsoid(a, 2, 1., 0.8, 0.6);
  CIT::make_bumpy_sphere(b, 2, 0.15, 2.);
  Image_map ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Image_map ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  const std::vector<std::size_t> landmarks = {0, 3, 5, 8, 10};
  CIT::Orbifold_initialization_options o;
  o.minimize_distortion = true;
  o.distortion_area_weights = {1e-1, 1e-2, 1e-3, 0.};
  o.cones = {0, 1, 2, 3};
  // each offer's images, and a verdict per stage
  std::vector<std::vector<Face_location>> offered;
  std::vector<CIT::Orbifold_stage_assessment> verdicts(4);
  verdicts[0].usable = true;
  verdicts[0].cost = 5;
  verdicts[1].usable = true;
  verdicts[1].cost = 3;
  verdicts[2].usable = false;
  verdicts[3].usable = true;
  verdicts[3].cost = 4;
  auto run = [&]() {
    offered.clear();
    return CIT::compute_orbifold_initial_images(
        a, b, landmarks, landmarks, ab, ba, o, get(CGAL::vertex_point, a),
        get(CGAL::vertex_point, b), std::function<CIT::Orbifold_stage_assessment()>([&]() {
          std::vector<Face_location> images;
          for(auto v : vertices(a))
            images.push_back(ab[v]);
          offered.push_back(images);
          return verdicts[(std::min)(offered.size() - 1, verdicts.size() - 1)];
        }));
  };
  auto maps_hold = [&](const std::vector<Face_location>& images) {
    std::size_t i = 0;
    for(auto v : vertices(a))
      if(!(ab[v] == images[i++]))
        return false;
    return true;
  };
  // all stages run; stage 2 (cost 3) is kept, written again and offered once more
  CIT::Orbifold_initialization_result r = run();
  REQUIRE(r.ok());
  CHECK(r.distortion_stages == 4);
  CHECK(r.distortion_stage_kept == 2);
  CHECK(r.distortion_area_weight == 1e-2);
  REQUIRE(offered.size() == 5);
  CHECK(maps_hold(offered[1]));
  CHECK(offered[4] == offered[1]);
  CHECK(!(offered[1] == offered[3])); // the stages do move the images
  // a stop ends the minimization; the stage kept is then the last offered: no second offer
  verdicts[1].stop = true;
  r = run();
  CHECK(r.distortion_stages == 2);
  CHECK(r.distortion_stage_kept == 2);
  CHECK(offered.size() == 2);
  CHECK(maps_hold(offered[1]));
  // nothing usable: the last stage is the result
  for(auto& v : verdicts)
    v = CIT::Orbifold_stage_assessment();
  r = run();
  CHECK(r.distortion_stages == 4);
  CHECK(r.distortion_stage_kept == 4);
  CHECK(offered.size() == 4);
  CHECK(maps_hold(offered[3]));
  // the test of a bool: the first stage accepted
  std::size_t calls = 0;
  r = CIT::compute_orbifold_initial_images(a, b, landmarks, landmarks, ab, ba, o,
                                           get(CGAL::vertex_point, a), get(CGAL::vertex_point, b),
                                           std::function<bool()>([&]() { return ++calls == 3; }));
  CHECK(calls == 3);
  CHECK(r.distortion_stage_kept == 3);
  CHECK(r.distortion_area_weight == 1e-3);
}

TEST_CASE("SHREC pair: low-distortion embeddings with every landmark matched",
          "[orbifold][distortion][shrec]") {
  Shrec a, b;
  if(!load_shrec(384, a) || !load_shrec(381, b))
    return;
  CIT::Orbifold_initialization_options o;
  Image_map ab = a.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Image_map ba = b.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  const CIT::Orbifold_initialization_result tutte =
      CIT::compute_orbifold_initial_images(a.mesh, b.mesh, a.landmarks, b.landmarks, ab, ba, o);
  REQUIRE(tutte.ok());
  CHECK(tutte.distortion_iterations == 0);
  CHECK(tutte.embedding_energy == tutte.tutte_energy);
  o.minimize_distortion = true;
  o.cones = tutte.cones;
  o.distortion_area_weights = {0.1}; // one conformal stage (all of them: see the next test)
  const CIT::Orbifold_initialization_result r =
      CIT::compute_orbifold_initial_images(a.mesh, b.mesh, a.landmarks, b.landmarks, ab, ba, o);
  INFO(r.message);
  REQUIRE(r.ok());
  REQUIRE(r.message.empty());
  std::cout << "distortion 384-381: Tutte " << r.tutte_energy[0] << "/" << r.tutte_energy[1]
            << " -> " << r.embedding_energy[0] << "/" << r.embedding_energy[1] << " in "
            << r.distortion_iterations << " iterations, min area ratio " << r.min_area_ratio[0]
            << "/" << r.min_area_ratio[1] << ", matched " << r.matched_landmarks << ", "
            << r.seconds << " s\n";
  // bijective embeddings: nothing flipped or collapsed, lower energies
  for(int s = 0; s < 2; ++s) {
    CHECK(r.flipped_triangles[std::size_t(s)] == 0);
    CHECK(r.collapsed_triangles[std::size_t(s)] == 0);
    CHECK(r.min_area_ratio[std::size_t(s)] > 0);
    CHECK(r.embedding_energy[std::size_t(s)] >= 4.);
    CHECK(r.embedding_energy[std::size_t(s)] < r.tutte_energy[std::size_t(s)]);
    CHECK(r.unlocated_points[std::size_t(s)] == 0);
  }
  CHECK(r.tutte_energy == tutte.tutte_energy);
  CHECK(r.distortion_stages == 1);
  CHECK(r.distortion_area_weight == 0.1);
  // every landmark maps exactly onto its partner, vertex to vertex, both ways
  CHECK(r.matched_landmarks == a.landmarks.size());
  CHECK(r.landmark_error_max <= 1e-9);
  for(std::size_t i = 0; i < a.landmarks.size(); ++i)
    for(int s = 0; s < 2; ++s) {
      const Mesh& src = s == 0 ? a.mesh : b.mesh;
      const Mesh& dst = s == 0 ? b.mesh : a.mesh;
      const Image_map& img = s == 0 ? ab : ba;
      const std::size_t from = (s == 0 ? a : b).landmarks[i], to = (s == 0 ? b : a).landmarks[i];
      const Face_location& l = img[Mesh::Vertex_index(Mesh::size_type(from))];
      const auto h = halfedge(l.first, dst);
      const Mesh::Vertex_index corners[3] = {source(h, dst), target(h, dst),
                                             target(next(h, dst), dst)};
      bool exact = false;
      for(int k = 0; k < 3; ++k)
        exact = exact || (std::size_t(corners[k]) == to && l.second[std::size_t(k)] == 1.);
      INFO("landmark " << i << " of " << (s == 0 ? "A" : "B"));
      CHECK(exact);
      (void)src;
    }
  check_images(a.mesh, b.mesh, ab);
  check_images(b.mesh, a.mesh, ba);
  // the two directions are one bijection: every vertex of A lies in the image (on A) of the face
  // of B it maps into. That image is the face's corners' images joined through the orbifold,
  // which the straight chords between the corner images only approximate where the map is
  // strongly distorted, so the test is that the vertex is at most twice the longest chord plus
  // its own longest edge away from the nearest corner image (a vertex located in the wrong copy
  // of the other embedding would be a part of the model away)
  auto point_of = [](const Mesh& m, const Face_location& l) {
    const auto h = halfedge(l.first, m);
    const K::Point_3 p[3] = {m.point(source(h, m)), m.point(target(h, m)),
                             m.point(target(next(h, m), m))};
    return K::Point_3(l.second[0] * p[0].x() + l.second[1] * p[1].x() + l.second[2] * p[2].x(),
                      l.second[0] * p[0].y() + l.second[1] * p[1].y() + l.second[2] * p[2].y(),
                      l.second[0] * p[0].z() + l.second[1] * p[1].z() + l.second[2] * p[2].z());
  };
  std::size_t outside = 0;
  for(auto v : vertices(a.mesh)) {
    const Face_location& l = ab[v];
    const auto h = halfedge(l.first, b.mesh);
    const Mesh::Vertex_index corners[3] = {source(h, b.mesh), target(h, b.mesh),
                                           target(next(h, b.mesh), b.mesh)};
    K::Point_3 q[3];
    for(int k = 0; k < 3; ++k)
      q[k] = point_of(a.mesh, ba[corners[k]]);
    double nearest = std::numeric_limits<double>::infinity(), longest = 0;
    for(int k = 0; k < 3; ++k) {
      nearest = (std::min)(nearest, std::sqrt(CGAL::squared_distance(q[k], a.mesh.point(v))));
      longest = (std::max)(longest, std::sqrt(CGAL::squared_distance(q[k], q[(k + 1) % 3])));
    }
    double own = 0;
    for(auto hv : halfedges_around_target(halfedge(v, a.mesh), a.mesh))
      own = (std::max)(own, std::sqrt(CGAL::squared_distance(a.mesh.point(source(hv, a.mesh)),
                                                             a.mesh.point(v))));
    if(nearest > 2 * longest + own)
      ++outside;
  }
  CHECK(outside == 0);
}

TEST_CASE("SHREC pair: CIT from the low-distortion images, every landmark an anchor",
          "[orbifold][distortion][shrec]") {
  Shrec a, b;
  if(!load_shrec(384, a) || !load_shrec(381, b))
    return;
  CIT::Orbifold_initialization_options o;
  o.minimize_distortion = true;
  o.fallback_reweighting_target_area_ratios.clear();
  Image_map ab = a.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Image_map ba = b.mesh.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
  Cit cit(a.mesh, b.mesh);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  const CIT::Landmark_initialization_result lr =
      CIT::initialize_from_landmarks(cit, a.mesh, b.mesh, a.landmarks, b.landmarks, ab, ba, o, io);
  const CIT::Orbifold_initialization_result& r = lr.orbifold;
  INFO(r.message << " / " << cit.message());
  REQUIRE(lr.ok());
  std::cout << "low-distortion CIT 384-381: " << r.distortion_stages << " stages (kept "
            << r.distortion_stage_kept << ", area weight " << r.distortion_area_weight << "), "
            << lr.cit_builds << " builds, energy " << cit.energy() << ", matched "
            << r.matched_landmarks << ", " << lr.seconds << " s\n";
  // one build per stage, the stages in order of decreasing weight, stopped at the first CIT
  // built without the repair; the stage of lowest energy built again unless it is the last
  REQUIRE(r.distortion_stage_kept >= 1);
  CHECK(r.distortion_stage_kept <= r.distortion_stages);
  CHECK(lr.cit_builds ==
        r.distortion_stages + (r.distortion_stage_kept < r.distortion_stages ? 1 : 0));
  CHECK(r.distortion_area_weight == o.distortion_area_weights[r.distortion_stage_kept - 1]);
  CHECK(r.matched_landmarks == a.landmarks.size());
  CHECK(r.landmark_error_max <= 1e-9);
  for(int s = 0; s < 2; ++s) {
    CHECK(r.flipped_triangles[std::size_t(s)] == 0);
    CHECK(r.collapsed_triangles[std::size_t(s)] == 0);
  }
  CHECK(cit.is_valid(ab, ba, &std::cerr));
  CHECK(std::isfinite(cit.energy()));
  // every landmark is an anchor on both sides (input vertices keep their index)
  for(std::size_t i = 0; i < a.landmarks.size(); ++i) {
    INFO("landmark " << i);
    CHECK(cit.vertex_kind(0, int(a.landmarks[i])) == Cit::ANCHOR);
    CHECK(cit.vertex_kind(1, int(b.landmarks[i])) == Cit::ANCHOR);
  }
}
