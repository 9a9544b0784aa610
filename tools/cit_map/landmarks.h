// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map inputs: landmarks instead of vertex images. The initial images come from orbifold
// Tutte embeddings of both meshes (CIT::initialize_from_landmarks(), which also probes that a
// CIT builds from them), are described in report.json ("initialization", "landmark_error") and
// written to OUT/AtoB_initial.txt and OUT/BtoA_initial.txt, which the run then reads.
#ifndef CIT_MAP_LANDMARKS_H
#define CIT_MAP_LANDMARKS_H

#include "types.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace cit_map {

typedef CIT::IO::Landmark_read_result Landmarks;

// "initialization" of report.json: how the images were computed from the landmarks
inline Json initialization_to_json(const CIT::Landmark_initialization_result& lr,
                                   const CIT::Orbifold_initialization_options& oo,
                                   const Landmarks& la,
                                   const Landmarks& lb,
                                   bool low_distortion) {
  const CIT::Orbifold_initialization_result& r = lr.orbifold;
  Json ij = Json::object();
  ij["status"] = r.ok() ? "ok" : "failed";
  ij["message"] = r.message;
  ij["orbifold_type"] = CIT::orbifold_type_name(r.orbifold_type);
  ij["weights"] = oo.weight_type == CGAL::Surface_mesh_parameterization::Mean_value ? "mean_value"
                                                                                    : "cotangent";
  Json cones = Json::array(), cva = Json::array(), cvb = Json::array();
  for(std::size_t c : r.cones) {
    cones.push_back(c);
    cva.push_back(la.indices[c]);
    cvb.push_back(lb.indices[c]);
  }
  ij["cones"] = cones;
  ij["cone_vertices_a"] = cva;
  ij["cone_vertices_b"] = cvb;
  ij["cones_chosen_automatically"] = r.cones_chosen_automatically;
  ij["cone_trials"] = r.cone_trials;
  ij["cone_retries"] = lr.cone_retries;                   // subsets tried after failed CIT builds
  ij["reweighting_fallbacks"] = lr.reweighting_fallbacks; // images with fewer updates
  ij["reweighting_target_area_ratio"] = lr.reweighting_target_area_ratio; // of the images used
  ij["cit_builds"] = lr.cit_builds; // probe builds, until one succeeded
  // low-distortion: a cone subset again with the landmarks of its incompatible patches
  // left unmatched (rounds, and the landmarks, positions in the lists, of the images used)
  ij["unmatching_rounds"] = lr.unmatching_rounds;
  ij["unmatched_landmarks"] = lr.unmatched_landmarks;
  // low-distortion: no stage with the landmarks matched built; the cones only were matched
  ij["landmark_matching_abandoned"] = lr.landmark_matching_abandoned;
  // low-distortion: no stage built, the Tutte images were used
  ij["distortion_minimization_abandoned"] = lr.distortion_minimization_abandoned;
  ij["total_seconds"] = lr.seconds; // all image computations and probe builds
  auto per_side = [&](const char* key, const auto& values) {
    ij[key]["a"] = values[0];
    ij[key]["b"] = values[1];
  };
  per_side("flipped_triangles", r.flipped_triangles);
  per_side("collapsed_triangles", r.collapsed_triangles);
  per_side("min_area_ratio", r.min_area_ratio);
  per_side("collapsed_before_reweighting", r.collapsed_before_reweighting);
  per_side("reweighting_iterations", r.reweighting_iterations);
  per_side("unlocated_points", r.unlocated_points);
  ij["seconds"] = r.seconds;
  ij["initial_map"] = low_distortion ? "low_distortion" : "tutte";
  per_side("tutte_energy", r.tutte_energy);
  per_side("embedding_energy", r.embedding_energy);
  ij["matched_landmarks"] = r.matched_landmarks;
  ij["distortion_iterations"] = r.distortion_iterations;
  ij["distortion_stages"] = r.distortion_stages;
  ij["distortion_stage_kept"] = r.distortion_stage_kept;
  ij["distortion_area_weight"] = r.distortion_area_weight;
  return ij;
}

// the line of the orbifold initialization
inline void print_orbifold_initialization(const std::string& prefix,
                                          const CIT::Orbifold_initialization_result& r) {
  std::cout << prefix << "orbifold initialization (" << CIT::orbifold_type_name(r.orbifold_type)
            << "): cones";
  for(std::size_t c : r.cones)
    std::cout << ' ' << c;
  std::cout << (r.cones_chosen_automatically
                    ? " (chosen automatically among " + std::to_string(r.cone_trials) + " subsets)"
                    : std::string())
            << ", flipped " << r.flipped_triangles[0] << "/" << r.flipped_triangles[1]
            << ", collapsed " << r.collapsed_triangles[0] << "/" << r.collapsed_triangles[1]
            << " (before the conductivity updates " << r.collapsed_before_reweighting[0] << "/"
            << r.collapsed_before_reweighting[1] << ", updates " << r.reweighting_iterations[0]
            << "/" << r.reweighting_iterations[1] << "), landmark error mean "
            << fixed(r.landmark_error_mean, 4) << " max " << fixed(r.landmark_error_max, 4) << ", "
            << fixed(r.seconds, 2) << " s\n";
}

// the lines of the fallbacks: the low-distortion stages, or the images computed again
inline void print_initialization_fallbacks(const std::string& prefix,
                                           const CIT::Landmark_initialization_result& lr,
                                           bool low_distortion) {
  const CIT::Orbifold_initialization_result& r = lr.orbifold;
  if(low_distortion && lr.distortion_minimization_abandoned) {
    std::cout << prefix
              << "low-distortion initial map: no stage of any cone subset built a CIT; the "
                 "orbifold Tutte images were computed instead ("
              << lr.cit_builds << " CIT builds in all): "
              << (lr.ok() ? std::string("built") : std::string("none built")) << ", "
              << fixed(lr.seconds, 2) << " s in all\n";
  } else if(low_distortion) {
    if(lr.landmark_matching_abandoned)
      std::cout << prefix
                << "low-distortion initial map: no stage of any cone subset built a CIT with "
                   "every landmark matched (nor with the landmarks of its incompatible patches "
                   "unmatched, "
                << lr.unmatching_rounds
                << " round(s)); the minimization was run again with the cones matched only "
                   "(the other landmarks are not anchors)\n";
    else if(!lr.unmatched_landmarks.empty()) {
      std::cout << prefix << "low-distortion initial map: no stage of cone subset "
                << lr.cone_retries + 1
                << " built a CIT with every landmark matched; built with the landmarks of its "
                   "incompatible patches unmatched (positions";
      for(std::size_t i : lr.unmatched_landmarks)
        std::cout << ' ' << i;
      std::cout << ", " << lr.unmatching_rounds << " round(s))\n";
    }
    std::ostringstream w;
    w << r.distortion_area_weight;
    std::cout << prefix << "low-distortion initial map: " << r.matched_landmarks
              << " landmarks matched exactly, " << r.distortion_stages << " stage(s), "
              << lr.cit_builds << " CIT build(s); "
              << (lr.ok() ? "built from stage " + std::to_string(r.distortion_stage_kept) +
                                " (area weight " + w.str() + ")"
                          : std::string("none built"))
              << ", embedding energies " << fixed(r.embedding_energy[0], 3) << "/"
              << fixed(r.embedding_energy[1], 3) << "\n";
  } else if(lr.cit_builds > 1) {
    std::ostringstream target;
    target << lr.reweighting_target_area_ratio;
    std::cout << prefix
              << "the CIT did not build from the first images: " << lr.reweighting_fallbacks
              << " recomputation(s) with fewer conductivity updates, " << lr.cone_retries
              << " more cone subset(s); "
              << (lr.ok() ? "built with reweighting target " + target.str()
                          : std::string("none built"))
              << ", " << fixed(lr.seconds, 2) << " s in all\n";
  }
  if(r.collapsed_triangles[0] + r.collapsed_triangles[1] > 0)
    std::cout << prefix
              << "warning: collapsed embedding triangles (a protrusion without a cone "
                 "shrinks exponentially); the CIT may fail there\n";
}

// Reads both landmark files and describes them in input.landmarks.
inline std::string read_landmark_files(Pair_run& run, Landmarks& la, Landmarks& lb) {
  la = CIT::IO::read_landmarks(run.in.landmarks_a, run.a);
  if(!la.ok())
    return la.message;
  lb = CIT::IO::read_landmarks(run.in.landmarks_b, run.b);
  if(!lb.ok())
    return lb.message;
  for(std::size_t i = 0; i < la.indices.size() && i < lb.indices.size(); ++i)
    run.landmark_pairs.emplace_back(int(la.indices[i]), int(lb.indices[i]));
  if(!run.opt.quiet)
    std::cout << run.prefix << "landmarks: " << run.in.landmarks_a << " (" << la.indices.size()
              << ", " << CIT::IO::landmark_format_name(la.format) << "), " << run.in.landmarks_b
              << " (" << lb.indices.size() << ", " << CIT::IO::landmark_format_name(lb.format)
              << ")\n";
  Json lj = Json::object();
  const std::pair<const std::string*, const Landmarks*> sides[] = {{&run.in.landmarks_a, &la},
                                                                   {&run.in.landmarks_b, &lb}};
  for(int s = 0; s < 2; ++s) {
    Json& side = lj[s == 0 ? "a" : "b"];
    side["file"] = *sides[s].first;
    side["format"] = CIT::IO::landmark_format_name(sides[s].second->format);
    side["count"] = sides[s].second->indices.size();
  }
  run.input()["landmarks"] = lj;
  return std::string();
}

// The landmark input: reads the landmarks, computes the initial images and writes them to
// OUT/*_initial.txt, which become run.map_ab and run.map_ba.
inline std::string initialize_images_from_landmarks(Pair_run& run) {
  Landmarks la, lb;
  const std::string error = read_landmark_files(run, la, lb);
  if(!error.empty())
    return error;
  Mesh& a = run.a;
  Mesh& b = run.b;
  CIT::Orbifold_initialization_options oo;
  oo.cones = run.opt.cones;
  oo.minimize_distortion = run.opt.low_distortion_initial_map;
  if(!run.opt.quiet) // one line per CIT build of the search on stderr: it can take minutes
    oo.cit_build_progress = [&run](const CIT::Landmark_initialization_progress& p) {
      std::ostringstream line;
      line << run.prefix << "initial map: CIT build " << p.cit_builds << " (cone subset "
           << p.cone_subset + 1 << ", "
           << (!p.distortion_minimization ? "Tutte images"
               : !p.landmarks_matched     ? "a low-distortion stage, cones matched only"
               : p.unmatched_landmarks > 0
                   ? "a low-distortion stage, " + std::to_string(p.unmatched_landmarks) +
                         " landmark(s) unmatched"
                   : std::string("a low-distortion stage"))
           << "): ";
      if(p.cit_status == CIT::OK)
        line << "built, energy " << std::setprecision(6) << p.cit_energy;
      else if(p.incompatible_edges > 0)
        line << "not built, " << p.incompatible_edges << " incompatible edges";
      else
        line << "not built (" << CIT::get_error_message(p.cit_status) << ")";
      line << "  elapsed " << std::fixed << std::setprecision(1) << p.seconds << " s\n";
      std::cerr << line.str() << std::flush;
    };
  Image_map init_ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:orb").first;
  Image_map init_ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:orb").first;
  // the images and a probe CIT: if no CIT can be built from the images, they are computed
  // again with fewer conductivity updates, then (automatic cones) with the next cone subsets
  Cit probe(a, b);
  CIT::Initialization_options probe_options;
  probe_options.fix_anchors = true;
  probe_options.flip_toward_other_metric = run.opt.other_metric_flips;
  const CIT::Landmark_initialization_result lr = CIT::initialize_from_landmarks(
      probe, a, b, la.indices, lb.indices, init_ab, init_ba, oo, probe_options);
  const CIT::Orbifold_initialization_result& r = lr.orbifold;
  const bool low_distortion = run.opt.low_distortion_initial_map;
  run.report["initialization"] = initialization_to_json(lr, oo, la, lb, low_distortion);
  if(!r.ok())
    return "orbifold initialization: " + r.message;
  Json& le = run.report["landmark_error"];
  le = Json::object();
  le["landmarks"] = r.number_of_error_landmarks;
  le["mean"] = r.landmark_error_mean;
  le["max"] = r.landmark_error_max;
  if(!run.opt.quiet) {
    print_orbifold_initialization(run.prefix, r);
    print_initialization_fallbacks(run.prefix, lr, low_distortion);
  }
  run.map_ab = (run.out_dir / "AtoB_initial.txt").string();
  run.map_ba = (run.out_dir / "BtoA_initial.txt").string();
  if(!CIT::IO::write_vertex_images(run.map_ab, a, b, init_ab) ||
     !CIT::IO::write_vertex_images(run.map_ba, b, a, init_ba))
    return "cannot write " + run.map_ab + " or " + run.map_ba;
  return std::string();
}

} // namespace cit_map

#endif // CIT_MAP_LANDMARKS_H
