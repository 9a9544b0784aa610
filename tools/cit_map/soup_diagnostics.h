// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map inputs: why a mesh file is not a closed oriented surface. Read as a polygon soup when
// CGAL::IO::read_polygon_mesh() refuses it: the first non-manifold edge or vertex, an odd Euler
// characteristic, a non-orientable or a merely misoriented soup; for a mesh that the CIT
// refuses, its connected components or its boundary edges and unwelded seams.
#ifndef CIT_MAP_SOUP_DIAGNOSTICS_H
#define CIT_MAP_SOUP_DIAGNOSTICS_H

#include "types.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cit_map {

// Disjoint sets of 0..n-1 (union-find with path halving): how many sets the joins leave
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n)
    : m_parent(n) {
    for(std::size_t i = 0; i < n; ++i)
      m_parent[i] = i;
  }
  std::size_t root(std::size_t x) {
    while(m_parent[x] != x)
      x = m_parent[x] = m_parent[m_parent[x]];
    return x;
  }
  void join(std::size_t x, std::size_t y) { m_parent[root(x)] = root(y); }
  bool is_root(std::size_t x) { return root(x) == x; }

private:
  std::vector<std::size_t> m_parent;
};

// Why a manifold polygon soup with an edge traversed twice in one direction (`twice`) is no
// oriented surface: if every edge has two faces and the Euler characteristic V - E + F of the
// used vertices is odd, it is no closed orientable surface at all (a closed orientable surface
// has 2 - 2g); if the faces cannot be reoriented consistently (a search across the edges finds a
// face that must be flipped both ways) it is not orientable (a Klein bottle or a projective
// plane with handles); otherwise the faces are only inconsistently oriented.
inline std::string
orientation_problem(std::size_t point_count,
                    const std::vector<std::vector<std::size_t>>& polygons,
                    const std::map<std::pair<std::size_t, std::size_t>, int>& edges,
                    const std::pair<std::size_t, std::size_t>& twice) {
  const std::string inconsistent = "inconsistent orientation: two faces traverse the edge from "
                                   "vertex " +
                                   std::to_string(twice.first) + " to vertex " +
                                   std::to_string(twice.second) + " in the same direction";
  bool closed = true;
  for(const auto& e : edges)
    closed = closed && e.second == 2;
  std::vector<char> used(point_count, 0);
  for(const std::vector<std::size_t>& f : polygons)
    for(std::size_t v : f)
      used[v] = 1;
  const long long chi = (long long)std::count(used.begin(), used.end(), 1) -
                        (long long)edges.size() + (long long)polygons.size();
  if(closed && chi % 2 != 0)
    return "Euler characteristic V - E + F = " + std::to_string(chi) +
           " is odd: not a closed orientable surface (those of genus g have 2 - 2g) but a "
           "non-orientable one, such as a projective plane";
  // orientability: give each face a sign so that neighbours traverse shared edges oppositely
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, bool>>> sides;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t k = 0; k < polygons[f].size(); ++k) {
      const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % polygons[f].size()];
      sides[{std::min(a, b), std::max(a, b)}].push_back({f, a < b});
    }
  std::vector<int> sign(polygons.size(), 0);
  for(std::size_t start = 0; start < polygons.size(); ++start) {
    if(sign[start] != 0)
      continue;
    sign[start] = 1;
    std::vector<std::size_t> stack(1, start);
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      for(std::size_t k = 0; k < polygons[f].size(); ++k) {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % polygons[f].size()];
        const bool forward = a < b;
        for(const auto& side : sides[{std::min(a, b), std::max(a, b)}]) {
          if(side.first == f)
            continue;
          // the neighbour must traverse the edge the other way once both signs are applied
          const int wanted = side.second == forward ? -sign[f] : sign[f];
          if(sign[side.first] == 0) {
            sign[side.first] = wanted;
            stack.push_back(side.first);
          } else if(sign[side.first] != wanted) {
            return "not orientable: no orientation of the faces is consistent (a surface such "
                   "as a Klein bottle; Euler characteristic V - E + F = " +
                   std::to_string(chi) + ")";
          }
        }
      }
    }
  }
  return inconsistent + " (the faces can be reoriented consistently, e.g. with "
                        "CGAL::Polygon_mesh_processing::orient_polygon_soup())";
}

// Why a file that CGAL::IO::read_polygon_mesh() refuses is not a surface: read as a polygon
// soup, the first non-manifold edge (more than two faces), non-manifold vertex (faces in several
// fans) or edge traversed twice in one direction (inconsistent orientation), by vertex indices
// of the file (0-based); "malformed file" if even the soup cannot be read.
inline std::string soup_problem(const std::string& file) {
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(file, points, polygons) || polygons.empty())
    return "malformed file";
  std::map<std::pair<std::size_t, std::size_t>, int> directed;   // face sides per direction
  std::map<std::pair<std::size_t, std::size_t>, int> undirected; // faces per edge
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> link(points.size());
  for(const std::vector<std::size_t>& f : polygons)
    for(std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = f[k], b = f[(k + 1) % f.size()], c = f[(k + 2) % f.size()];
      if(a >= points.size() || b >= points.size() || c >= points.size())
        return "a face refers to a missing vertex";
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      link[b].push_back({a, c}); // the corner at b joins its neighbours a and c
    }
  for(const auto& e : undirected)
    if(e.second > 2)
      return "non-manifold edge: " + std::to_string(e.second) +
             " faces share the edge of vertices " + std::to_string(e.first.first) + " and " +
             std::to_string(e.first.second);
  for(const auto& e : directed)
    if(e.second > 1)
      return orientation_problem(points.size(), polygons, undirected, e.first);
  // the fans around each vertex: its corners, joined where they share a neighbour
  for(std::size_t v = 0; v < points.size(); ++v) {
    const auto& corners = link[v];
    if(corners.size() < 2)
      continue;
    Disjoint_sets fans_of(corners.size());
    std::map<std::size_t, std::size_t> corner_of_neighbour;
    for(std::size_t i = 0; i < corners.size(); ++i)
      for(std::size_t u : {corners[i].first, corners[i].second}) {
        const auto it = corner_of_neighbour.find(u);
        if(it == corner_of_neighbour.end())
          corner_of_neighbour[u] = i;
        else
          fans_of.join(i, it->second);
      }
    std::size_t fans = 0;
    for(std::size_t i = 0; i < corners.size(); ++i)
      fans += fans_of.is_root(i) ? 1 : 0;
    if(fans > 1)
      return "non-manifold vertex " + std::to_string(v) + ": " + std::to_string(fans) +
             " fans of faces meet there";
  }
  return "not an oriented 2-manifold surface";
}

// the number of vertices at each position of `m`
inline std::map<std::array<double, 3>, int> vertices_per_position(const Mesh& m) {
  std::map<std::array<double, 3>, int> count;
  for(Mesh::Vertex_index v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    ++count[{{p.x(), p.y(), p.z()}}];
  }
  return count;
}

// Details for the message of an input mesh that the CIT refuses: the number of connected
// components of a disconnected mesh; for a mesh with boundary, how many boundary edges it has and
// how many of their vertices share their position with another vertex (an unwelded seam).
inline std::string mesh_problem_details(const Mesh& m, CIT::Error_code ec) {
  if(ec == CIT::ERROR_DISCONNECTED_MESH) {
    Disjoint_sets component_of(m.number_of_vertices() + m.number_of_removed_vertices());
    for(Mesh::Edge_index e : m.edges())
      component_of.join(std::size_t(m.vertex(e, 0)), std::size_t(m.vertex(e, 1)));
    std::size_t components = 0;
    for(Mesh::Vertex_index v : m.vertices())
      components += component_of.is_root(std::size_t(v)) ? 1 : 0;
    // a non-manifold vertex in the file is split by the reader into duplicates, one per
    // component that meets there
    const std::map<std::array<double, 3>, int> count = vertices_per_position(m);
    std::size_t shared = 0;
    for(const auto& pc : count)
      shared += pc.second > 1 ? 1 : 0;
    std::string details = " (" + std::to_string(components) + " connected components";
    if(shared > 0)
      details += "; " + std::to_string(shared) +
                 " positions hold several vertices: non-manifold vertices of the file, split "
                 "by the reader?";
    return details + ")";
  }
  if(ec == CIT::ERROR_NOT_CLOSED) {
    std::size_t border_edges = 0;
    std::vector<Mesh::Vertex_index> border_vertices;
    for(Mesh::Halfedge_index h : m.halfedges())
      if(m.is_border(h)) {
        ++border_edges;
        border_vertices.push_back(m.target(h));
      }
    const std::map<std::array<double, 3>, int> count = vertices_per_position(m);
    std::size_t shared = 0;
    for(Mesh::Vertex_index v : border_vertices) {
      const K::Point_3& p = m.point(v);
      shared += count.at({{p.x(), p.y(), p.z()}}) > 1 ? 1 : 0;
    }
    std::string details = " (" + std::to_string(border_edges) + " boundary edges";
    if(shared > 0)
      details += "; " + std::to_string(shared) +
                 " of their vertices share their position with another vertex: an unwelded "
                 "seam? Merge the duplicate vertices, e.g. with "
                 "CGAL::Polygon_mesh_processing::stitch_borders()";
    return details + ")";
  }
  return std::string();
}

} // namespace cit_map

#endif // CIT_MAP_SOUP_DIAGNOSTICS_H
