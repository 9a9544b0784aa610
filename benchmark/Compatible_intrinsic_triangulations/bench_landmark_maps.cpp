// SPDX-License-Identifier: GPL-3.0-or-later
//
// Initial maps from landmarks on the SHREC pairs (all pairs of the given models), for three
// ways of computing them, and whether a CIT builds from each. Prints one JSON document:
// {"benchmark": "landmark_maps", "results": [{"pair", "variant", "ok", "cones", "seconds",
//  "copy_seconds" (the meshes copied for the embeddings), "tutte_energy": [A, B],
//  "embedding_energy": [A, B], "min_area_ratio": [A, B], "matched_landmarks", "landmarks",
//  "landmark_error_mean", "landmark_error_max", "chordal_map_energy", "distortion_stages",
//  "distortion_stage_kept", "area_weight", "cit_builds", "cit", "incompatible_edges", "cit_energy",
//  "repair_rounds", "repaired_images", "separated_images", "cit_seconds"},
//  ...]}
//
// Variants: "tutte" (orbifold Tutte, no conductivity update), "reweighted" (the default
// initialization), "low_distortion" (Orbifold_initialization_options::minimize_distortion with
// every landmark matched: the CIT is built from each stage's images until one builds without
// the patch repair, and the stage of lowest CIT energy is kept, as initialize_from_landmarks()
// does; "seconds" includes those builds), "symmetric_dirichlet" (the same with the symmetric
// Dirichlet energy in one stage, distortion_area_weights empty). `chordal_map_energy` is the
// area-weighted symmetric Dirichlet energy of the maps from the faces of A to the triangles
// spanned by their corners' images on B (the surfaces scaled to equal area): an estimate of the
// map's energy that needs no CIT.
//
// Usage: bench_landmark_maps [--data-dir DIR] [--models 381,382,383,384,385]
//                            [--variants tutte,reweighted,low_distortion,symmetric_dirichlet]
//                            [--repair-rounds N] (Initialization_options::patch_repair_rounds)

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Face_location;
typedef Mesh::Property_map<Mesh::Vertex_index, Face_location> Image_map;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for(std::string item; std::getline(ss, item, ',');)
    if(!item.empty())
      out.push_back(item);
  return out;
}

K::Point_3 point_of(const Mesh& m, const Face_location& l) {
  const auto h = halfedge(l.first, m);
  const K::Point_3 p[3] = {m.point(source(h, m)), m.point(target(h, m)),
                           m.point(target(next(h, m), m))};
  return K::Point_3(l.second[0] * p[0].x() + l.second[1] * p[1].x() + l.second[2] * p[2].x(),
                    l.second[0] * p[0].y() + l.second[1] * p[1].y() + l.second[2] * p[2].y(),
                    l.second[0] * p[0].z() + l.second[1] * p[1].z() + l.second[2] * p[2].z());
}

double area(const Mesh& m) {
  double s = 0;
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    s += std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                      m.point(target(next(h, m), m))));
  }
  return s;
}

// area-weighted symmetric Dirichlet energy of the maps from A's faces to their image triangles
double chordal_map_energy(const Mesh& a, const Mesh& b, const Image_map& ab) {
  const double k2 = area(a) / area(b); // B scaled to A's area
  double energy = 0, total = 0;
  for(auto f : faces(a)) {
    const auto h = halfedge(f, a);
    const K::Point_3 P[3] = {a.point(source(h, a)), a.point(target(h, a)),
                             a.point(target(next(h, a), a))};
    const K::Point_3 Q[3] = {point_of(b, ab[source(h, a)]), point_of(b, ab[target(h, a)]),
                             point_of(b, ab[target(next(h, a), a)])};
    double lp[3], lq[3];
    for(int i = 0; i < 3; ++i) {
      lp[i] = CGAL::squared_distance(P[(i + 1) % 3], P[(i + 2) % 3]);
      lq[i] = k2 * CGAL::squared_distance(Q[(i + 1) % 3], Q[(i + 2) % 3]);
    }
    const double ap = std::sqrt(CGAL::squared_area(P[0], P[1], P[2]));
    const double aq = k2 * std::sqrt(CGAL::squared_area(Q[0], Q[1], Q[2]));
    total += ap;
    if(!(aq > 0))
      return std::numeric_limits<double>::infinity();
    double j2 = 0, ji2 = 0; // cotangent formulas of |J|^2 and |J^-1|^2
    for(int i = 0; i < 3; ++i) {
      j2 += lq[i] * (lp[(i + 1) % 3] + lp[(i + 2) % 3] - lp[i]);
      ji2 += lp[i] * (lq[(i + 1) % 3] + lq[(i + 2) % 3] - lq[i]);
    }
    energy += ap * (j2 / (8 * ap * ap) + ji2 / (8 * aq * aq));
  }
  return energy / total;
}

std::string number(double x) {
  if(!std::isfinite(x))
    return "null";
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

} // namespace

int main(int argc, char** argv) {
  std::string data_dir = CIT_SHARED_DATA_DIR;
  std::vector<std::string> models = {"381", "382", "383", "384", "385"};
  std::vector<std::string> variants = {"tutte", "reweighted", "low_distortion"};
  int repair_rounds = CIT::Initialization_options().patch_repair_rounds;
  for(int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if(arg == "--data-dir")
      data_dir = argv[i + 1];
    else if(arg == "--models")
      models = split(argv[i + 1]);
    else if(arg == "--variants")
      variants = split(argv[i + 1]);
    else if(arg == "--repair-rounds")
      repair_rounds = std::atoi(argv[i + 1]);
    else {
      std::cerr << "unknown option " << arg << "\n";
      return 2;
    }
  }
  std::vector<Mesh> meshes(models.size());
  std::vector<std::vector<std::size_t>> landmarks(models.size());
  for(std::size_t i = 0; i < models.size(); ++i) {
    const std::string base = data_dir + "/shrec/" + models[i];
    if(!CGAL::IO::read_polygon_mesh(base + ".off", meshes[i])) {
      std::cerr << "cannot read " << base << ".off\n";
      return 1;
    }
    const CIT::IO::Landmark_read_result r = CIT::IO::read_landmarks(base + ".vts", meshes[i]);
    if(!r.ok()) {
      std::cerr << r.message << "\n";
      return 1;
    }
    landmarks[i] = r.indices;
  }
  std::cout << "{\"benchmark\": \"landmark_maps\", \"results\": [";
  bool first = true;
  for(std::size_t i = 0; i < models.size(); ++i)
    for(std::size_t j = i + 1; j < models.size(); ++j)
      for(const std::string& variant : variants) {
        Mesh a = meshes[i], b = meshes[j];
        Image_map ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
        Image_map ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:img").first;
        CIT::Orbifold_initialization_options o;
        if(variant == "tutte")
          o.max_reweighting_iterations = 0;
        else if(variant == "low_distortion")
          o.minimize_distortion = true;
        else if(variant == "symmetric_dirichlet") {
          o.minimize_distortion = true;
          o.distortion_area_weights.clear();
        } else if(variant != "reweighted") {
          std::cerr << "unknown variant " << variant << "\n";
          return 2;
        }
        // the CIT is built from every set of images written (each stage of the distortion
        // minimization, or the Tutte images) and assessed as initialize_from_landmarks() does
        Cit cit(a, b);
        CIT::Initialization_options io;
        io.fix_anchors = true;
        io.patch_repair_rounds = repair_rounds;
        CIT::Error_code ec = CIT::ERROR_NOT_COMPATIBLE;
        double cit_seconds = 0;
        std::size_t builds = 0;
        auto build = [&]() {
          const auto t0 = std::chrono::steady_clock::now();
          ec = cit.initialize(ab, ba, io);
          cit_seconds +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          ++builds;
          return CIT::assess_cit_build(cit, ec);
        };
        const CIT::Orbifold_initialization_result r = CIT::compute_orbifold_initial_images(
            a, b, landmarks[i], landmarks[j], ab, ba, o, get(CGAL::vertex_point, a),
            get(CGAL::vertex_point, b), std::function<CIT::Orbifold_stage_assessment()>(build));
        std::ostringstream os;
        os << (first ? "\n" : ",\n") << "{\"pair\": \"" << models[i] << "-" << models[j]
           << "\", \"variant\": \"" << variant << "\", \"ok\": " << (r.ok() ? "true" : "false");
        first = false;
        if(r.ok()) {
          os << ", \"cones\": [";
          for(std::size_t k = 0; k < r.cones.size(); ++k)
            os << (k ? ", " : "") << r.cones[k];
          os << "], \"seconds\": " << number(r.seconds)
             << ", \"copy_seconds\": " << number(r.copy_seconds) << ", \"tutte_energy\": ["
             << number(r.tutte_energy[0]) << ", " << number(r.tutte_energy[1])
             << "], \"embedding_energy\": [" << number(r.embedding_energy[0]) << ", "
             << number(r.embedding_energy[1]) << "], \"min_area_ratio\": ["
             << number(r.min_area_ratio[0]) << ", " << number(r.min_area_ratio[1])
             << "], \"matched_landmarks\": " << r.matched_landmarks
             << ", \"landmarks\": " << landmarks[i].size()
             << ", \"landmark_error_mean\": " << number(r.landmark_error_mean)
             << ", \"landmark_error_max\": " << number(r.landmark_error_max)
             << ", \"chordal_map_energy\": " << number(chordal_map_energy(a, b, ab))
             << ", \"distortion_stages\": " << r.distortion_stages
             << ", \"distortion_stage_kept\": " << r.distortion_stage_kept
             << ", \"area_weight\": " << number(r.distortion_area_weight)
             << ", \"cit_builds\": " << builds;
          os << ", \"cit\": \"" << (ec == CIT::OK ? "ok" : CIT::get_error_message(ec))
             << "\", \"incompatible_edges\": "
             << (ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY ? cit.number_of_incompatible_edges()
                                                            : 0)
             << ", \"cit_energy\": " << (ec == CIT::OK ? number(cit.energy()) : "null")
             << ", \"repair_rounds\": " << cit.statistics().repair_rounds
             << ", \"repaired_images\": " << cit.statistics().repaired_images
             << ", \"separated_images\": " << cit.statistics().separated_images
             << ", \"cit_seconds\": " << number(cit_seconds);
        } else {
          os << ", \"message\": \"" << r.message << "\"";
        }
        os << "}";
        std::cout << os.str() << std::flush;
      }
  std::cout << "\n]}\n";
  return 0;
}
