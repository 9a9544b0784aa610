// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map outputs: the files of a valid CIT (see --help): the overlay as a pair of OBJ files
// (positions on A and on B, the texture coordinates of the other side carried over) with their
// materials, the images of the input edges, the overlay coloured by the distortion, with
// --render the pictures of the map, and the optimized vertex images.
#ifndef CIT_MAP_OUTPUTS_H
#define CIT_MAP_OUTPUTS_H

#include "output_dir.h"
#include "pictures.h"
#include "types.h"

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cit_map {

// how an MTL file in `dir` refers to the texture image `image` ("checker": DIR/checker.png)
inline std::string image_reference(const std::string& image, const fs::path& dir) {
  if(image == "checker")
    return "checker.png";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(image, ec), ec);
  const fs::path from = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  const fs::path relative = fs::relative(file, from, ec);
  return (ec || relative.empty() ? file : relative).generic_string();
}

// area of the planar polygon `f` of `m` at the positions `points`
inline double polygon_area(const Mesh& m, Mesh::Face_index f, Point_map points) {
  const Mesh::Halfedge_index h0 = halfedge(f, m);
  const K::Point_3& p0 = get(points, target(h0, m));
  K::Vector_3 sum(0, 0, 0);
  for(Mesh::Halfedge_index h = next(h0, m); next(h, m) != h0; h = next(h, m))
    sum = sum + CGAL::cross_product(get(points, target(h, m)) - p0,
                                    get(points, target(next(h, m), m)) - p0);
  return 0.5 * std::sqrt(sum.squared_length());
}

// Writes the images on the other mesh of the input edges of `side` (edge e = e-th of
// edges(mesh)) to the ASCII PLY file `file`: one vertex per distinct point, each polyline as
// consecutive edges.
inline bool write_edge_images(
    const Cit& cit, int side, const Mesh& mesh, const std::string& file, std::string& error) {
  const Cit::Signpost& other = cit.triangulation(1 - side);
  std::map<std::array<double, 3>, int> index;
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<int, int>> segments;
  std::vector<Face_location> image;
  for(int e = 0; e < int(num_edges(mesh)); ++e) {
    image.clear();
    if(cit.edge_image(side, e, std::back_inserter(image)) != CIT::OK) {
      error = file + ": no image of edge " + std::to_string(e) + ": " + cit.overlay_message();
      return false;
    }
    int previous = -1;
    for(const Face_location& loc : image) {
      const std::array<double, 3> p = other.position(other.to_surface_point(loc));
      const auto inserted = index.emplace(p, int(points.size()));
      if(inserted.second)
        points.push_back(p);
      const int i = inserted.first->second;
      if(previous >= 0 && previous != i)
        segments.emplace_back(previous, i);
      previous = i;
    }
  }
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  os << "ply\nformat ascii 1.0\ncomment images of the input edges of " << (side == 0 ? "A" : "B")
     << " on " << (side == 0 ? "B" : "A") << " (cit_map)\nelement vertex " << points.size()
     << "\nproperty double x\nproperty double y\nproperty double z\nelement edge "
     << segments.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for(const std::array<double, 3>& p : points)
    os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const std::pair<int, int>& s : segments)
    os << s.first << ' ' << s.second << '\n';
  if(!write_text_file(file, os.str())) {
    error = file + ": cannot write file";
    return false;
  }
  return true;
}

// what write_overlay() did
struct Overlay_summary
{
  bool overlay_failed = false; // extract_overlay_mesh() failed (else: `error` is an I/O error)
  std::string error;           // empty on success
  std::size_t polygons = 0, vertices = 0;
  std::array<double, 2> area{{0., 0.}};
  double seconds_render = -1;                               // --render only
  std::vector<std::pair<std::string, double>> render_times; // --render: seconds per picture
};

// The overlay of a CIT: the mesh at its positions on A (its point map, in A's input
// coordinates) and on B, with the texture coordinates of the other side per corner.
struct Overlay
{
  Mesh mesh;
  std::array<Point_map, 2> points;
  std::array<UV_map, 2> uv; // uv[s]: those of side 1 - s, where it has any (seams stay seams)
};

// Extracts the overlay of `cit`; returns an error message or an empty string.
inline std::string extract_overlay(const Cit& cit,
                                   const Mesh& a,
                                   const Mesh& b,
                                   const std::array<Side_texture, 2>& tex,
                                   Overlay& o) {
  Mesh& overlay = o.mesh;
  auto on_a = overlay.add_property_map<Mesh::Vertex_index, Face_location>("v:on_a").first;
  auto on_b = overlay.add_property_map<Mesh::Vertex_index, Face_location>("v:on_b").first;
  auto corner_a = overlay.add_property_map<Mesh::Halfedge_index, Face_location>("h:on_a").first;
  auto corner_b = overlay.add_property_map<Mesh::Halfedge_index, Face_location>("h:on_b").first;
  const CIT::Error_code ec =
      CIT::extract_overlay_mesh(cit, overlay, on_a, on_b, corner_a, corner_b);
  if(ec != CIT::OK)
    return std::string(CIT::get_error_message(ec)) + ": " + cit.overlay_message();
  const Cit::Signpost& tb = cit.triangulation(1);
  Point_map point_b =
      overlay.add_property_map<Mesh::Vertex_index, K::Point_3>("v:on_b_point").first;
  for(Mesh::Vertex_index v : vertices(overlay)) {
    const std::array<double, 3> p = tb.position(tb.to_surface_point(get(on_b, v)));
    put(point_b, v, K::Point_3(p[0], p[1], p[2]));
  }
  o.points = {{overlay.points(), point_b}};
  for(int s = 0; s < 2; ++s) {
    const int other = 1 - s;
    if(!tex[other].has_uv)
      continue;
    o.uv[s] =
        overlay.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv_" + other_on(s)).first;
    for(Mesh::Halfedge_index h : halfedges(overlay))
      if(!is_border(h, overlay))
        put(o.uv[s], h,
            other == 0 ? CIT::interpolate_corner(get(corner_a, h), a, tex[0].uv)
                       : CIT::interpolate_corner(get(corner_b, h), b, tex[1].uv));
  }
  return std::string();
}

// Writes DIR/overlay_BonA.obj and DIR/overlay_AonB.obj (same vertices and polygons), with the
// texture coordinates and the material of the other side where it has a texture.
inline bool write_overlay_objs(const fs::path& dir,
                               const Overlay& o,
                               const std::array<Side_texture, 2>& tex,
                               std::string& error) {
  auto failed = [&error](const CIT::Outcome& written) {
    error = written.message;
    return !written;
  };
  for(int s = 0; s < 2; ++s) {
    const int other = 1 - s;
    const std::string name = "overlay_" + other_on(s);
    const std::string obj = (dir / (name + ".obj")).string();
    if(!tex[other].has_uv) {
      if(failed(CIT::IO::write_OBJ_polygons(obj, o.mesh, o.points[s])))
        return false;
      continue;
    }
    const std::string material = std::string("texture_of_") + (other == 0 ? "A" : "B");
    std::string mtl;
    if(!tex[other].image.empty()) {
      mtl = name + ".mtl";
      if(failed(CIT::IO::write_MTL((dir / mtl).string(), material,
                                   image_reference(tex[other].image, dir))))
        return false;
    }
    if(failed(CIT::IO::write_OBJ_with_texture_coordinates(obj, o.mesh, o.points[s], o.uv[s], mtl,
                                                          material)))
      return false;
  }
  return true;
}

// the overlay as the pictures and the distortion files see it (pictures.h)
inline Overlay_geometry overlay_geometry(const Overlay& o) {
  Overlay_geometry g;
  for(int s = 0; s < 2; ++s)
    for(Mesh::Vertex_index v : vertices(o.mesh)) {
      const K::Point_3& p = get(o.points[s], v);
      g.positions[s].push_back({{p.x(), p.y(), p.z()}});
    }
  for(Mesh::Face_index f : faces(o.mesh)) {
    g.polygons.emplace_back();
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, o.mesh), o.mesh))
      g.polygons.back().push_back(int(v));
  }
  return g;
}

#ifdef CIT_HAVE_STB
// The pictures of --render (pictures.h): each side with its texture where it has texture
// coordinates, `marks` pairs of input vertices of A and B (landmarks or anchors) drawn on both.
inline bool render_map_pictures(const fs::path& dir,
                                const Overlay& o,
                                const Overlay_geometry& geometry,
                                const std::array<Side_texture, 2>& tex,
                                const Mesh& a,
                                const Mesh& b,
                                const std::vector<std::pair<int, int>>& marks,
                                double energy,
                                std::vector<std::pair<std::string, double>>& times,
                                std::string& error) {
  std::array<Picture_texture, 2> textures;
  for(int s = 0; s < 2; ++s) {
    textures[s].has_uv = tex[s].has_uv;
    textures[s].image = tex[s].image;
    if(!tex[s].has_uv)
      continue;
    // uv[1 - s]: the texture coordinates of s carried to the other side, per polygon corner
    const UV_map& uv = o.uv[1 - s];
    for(Mesh::Face_index f : faces(o.mesh)) {
      textures[s].uvs.emplace_back();
      for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, o.mesh), o.mesh))
        textures[s].uvs.back().push_back({{get(uv, h).x(), get(uv, h).y()}});
    }
  }
  std::vector<std::pair<Vec3, Vec3>> positions;
  for(const std::pair<int, int>& m : marks) {
    const K::Point_3 p = a.point(Mesh::Vertex_index(m.first)),
                     q = b.point(Mesh::Vertex_index(m.second));
    positions.emplace_back(Vec3{{p.x(), p.y(), p.z()}}, Vec3{{q.x(), q.y(), q.z()}});
  }
  return write_map_pictures(dir, geometry, textures, positions, energy, times, error);
}
#endif

// The dots of --render: the landmarks, else the anchors (vertex-to-vertex pairs kept merged).
inline std::vector<std::pair<int, int>> picture_marks(const Pair_run& run, const Cit& cit) {
  std::vector<std::pair<int, int>> marks = run.landmark_pairs;
  if(!marks.empty())
    return marks;
  const Mesh& b = run.b;
  for(std::size_t i = 0; i < num_vertices(run.a); ++i)
    if(cit.vertex_kind(0, Cit::Index(i)) == Cit::ANCHOR) {
      const Face_location l = cit.current_image(0, Cit::Index(i));
      const Mesh::Halfedge_index h = halfedge(l.first, b);
      const Mesh::Vertex_index corner[3] = {source(h, b), target(h, b), target(next(h, b), b)};
      for(int k = 0; k < 3; ++k)
        if(l.second[k] == 1.)
          marks.emplace_back(int(i), int(corner[k]));
    }
  return marks;
}

// Extracts the overlay of a valid CIT and writes its files into the output directory (see
// --help); with --render also the pictures of the map.
inline Overlay_summary write_overlay(const Pair_run& run, const Cit& cit) {
  Overlay_summary r;
  const fs::path& dir = run.out_dir;
  const std::array<Side_texture, 2>& tex = run.tex;
  Overlay o;
  r.error = extract_overlay(cit, run.a, run.b, tex, o);
  if(!r.error.empty()) {
    r.overlay_failed = true;
    return r;
  }
  r.polygons = num_faces(o.mesh);
  r.vertices = num_vertices(o.mesh);
  for(Mesh::Face_index f : faces(o.mesh))
    for(int s = 0; s < 2; ++s)
      r.area[s] += polygon_area(o.mesh, f, o.points[s]);

  std::string error;
  auto fail = [&](const std::string& message) {
    r.error = message;
    return r;
  };
#ifdef CIT_HAVE_STB
  if(tex[0].image == "checker" || tex[1].image == "checker")
    if(!write_checker_png((dir / "checker.png").string(), error))
      return fail((dir / "checker.png").string() + ": " + error);
#endif
  if(!write_overlay_objs(dir, o, tex, error))
    return fail(error);
  const Overlay_geometry geometry = overlay_geometry(o);
  if(!write_distortion_files(dir, geometry, error))
    return fail(error);
  for(int s = 0; s < 2; ++s) {
    const std::string ply =
        (dir / (std::string("edges_") + (s == 0 ? "AonB" : "BonA") + ".ply")).string();
    if(!write_edge_images(cit, s, s == 0 ? run.a : run.b, ply, error))
      return fail(error);
  }
#ifdef CIT_HAVE_STB
  if(run.opt.render) {
    const auto t = Clock::now();
    if(!render_map_pictures(dir, o, geometry, tex, run.a, run.b, picture_marks(run, cit),
                            cit.energy(), r.render_times, error))
      return fail(error);
    r.seconds_render = seconds_since(t);
  }
#endif
  return r;
}

// Writes OUT/AtoB_optimized.txt and OUT/BtoA_optimized.txt: the images the final CIT was built
// from, in the input format, so that reading them back rebuilds the same CIT. Returns an error
// message or an empty string.
inline std::string write_optimized_images(Pair_run& run, const Cit& cit) {
  Mesh& a = run.a;
  Mesh& b = run.b;
  Image_map opt_ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_optimized").first;
  Image_map opt_ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_optimized").first;
  for(int s = 0; s < 2; ++s) {
    const Mesh& m = s == 0 ? a : b;
    Image_map& images = s == 0 ? opt_ab : opt_ba;
    Cit::Index i = 0;
    for(Mesh::Vertex_index v : vertices(m))
      put(images, v, cit.built_image(s, i++));
  }
  const std::string file_ab = (run.out_dir / "AtoB_optimized.txt").string();
  const std::string file_ba = (run.out_dir / "BtoA_optimized.txt").string();
  if(!CIT::IO::write_vertex_images(file_ab, a, b, opt_ab))
    return "cannot write " + file_ab;
  if(!CIT::IO::write_vertex_images(file_ba, b, a, opt_ba))
    return "cannot write " + file_ba;
  return std::string();
}

} // namespace cit_map

#endif // CIT_MAP_OUTPUTS_H
