// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_TUTTE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_TUTTE_H

// The orbifold Tutte embedding of one mesh (Aigerman and Lipman 2015; paper Sec. 7.1 with a
// Euclidean orbifold): the mesh cut along the cone-to-cone paths, solved by CGAL's
// Orbifold_Tutte_parameterizer_3 with conductivity updates, read back as corner uvs with the cone
// angles and positions, the cut (copies of the seam vertices) and the tiles of the tiling.

#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_cuts.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_embedding.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_reweighting.h>

#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// The mesh cut along the seam (CGAL's Seam_mesh over scratch property maps of the Smesh).
typedef Smesh::Property_map<Se, bool> Seam_edge_pmap;
typedef Smesh::Property_map<Sv, bool> Seam_vertex_pmap;
typedef CGAL::Seam_mesh<Smesh, Seam_edge_pmap, Seam_vertex_pmap> Seam;
typedef boost::graph_traits<Seam>::vertex_descriptor Seam_vertex;
typedef boost::graph_traits<Seam>::halfedge_descriptor Seam_halfedge;

// What CGAL's parameterizer reads and writes for one seam mesh: an index per seam-mesh vertex,
// the cone copies, and the uv of every seam-mesh vertex.
struct Seam_solve
{
  std::map<Seam_vertex, int> indices;
  std::map<Seam_vertex, CGAL::Surface_mesh_parameterization::Cone_type> cmap;
  std::map<Seam_vertex, P2> uv_store;
};

// The mesh vertex of seam-mesh vertex vd.
inline int mesh_vertex_of(const Smesh& sm, Seam_vertex vd) {
  return int(std::size_t(target(vd.hd.tmhd, sm)));
}

// What one solve of the orbifold system gives beyond the corner uvs: per cone the total angle of
// its corners and its distinct uv positions (the seam opens it into copies), and the smallest
// ratio over the faces of a face's share of the embedding's area to its share of the surface's.
struct Embedding_readout
{
  std::vector<double> cone_angle;
  std::vector<std::vector<std::array<double, 2>>> cone_positions;
  double min_distortion = 0;
};

// Reads a solved embedding: the corner uvs of every face in `Face_location` order (uv_of gives
// the uv of corner j of the face's halfedges prev, h, next), the signed uv areas, the flipped,
// collapsed and usable faces into `e`, the cone angles and positions and the smallest area ratio
// into `r`.
template <class Corner_uv>
void read_embedding(const Plain_mesh& m,
                    const Corner_uv& uv_of,
                    const std::vector<double>& surface_share,
                    const Orbifold_initialization_options& options,
                    Embedding& e,
                    Embedding_readout& r) {
  const std::vector<int>& cones = e.cones;
  const std::size_t nf = m.corners.size();
  e.uv.assign(nf, {});
  e.area.assign(nf, 0.);
  e.usable.assign(nf, 0);
  e.flipped = e.collapsed = 0;
  r.cone_angle.assign(cones.size(), 0.);
  r.cone_positions.assign(cones.size(), {});
  double total_area = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    for(int j = 0; j < 3; ++j) {
      int tv = -1;
      const P2 p = uv_of(f, j, tv);
      for(int k = 0; k < 3; ++k)
        if(m.corners[f][std::size_t(k)] == tv)
          e.uv[f][std::size_t(k)] = {{p.x(), p.y()}};
    }
    const auto& t = e.uv[f];
    e.area[f] = e.signed_area(f);
    total_area += std::abs(e.area[f]);
    for(int k = 0; k < 3; ++k)
      for(std::size_t i = 0; i < cones.size(); ++i)
        if(m.corners[f][std::size_t(k)] == cones[i]) {
          const auto& p = t[std::size_t(k)];
          const auto& q = t[std::size_t((k + 1) % 3)];
          const auto& s = t[std::size_t((k + 2) % 3)];
          const double ux = q[0] - p[0], uy = q[1] - p[1], vx = s[0] - p[0], vy = s[1] - p[1];
          r.cone_angle[i] += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
          bool known = false;
          for(const auto& c : r.cone_positions[i])
            known = known || (std::abs(c[0] - p[0]) < 1e-12 && std::abs(c[1] - p[1]) < 1e-12);
          if(!known)
            r.cone_positions[i].push_back(p);
        }
  }
  e.classify_faces(options.collapsed_relative_area);
  // distortion: a face's share of the embedding's area over its share of the surface's
  r.min_distortion = std::numeric_limits<double>::infinity();
  for(std::size_t f = 0; f < nf; ++f)
    if(surface_share[f] > 0)
      r.min_distortion = (std::min)(
          r.min_distortion, e.area[f] > 0 ? (e.area[f] / total_area) / surface_share[f] : 0.);
}

// The tiles of the orbifold tiling around the base disk: the disk, its copies rotated about the
// cone positions (by the cone's order), and their copies (depth 2).
inline void build_tiles(const Embedding_readout& r, Embedding& e) {
  const double two_pi = 2 * CGAL_PI;
  std::vector<Motion> generators;
  for(std::size_t i = 0; i < r.cone_angle.size(); ++i) {
    const int order = int(std::lround(two_pi / r.cone_angle[i]));
    if(order < 2)
      continue;
    for(const auto& p : r.cone_positions[i])
      for(int k = 1; k < order; ++k)
        generators.push_back(Motion::rotation_about(p[0], p[1], k * two_pi / order));
  }
  e.tiles.assign(1, Motion());
  std::size_t begin = 0;
  for(int depth = 0; depth < 2; ++depth) {
    const std::size_t end = e.tiles.size();
    for(std::size_t i = begin; i < end; ++i)
      for(const Motion& g0 : generators) {
        const Motion g = e.tiles[i].compose(g0);
        bool known = false;
        for(const Motion& t : e.tiles)
          known = known || t.same(g);
        if(!known)
          e.tiles.push_back(g);
      }
    begin = end;
  }
}

// Numbers the vertices of the seam mesh and marks the copies of the cones (the first and the last
// cone stay unique, the others are opened into two copies). Returns an empty string or what went
// wrong.
inline std::string
open_cones(const Smesh& sm, const Seam& mesh, const std::vector<int>& cones, Seam_solve& solve) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  std::map<Seam_vertex, int>& indices = solve.indices;
  std::map<Seam_vertex, SMP::Cone_type>& cmap = solve.cmap;
  for(Seam_vertex vd : vertices(mesh))
    indices.emplace(vd, int(indices.size()));
  for(Seam_vertex vd : vertices(mesh))
    for(std::size_t i = 0; i < cones.size(); ++i)
      if(mesh_vertex_of(sm, vd) == cones[i])
        cmap.emplace(vd, i == 0                  ? SMP::First_unique_cone
                         : i + 1 == cones.size() ? SMP::Second_unique_cone
                                                 : SMP::Duplicated_cone);
  if(cmap.size() != 2 * cones.size() - 2)
    return "the seam does not open the cones as expected (" + std::to_string(cmap.size()) +
           " cone copies for " + std::to_string(cones.size()) + " cones)";
  return std::string();
}

// Solves the orbifold system of the seam mesh, and while the embedding has collapsed triangles or
// shrinks a face too much updates the conductivities and solves it again; the best embedding is
// read into `e` and `readout`. Returns an empty string or an error message; `status` gets the
// error kind.
inline std::string solve_reweighted(const Plain_mesh& m,
                                    Seam& mesh,
                                    const Orbifold_initialization_options& options,
                                    Seam_solve& solve,
                                    Embedding& e,
                                    Embedding_readout& readout,
                                    Error_code& status) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  const Smesh& sm = m.sm;
  std::map<Seam_vertex, int>& indices = solve.indices;
  const std::map<Seam_vertex, SMP::Cone_type>& cmap = solve.cmap;
  std::map<Seam_vertex, P2>& uv_store = solve.uv_store;
  boost::associative_property_map<std::map<Seam_vertex, int>> vimap(indices);
  boost::associative_property_map<std::map<Seam_vertex, P2>> uvmap(uv_store);
  SMP::Orbifold_Tutte_parameterizer_3<Seam, Reweighted_orbifold_solver> parameterizer(
      options.orbifold_type, options.weight_type);
  Seam_halfedge bhd;
  for(Seam_halfedge h : halfedges(mesh))
    if(is_border(h, mesh)) {
      bhd = h;
      break;
    }
  // corner j of face f: the targets of the halfedges prev, h, next of the seam-mesh face
  auto corner_uv = [&](std::size_t f, int j, int& vertex) {
    const Seam_halfedge h0 = halfedge(Sf(static_cast<Smesh::size_type>(f)), mesh);
    const Seam_halfedge hs[3] = {prev(h0, mesh), h0, next(h0, mesh)};
    const Seam_vertex vd = target(hs[j], mesh);
    vertex = mesh_vertex_of(sm, vd);
    return uv_store.at(vd);
  };
  const std::vector<double> surface_share = relative_face_areas(m);
  // conductivity per mesh vertex, and per seam-mesh vertex index for the solver
  std::vector<double> conductivity(num_vertices(sm), 1.), conductivity_index(indices.size(), 1.);
  std::vector<double> best_conductivity;
  double best_score = 0;
  std::size_t best_iteration = 0;
  bool final_pass = false;
  for(std::size_t iteration = 0;; ++iteration) {
    for(const auto& vi : indices)
      conductivity_index[std::size_t(vi.second)] =
          conductivity[std::size_t(mesh_vertex_of(sm, vi.first))];
    SMP::Error_code ec;
    {
      Conductivity_scope scope(iteration == 0 ? nullptr : &conductivity_index);
      ec = parameterizer.parameterize(mesh, bhd, cmap, uvmap, vimap);
    }
    if(ec != SMP::OK && (iteration == 0 || final_pass)) {
      status = ERROR_EMBEDDING_FAILED;
      return std::string("the orbifold Tutte embedding failed: ") + SMP::get_error_message(ec);
    }
    if(ec != SMP::OK) { // an update went too far: back to the best embedding
      conductivity = best_conductivity;
      e.reweighting_iterations = best_iteration;
      final_pass = true;
      continue;
    }
    read_embedding(m, corner_uv, surface_share, options, e, readout);
    if(iteration == 0)
      e.collapsed_before_reweighting = e.collapsed;
    if(final_pass)
      break;
    // The embedding is updated while it has collapsed triangles or a face whose share of the
    // embedding is below `reweighting_target_area_ratio` times its share of the surface; the best
    // one (collapse-free, then the largest smallest ratio) is kept. (A flipped triangle during
    // the updates is a collapsed one that rounding turned over: it is treated as collapsed.)
    const bool clean = e.collapsed == 0 && e.flipped <= options.max_flipped_triangles;
    const double score = clean ? readout.min_distortion : -double(e.collapsed + e.flipped);
    if(iteration == 0 || score > best_score) {
      best_score = score;
      best_conductivity = conductivity;
      best_iteration = iteration;
    }
    const bool done = clean && readout.min_distortion >= options.reweighting_target_area_ratio;
    if(done || iteration >= options.max_reweighting_iterations || iteration >= best_iteration + 2) {
      if(best_iteration == iteration)
        break;
      conductivity = best_conductivity; // the last updates made it worse
      e.reweighting_iterations = best_iteration;
      final_pass = true;
      continue;
    }
    update_conductivities(m, e, surface_share, conductivity);
    ++e.reweighting_iterations;
  }
  return std::string();
}

// The cut, for the distortion minimization: the uv and mesh vertex of every copy of a vertex (a
// seam-mesh vertex), and the copy at every face corner.
inline void read_cut(const Plain_mesh& m, const Seam& mesh, const Seam_solve& solve, Embedding& e) {
  const Smesh& sm = m.sm;
  const std::map<Seam_vertex, int>& indices = solve.indices;
  const std::map<Seam_vertex, P2>& uv_store = solve.uv_store;
  e.copy_uv.assign(indices.size(), {{0, 0}});
  e.copy_vertex.assign(indices.size(), -1);
  for(const auto& vi : indices) {
    const P2& p = uv_store.at(vi.first);
    e.copy_uv[std::size_t(vi.second)] = {{p.x(), p.y()}};
    e.copy_vertex[std::size_t(vi.second)] = mesh_vertex_of(sm, vi.first);
  }
  e.corner_copy.assign(m.corners.size(), {{-1, -1, -1}});
  for(std::size_t f = 0; f < m.corners.size(); ++f) {
    const Seam_halfedge h0 = halfedge(Sf(static_cast<Smesh::size_type>(f)), mesh);
    const Seam_halfedge hs[3] = {prev(h0, mesh), h0, next(h0, mesh)};
    for(int j = 0; j < 3; ++j) {
      const Seam_vertex vd = target(hs[j], mesh);
      for(int k = 0; k < 3; ++k)
        if(m.corners[f][std::size_t(k)] == mesh_vertex_of(sm, vd))
          e.corner_copy[f][std::size_t(k)] = indices.at(vd);
    }
  }
}

// Computes the orbifold Tutte embedding of `m` with cones `cones` (mesh vertices, seam order):
// the mesh is cut along paths between consecutive cones, CGAL's orbifold Tutte parameterizer
// solves the seam mesh, and while the embedding has collapsed triangles or shrinks a face too
// much the conductivities are updated and it is solved again (the best embedding is kept).
// Returns an empty string or an error message; `status` gets the error kind.
inline std::string embed(const Plain_mesh& m,
                         const std::vector<int>& cones,
                         const Orbifold_initialization_options& options,
                         Embedding& e,
                         Error_code& status) {
  const Smesh& sm = m.sm;
  e = Embedding();
  e.mesh = &m;
  e.cones = cones;
  std::vector<std::pair<int, int>> seam;
  {
    const std::string error = cut_paths(sm, cones, seam, e.paths);
    if(!error.empty()) {
      status = ERROR_NO_SEAM;
      return error;
    }
  }

  Smesh& msm = const_cast<Smesh&>(sm); // only scratch property maps are added (and removed)
  Seam_edge_pmap seam_edges = msm.add_property_map<Se, bool>("e:cit_orbifold_seam", false).first;
  Seam_vertex_pmap seam_vertices =
      msm.add_property_map<Sv, bool>("v:cit_orbifold_seam", false).first;
  struct Cleanup
  {
    Smesh& m;
    Seam_edge_pmap& e;
    Seam_vertex_pmap& v;
    ~Cleanup() {
      m.remove_property_map(e);
      m.remove_property_map(v);
    }
  } cleanup{msm, seam_edges, seam_vertices};
  Seam mesh(sm, seam_edges, seam_vertices);
  for(const auto& s : seam)
    if(!mesh.add_seam(Sv(s.first), Sv(s.second))) {
      status = ERROR_NO_SEAM;
      return "cannot add the seam edge (" + std::to_string(s.first) + ", " +
             std::to_string(s.second) + ")";
    }

  Seam_solve solve;
  {
    const std::string error = open_cones(sm, mesh, cones, solve);
    if(!error.empty()) {
      status = ERROR_NO_SEAM;
      return error;
    }
  }
  Embedding_readout readout;
  {
    const std::string error = solve_reweighted(m, mesh, options, solve, e, readout, status);
    if(!error.empty())
      return error;
  }
  if(e.flipped > options.max_flipped_triangles) {
    status = ERROR_EMBEDDING_FOLDED;
    return "the embedding folds: " + std::to_string(e.flipped) + " flipped triangles (at most " +
           std::to_string(options.max_flipped_triangles) + " accepted)";
  }
  read_cut(m, mesh, solve, e);
  build_tiles(readout, e);
  e.build_grid();
  status = OK;
  return std::string();
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_TUTTE_H
