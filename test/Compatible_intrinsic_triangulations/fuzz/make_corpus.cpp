// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the seed corpus of the fuzz targets: make_corpus <output dir> [<shared data dir>].
// scripts/fuzz.sh corpus runs it to regenerate the committed corpus/ directory.
//
// The seeds are small on purpose (a fuzzer mutates small inputs faster, and they are committed):
// - hand-written edge cases of every format, one per class of error the readers report, and
//   valid files on the fixed meshes of the targets (fuzz_common.h);
// - files written by the library's own writers on those meshes and on generator meshes;
// - excerpts of the shared data (vase images and OBJ meshes, SHREC .vts landmarks), when the
//   shared data directory is given: the first lines as they are, and the same lines with their
//   indices remapped onto the fixed meshes, so that they are valid there and the fuzzer starts
//   from real-world number formatting.
// Seeds that are valid on the target's mesh are checked to read successfully, so a change of
// the fixtures that silently turns them into error cases is noticed.

#include "fuzz_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/generators.h>
#include <cit_support/uv_atlas.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace CITIO = CGAL::Compatible_intrinsic_triangulations::IO;
namespace fs = std::filesystem;
using namespace cit_fuzz;

using Loc = std::pair<F, std::array<K::FT, 3>>;
using P2 = K::Point_2;

fs::path out_root;
std::size_t seed_count = 0;
std::size_t seed_bytes = 0;

std::string seed_path(const std::string& target, const std::string& name) {
  return (out_root / target / name).string();
}

void write_seed(const std::string& target, const std::string& name, const std::string& contents) {
  std::ofstream out(seed_path(target, name), std::ios::binary);
  out << contents;
  CIT_FUZZ_CHECK(bool(out));
  ++seed_count;
  seed_bytes += contents.size();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
    lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  std::string f;
  while(in >> f)
    fields.push_back(f);
  return fields;
}

std::string first_lines(const std::string& text, std::size_t n) {
  std::string s;
  const std::vector<std::string> lines = lines_of(text);
  for(std::size_t i = 0; i < lines.size() && i < n; ++i)
    s += lines[i] + "\n";
  return s;
}

// ------------------------------------------------------------------------------------------
// vertex images (source: octahedron, target: vertex_image_target(), see fuzz_common.h)

bool vertex_images_ok(const std::string& name) {
  Mesh source = octahedron();
  const Mesh target = vertex_image_target();
  auto images = source.add_property_map<V, Loc>("v:image").first;
  const auto r =
      CITIO::read_vertex_images(seed_path("vertex_images", name), source, target, images);
  if(!r.ok())
    std::cerr << "vertex_images/" << name << ": " << r.message << '\n';
  return r.ok();
}

void vertex_image_seeds(const fs::path& shared) {
  const std::string t = "vertex_images";
  // One valid image of every kind (target vertices 2 and 4 are only incident to triangles): a
  // vertex point, an interior and a border edge point, a face
  // point, a face point snapped to an edge, and two vertex points in the same target face.
  const std::string valid = "0 2 1\n"
                            "1 1 0.25\n1 4 0.75\n"
                            "2 0 0.2\n2 2 0.3\n2 4 0.5\n"
                            "3 2 0.001\n3 1 0.499\n3 4 0.5\n"
                            "4 4 1\n"
                            "5 0 0.5\n5 2 0.5\n";
  write_seed(t, "valid_all_kinds.txt", valid);
  CIT_FUZZ_CHECK(vertex_images_ok("valid_all_kinds.txt"));

  // the same images as write_vertex_images() writes them (17 digits, canonical faces)
  {
    Mesh source = octahedron();
    const Mesh target = vertex_image_target();
    auto images = source.add_property_map<V, Loc>("v:image").first;
    CIT_FUZZ_CHECK(
        CITIO::read_vertex_images(seed_path(t, "valid_all_kinds.txt"), source, target, images)
            .ok());
    const std::string p = seed_path(t, "written_by_write_vertex_images.txt");
    CIT_FUZZ_CHECK(CITIO::write_vertex_images(p, source, target, images));
    ++seed_count;
    seed_bytes += fs::file_size(p);
    CIT_FUZZ_CHECK(vertex_images_ok("written_by_write_vertex_images.txt"));
  }

  // layout variations that are still valid
  write_seed(t, "valid_shuffled_crlf_tabs.txt",
             "\r\n5\t2\t0.5\r\n2 4 0.5\r\n4 4 1\r\n  1 4 0.75  \r\n0 2 1.0\r\n3 1 0.499\r\n"
             "2 0 0.2\r\n1 1 0.25\r\n3 4 0.5\r\n2 2 0.3\r\n3 2 0.001\r\n5 0 0.5\r\n\r\n");
  CIT_FUZZ_CHECK(vertex_images_ok("valid_shuffled_crlf_tabs.txt"));
  write_seed(t, "valid_duplicates_signs_exponents.txt",
             "+0 +2 1e0\n0 2 1\n1 1 2.5e-1\n1 4 +0.75\n2 0 0.2\n2 2 0.3\n2 4 5E-1\n2 4 0.5\n"
             "3 2 1e-3\n3 1 0.499\n3 4 0.5\n-0 4 1\n4 4 1\n5 0 0.5\n5 2 0.5\n");
  write_seed(t, "valid_no_final_newline.txt",
             valid.substr(0, valid.size() - 1)); // getline() still returns the last line

  // one file per class of error (each on top of otherwise valid lines where it matters)
  const std::pair<const char*, std::string> bad[] = {
      {"empty.txt", ""},
      {"blank_lines_only.txt", "\n \n\t\n"},
      {"missing_source_vertex.txt", "0 0 1\n1 1 1\n2 2 1\n3 4 1\n4 4 1\n"},
      {"two_fields.txt", "0 0\n"},
      {"four_fields.txt", "0 0 1 1\n"},
      {"source_not_integer.txt", "a 0 1\n"},
      {"target_not_integer.txt", "0 1.5 1\n"},
      {"negative_index.txt", "-1 0 1\n"},
      {"index_too_large.txt", "0 99999999999999999999999 1\n"},
      {"source_out_of_range.txt", "6 0 1\n"},
      {"target_out_of_range.txt", "0 7 1\n"},
      {"weight_not_number.txt", "0 0 one\n"},
      {"weight_nan.txt", "0 0 nan\n"},
      {"weight_inf.txt", "0 0 inf\n"},
      {"weight_overflow.txt", "0 0 1e999\n"},
      {"weight_underflow.txt", "0 0 1e-999\n0 1 1\n"},
      {"weight_hex.txt", "0 0 0x1p0\n"},
      {"weight_negative.txt", "0 0 -0.5\n0 2 1.5\n"},
      {"weight_above_one.txt", "0 0 1.5\n"},
      {"conflicting_duplicate.txt", "0 0 1\n0 0 0.5\n"},
      {"four_entries.txt", "0 0 0.25\n0 2 0.25\n0 4 0.25\n0 1 0.25\n"},
      {"vertex_point_weight.txt", "0 0 0.5\n"},
      {"weights_do_not_sum_to_one.txt", "0 0 0.5\n0 2 0.4\n"},
      {"not_an_edge.txt", "0 0 0.5\n0 1 0.5\n"},
      {"edge_of_quad_only.txt", "0 0 0.5\n0 5 0.5\n"},
      {"no_face_spanned.txt", "0 0 0.3\n0 1 0.3\n0 2 0.4\n"},
      {"quad_corners.txt", "0 0 0.3\n0 3 0.3\n0 1 0.4\n"},
      {"isolated_target_vertex.txt", "0 6 1\n"},
      {"vertex_point_next_to_quad.txt", "0 0 1\n"},
      {"snap_to_vertex.txt", "0 0 0.001\n0 2 0.001\n0 4 0.998\n"},
      {"zero_weight_edge_point.txt", "0 4 0\n" + valid},
      {"control_bytes.txt", std::string("0 0 1\0\n1\x01 1 1\n", 15)},
  };
  for(const auto& b : bad)
    write_seed(t, b.first, b.second);

  if(shared.empty())
    return;
  // The reference images of the vase, as they are (indices far beyond the fixed meshes: the
  // out-of-range path) and remapped: the weights of the first groups of 1, 2 and 3 entries
  // (vertex, edge and face points) keep their textual form and are moved onto target elements of
  // the same kind.
  for(const char* name : {"AtoB.txt", "BtoA.txt"}) {
    const fs::path p = shared / "vase" / name;
    if(!fs::exists(p))
      continue;
    const std::string text = read_text(p);
    write_seed(t, std::string("vase_") + name + "_first_30_lines.txt", first_lines(text, 30));

    std::map<std::size_t, std::vector<std::string>> weights; // by source, weight tokens
    for(const std::string& line : lines_of(text)) {
      const std::vector<std::string> f = fields_of(line);
      if(f.size() == 3)
        weights[std::stoul(f[0])].push_back(f[2]);
    }
    // target elements on which a group of 1, 2 or 3 entries is valid
    const std::vector<std::vector<int>> elements[4] = {
        {},
        {{2}, {4}},
        {{1, 4}, {2, 4}, {0, 4}, {1, 2}, {0, 2}},
        {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {1, 2, 5}}};
    std::size_t next[4] = {0, 0, 0, 0};
    std::string remapped;
    std::size_t s = 0;
    for(const auto& group : weights) {
      const std::size_t n = group.second.size();
      if(n < 1 || n > 3)
        continue;
      const std::vector<int>& e = elements[n][next[n]++ % elements[n].size()];
      for(std::size_t k = 0; k < n; ++k)
        remapped += std::to_string(s) + " " + std::to_string(e[k]) + " " + group.second[k] + "\n";
      if(++s == 6)
        break;
    }
    const std::string seed = std::string("vase_") + name + "_remapped.txt";
    write_seed(t, seed, remapped);
    CIT_FUZZ_CHECK(vertex_images_ok(seed));
  }
}

// ------------------------------------------------------------------------------------------
// landmarks (mesh: landmark_mesh(), the 42-vertex icosphere)

bool landmarks_ok(const std::string& name, const Mesh& mesh) {
  const auto r = CITIO::read_landmarks(seed_path("landmarks", name), mesh);
  if(!r.ok())
    std::cerr << "landmarks/" << name << ": " << r.message << '\n';
  return r.ok();
}

// a SHREC-style .vts line: the index, then the coordinates of vertex `v` with six decimals
std::string vts_line(std::size_t index, const Mesh& mesh, std::size_t v) {
  const K::Point_3& p = mesh.point(V(static_cast<Mesh::size_type>(v)));
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%6zu %12.6f %12.6f %12.6f\n", index, p.x(), p.y(), p.z());
  return buffer;
}

void landmark_seeds(const fs::path& shared) {
  const std::string t = "landmarks";
  const Mesh mesh = landmark_mesh();
  const std::size_t n = num_vertices(mesh);

  write_seed(t, "index.txt", "0\n# comment\n\n5\n7\n");
  CIT_FUZZ_CHECK(landmarks_ok("index.txt", mesh));
  write_seed(t, "index_crlf_tabs.txt", "\t3\r\n#\r\n41 \r\n\v0\r\n");
  CIT_FUZZ_CHECK(landmarks_ok("index_crlf_tabs.txt", mesh));
  {
    std::string s = "# index x y z\n";
    for(std::size_t v : {0, 11, 12, 41})
      s += vts_line(v, mesh, v);
    write_seed(t, "vts.vts", s);
    CIT_FUZZ_CHECK(landmarks_ok("vts.vts", mesh));
    // the same with full precision and exponents
    std::ostringstream os;
    os.precision(17);
    for(std::size_t v : {3, 20}) {
      const auto p = mesh.point(V(static_cast<Mesh::size_type>(v)));
      os << v << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os << "7 " << std::scientific << mesh.point(V(7)).x() << ' ' << mesh.point(V(7)).y() << ' '
       << mesh.point(V(7)).z() << '\n';
    write_seed(t, "vts_full_precision.vts", os.str());
    CIT_FUZZ_CHECK(landmarks_ok("vts_full_precision.vts", mesh));
  }
  // 1-based: the coordinates match the neighbouring index (the reader's hint)
  write_seed(t, "vts_one_based.vts", vts_line(4, mesh, 3));
  write_seed(t, "vts_one_based_last.vts", vts_line(n, mesh, n - 1));

  const std::pair<const char*, std::string> bad[] = {
      {"empty.txt", ""},
      {"comments_only.txt", "\n# nothing\n#\n"},
      {"out_of_range.txt", "1\n" + std::to_string(n) + "\n"},
      {"huge_index.txt", "18446744073709551616\n"},
      {"negative_index.txt", "-1\n"},
      {"plus_index.txt", "+1\n"},
      {"word.txt", "1\nfoo\n"},
      {"two_fields.txt", "1 2\n"},
      {"five_fields.txt", "1 0 0 0 0\n"},
      {"mixed_layouts.txt", "1\n2 0 0 0\n"},
      {"vts_mismatch.vts", "2 0 0 0\n"},
      {"vts_nan.vts", "2 nan 0 0\n"},
      {"vts_inf.vts", "2 0 inf 0\n"},
      {"vts_overflow.vts", "2 0 0 1e999\n"},
      {"vts_word.vts", "2 0 0 zero\n"},
      {"vts_hex.vts", "2 0x0p0 0 0\n"},
      {"control_bytes.txt", std::string("1\0\n2\f\n", 6)},
  };
  for(const auto& b : bad)
    write_seed(t, b.first, b.second);

  if(shared.empty())
    return;
  // SHREC landmarks: as they are (their indices are out of range here), and remapped onto the
  // icosphere (index modulo 42, coordinates of that vertex) in both layouts.
  for(const char* id : {"381", "384"}) {
    const fs::path p = shared / "shrec" / (std::string(id) + ".vts");
    if(!fs::exists(p))
      continue;
    const std::string text = read_text(p);
    write_seed(t, std::string("shrec_") + id + ".vts", text);
    std::string vts, index;
    for(const std::string& line : lines_of(text)) {
      const std::vector<std::string> f = fields_of(line);
      if(f.size() != 4)
        continue;
      const std::size_t v = std::stoul(f[0]) % n;
      vts += vts_line(v, mesh, v);
      index += std::to_string(v) + "\n";
    }
    write_seed(t, std::string("shrec_") + id + "_remapped.vts", vts);
    CIT_FUZZ_CHECK(landmarks_ok(std::string("shrec_") + id + "_remapped.vts", mesh));
    write_seed(t, std::string("shrec_") + id + "_remapped_index.txt", index);
    CIT_FUZZ_CHECK(landmarks_ok(std::string("shrec_") + id + "_remapped_index.txt", mesh));
  }
}

// ------------------------------------------------------------------------------------------
// OBJ with texture coordinates

bool obj_ok(const std::string& name) {
  Mesh m;
  auto uv = m.add_property_map<H, P2>("h:uv", P2(0, 0)).first;
  const CITIO::OBJ_read_result read =
      CITIO::read_OBJ_with_texture_coordinates(seed_path("obj_texture_coordinates", name), m, uv);
  if(!read)
    std::cerr << "obj_texture_coordinates/" << name << ": " << read.message << '\n';
  return read.ok();
}

void obj_seeds(const fs::path& shared) {
  const std::string t = "obj_texture_coordinates";

  // generator meshes written by the library's writers
  {
    Mesh m;
    CIT::make_icosphere(m, 0);
    auto uv = m.add_property_map<H, P2>("h:uv", P2(0, 0)).first;
    CIT_FUZZ_CHECK(CIT::compute_spherical_uv_atlas(m, uv).ok);
    const std::string p = seed_path(t, "icosphere_spherical_atlas.obj");
    CIT_FUZZ_CHECK(
        CITIO::write_OBJ_with_texture_coordinates(p, m, m.points(), uv, "a.mtl", "atlas").ok());
    const std::string q = seed_path(t, "icosphere_polygons.obj");
    CIT_FUZZ_CHECK(CITIO::write_OBJ_polygons(q, m, m.points()).ok());
    seed_count += 2;
    seed_bytes += fs::file_size(p) + fs::file_size(q);
    CIT_FUZZ_CHECK(obj_ok("icosphere_spherical_atlas.obj"));
    CIT_FUZZ_CHECK(obj_ok("icosphere_polygons.obj"));
  }

  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  const std::string square_vt = "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  const std::pair<const char*, std::string> valid[] = {
      {"quad_textured.obj", square + square_vt + "f 1/1 2/2 3/3 4/4\n"},
      {"triangles_normals.obj",
       square + square_vt + "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"},
      {"normals_only.obj", square + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"},
      {"negative_indices.obj", square + square_vt + "f -4/-4 -3/-3 -2/-2\nf -4/-4 -2/-2 -1/-1\n"},
      {"forward_references.obj", "f 1/1 2/2 3/3\n" + square + square_vt},
      {"ignored_keywords.obj", "# c\nmtllib a.mtl\no obj\ng group\ns off\nusemtl m\n" + square +
                                   "vp 0.5\nv 2 2 2 1 0 0\nvt 0.5\nvt 0.5 0.5 0\n"
                                   "f 1/1 2/2 3/1 # comment\nl 1 2\np 1\nmg 1\n"},
      {"crlf_tabs_plus.obj", "v\t+0 0 0\r\nv 1e0 0 0\r\nv 0 +1 0\r\n\r\nf  1 2 3\t\r\n"},
      {"isolated_vertex.obj", square + "v 5 5 5\nf 1 2 3 4\n"},
      {"two_components.obj", square + "v 0 0 1\nv 1 0 1\nv 1 1 1\nf 1 2 3\nf 5 6 7\n"},
      {"seam.obj", square + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                            "f 1/1 2/2 3/3\nf 1/5 3/3 4/4\n"},
  };
  for(const auto& v : valid) {
    write_seed(t, v.first, v.second);
    CIT_FUZZ_CHECK(obj_ok(v.first));
  }

  const std::pair<const char*, std::string> bad[] = {
      {"empty.obj", ""},
      {"no_face.obj", square},
      {"unknown_keyword.obj", square + "fo 1 2 3\n"},
      {"v_two_coordinates.obj", "v 0 0\n"},
      {"v_seven_values.obj", "v 0 0 0 0 0 0 0\n"},
      {"vt_four_values.obj", "vt 0 0 0 0\n"},
      {"vt_no_value.obj", "vt\n"},
      {"v_nan.obj", "v nan 0 0\n"},
      {"v_inf.obj", "v 0 inf 0\n"},
      {"v_overflow.obj", "v 0 0 1e999\n"},
      {"v_word.obj", "v 0 zero 0\n"},
      {"v_double_sign.obj", "v +-1 0 0\n"},
      {"face_two_corners.obj", square + "f 1 2\n"},
      {"face_index_zero.obj", square + "f 0 1 2\n"},
      {"face_out_of_range.obj", square + "f 1 2 5\n"},
      {"face_texture_out_of_range.obj", square + square_vt + "f 1/1 2/2 3/5\n"},
      {"face_index_overflow.obj", square + "f 1 2 99999999999999999999\n"},
      {"face_index_min.obj", square + "f 1 2 -9223372036854775808\n"},
      {"face_index_max.obj", square + "f 1 2 9223372036854775807\n"},
      {"face_relative_too_far.obj", square + "f -1 -2 -5\n"},
      {"face_not_integer.obj", square + "f 1 2 3.0\n"},
      {"face_malformed_corner.obj", square + "f 1/ 2 3\n"},
      {"face_four_parts.obj", square + square_vt + "f 1/1/1/1 2/2 3/3\n"},
      {"face_empty_vertex.obj", square + square_vt + "f /1 2/2 3/3\n"},
      {"face_normal_not_integer.obj", square + "f 1//x 2//1 3//1\n"},
      {"face_mixes_texture.obj", square + square_vt + "f 1/1 2 3/3\n"},
      {"faces_mix_texture.obj", square + square_vt + "f 1/1 2/2 3/3\nf 1 3 4\n"},
      {"face_repeated_vertex.obj", square + "f 1 2 1\n"},
      {"non_manifold_edge.obj", square + "v 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 5\nf 1 2 6\n"},
      {"bad_orientation.obj", square + "f 1 2 3\nf 1 2 4\n"},
      {"non_manifold_vertex.obj", square + "v 2 0 0\nv 2 1 0\nv -1 0 0\nv -1 1 0\n"
                                           "f 1 2 3\nf 1 5 6\nf 1 7 8\n"},
      {"control_bytes.obj", std::string("v 0 0 0\0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 34)},
  };
  for(const auto& b : bad)
    write_seed(t, b.first, b.second);

  if(shared.empty())
    return;
  // The vase meshes, subsampled: their header, the first 30 faces of the file and the vertex
  // lines they use (verbatim, in file order), with the faces renumbered accordingly.
  for(const char* name : {"A-orig-refined.obj", "B-orig-refined.obj"}) {
    const fs::path p = shared / "vase" / name;
    if(!fs::exists(p))
      continue;
    std::string head;
    std::vector<std::string> v_lines;
    std::vector<std::vector<std::size_t>> faces; // 0-based
    for(const std::string& line : lines_of(read_text(p))) {
      const std::vector<std::string> f = fields_of(line);
      if(f.empty() || f[0][0] == '#') {
        if(v_lines.empty())
          head += line + "\n";
      } else if(f[0] == "v") {
        v_lines.push_back(line);
      } else if(f[0] == "f" && faces.size() < 30) {
        std::vector<std::size_t> c;
        for(std::size_t k = 1; k < f.size(); ++k)
          c.push_back(std::stoul(f[k]) - 1); // the vase faces are "f i j k"
        faces.push_back(c);
      }
    }
    std::map<std::size_t, std::size_t> renumber; // old index -> new 1-based index
    for(const auto& c : faces)
      for(std::size_t v : c)
        renumber.emplace(v, 0);
    std::string text = head;
    std::size_t next_index = 1;
    for(auto& r : renumber) {
      r.second = next_index++;
      text += v_lines.at(r.first) + "\n";
    }
    for(const auto& c : faces) {
      text += "f";
      for(std::size_t v : c)
        text += " " + std::to_string(renumber[v]);
      text += "\n";
    }
    const std::string seed = std::string("vase_") + name + "_excerpt.obj";
    write_seed(t, seed, text);
    CIT_FUZZ_CHECK(obj_ok(seed));
  }
}

} // namespace

int main(int argc, char** argv) {
  if(argc < 2 || argc > 3) {
    std::cerr << "usage: make_corpus <output dir> [<shared data dir>]\n";
    return 2;
  }
  out_root = argv[1];
  const fs::path shared = argc == 3 && fs::is_directory(argv[2]) ? fs::path(argv[2]) : fs::path();
  if(shared.empty())
    std::cerr << "make_corpus: no shared data directory, writing the hand-written seeds only\n";
  for(const char* t : {"vertex_images", "landmarks", "obj_texture_coordinates"}) {
    fs::remove_all(out_root / t);
    fs::create_directories(out_root / t);
  }
  vertex_image_seeds(shared);
  landmark_seeds(shared);
  obj_seeds(shared);
  std::cout << "make_corpus: wrote " << seed_count << " seeds, " << seed_bytes << " bytes, to "
            << out_root.string() << '\n';
  return 0;
}
