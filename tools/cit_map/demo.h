// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map inputs: the built-in demo pairs (--demo), generated with their vertex images into the
// output directory (A.off, B.off, AtoB.txt, BtoA.txt) and run from these files.
#ifndef CIT_MAP_DEMO_H
#define CIT_MAP_DEMO_H

#include "output_dir.h"
#include "run.h"
#include "types.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/demo_pair_of_genus.h>
#include <cit_support/demo_pairs.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>
#include <vector>

namespace cit_map {

// Generates the demo pair `kind` into `dir` (A.off, B.off, AtoB.txt, BtoA.txt) and runs it from
// these files, so that the run is exactly what a rerun with explicit files gives.
inline Run_result run_demo(const std::string& kind,
                           const fs::path& dir,
                           const Options& opt,
                           const std::string& label) {
  Run_result failed;
  failed.exit_code = EXIT_BAD_INPUT;
  failed.report["status"] = "input_error";
  auto fail = [&](const std::string& message) {
    std::cerr << program << ": error: " << (label.empty() ? "" : label + ": ") << message << '\n';
    failed.report["message"] = message;
    return failed;
  };
  const std::vector<std::string> files = {"A.off", "B.off", "AtoB.txt", "BtoA.txt"};
  const std::string error = prepare_output_dir(dir, files, {});
  if(!error.empty())
    return fail(error);

  const auto t0 = Clock::now();
  Mesh a, b;
  Image_map a_to_b = a.add_property_map<Mesh::Vertex_index, Face_location>("v:demo_image").first;
  Image_map b_to_a = b.add_property_map<Mesh::Vertex_index, Face_location>("v:demo_image").first;
  const int genus = demo_genus(kind);
  CGAL_assertion(genus < 2 ||
                 demo_minimum_faces(genus) == CIT::demo_pair_of_genus_minimum_faces(genus));
  std::string description;
  if(genus < 2) {
    CIT::Demo_pair_options demo_options;
    demo_options.target_faces = opt.demo_faces;
    description = genus == 0
                      ? CIT::make_demo_pair_genus0(a, b, a_to_b, b_to_a, demo_options).description
                      : CIT::make_demo_pair_genus1(a, b, a_to_b, b_to_a, demo_options).description;
  } else {
    CIT::Demo_pair_of_genus_options demo_options;
    demo_options.genus = genus;
    demo_options.target_faces = opt.demo_faces;
    demo_options.anchors = 4;
    description = CIT::make_demo_pair_of_genus(a, b, a_to_b, b_to_a, demo_options).description;
  }

  Pair_inputs in;
  in.mesh_a = (dir / "A.off").string();
  in.mesh_b = (dir / "B.off").string();
  in.map_ab = (dir / "AtoB.txt").string();
  in.map_ba = (dir / "BtoA.txt").string();
  in.demo_description = kind + ": " + description;
  const auto precision = CGAL::parameters::stream_precision(17);
  if(!CGAL::IO::write_polygon_mesh(in.mesh_a, a, precision))
    return fail("cannot write " + in.mesh_a);
  if(!CGAL::IO::write_polygon_mesh(in.mesh_b, b, precision))
    return fail("cannot write " + in.mesh_b);
  if(!CIT::IO::write_vertex_images(in.map_ab, a, b, a_to_b))
    return fail("cannot write " + in.map_ab);
  if(!CIT::IO::write_vertex_images(in.map_ba, b, a, b_to_a))
    return fail("cannot write " + in.map_ba);
  in.seconds_generate = seconds_since(t0);
  if(opt.verbose)
    std::cout << (label.empty() ? "" : label + ": ") << "demo " << in.demo_description
              << "; generated and written in " << fixed(in.seconds_generate, 3) << " s\n";
  return run_pair(in, dir, opt, label);
}

} // namespace cit_map

#endif // CIT_MAP_DEMO_H
