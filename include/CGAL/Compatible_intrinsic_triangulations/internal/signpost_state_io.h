// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_STATE_IO_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_STATE_IO_H

// Writing and reading the whole state of a signpost triangulation (checkpoints of the optimizer).
// Member functions of Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
void Signpost_core<Layout>::write_state(std::ostream& os) const {
  const Triangulation& t = m_tri;
  for(const std::vector<int>* v :
      {&t.next_halfedge, &t.target_vertex, &t.incident_face, &t.vertex_halfedge, &t.face_halfedge,
       &t.free_vertices, &t.free_edges, &t.free_faces, &m_on_edge_head, &m_on_edge_next})
    write_block(os, *v);
  for(const std::vector<double>* v : {&t.edge_length, &t.signpost, &t.vertex_angle_sum})
    write_block(os, *v);
  std::vector<int> kind_element;
  std::vector<double> coordinates;
  for(const Surface_point& p : m_location) {
    kind_element.push_back(int(p.kind));
    kind_element.push_back(p.element);
    coordinates.insert(coordinates.end(), p.coordinates.begin(), p.coordinates.end());
  }
  write_block(os, kind_element);
  write_block(os, coordinates);
}

template <class Layout>
bool Signpost_core<Layout>::read_state(std::istream& is) {
  Triangulation t;
  std::vector<int> head, next, kind_element;
  std::vector<double> coordinates;
  for(std::vector<int>* v :
      {&t.next_halfedge, &t.target_vertex, &t.incident_face, &t.vertex_halfedge, &t.face_halfedge,
       &t.free_vertices, &t.free_edges, &t.free_faces, &head, &next})
    if(!read_block(is, *v))
      return false;
  for(std::vector<double>* v : {&t.edge_length, &t.signpost, &t.vertex_angle_sum})
    if(!read_block(is, *v))
      return false;
  if(!read_block(is, kind_element) || !read_block(is, coordinates))
    return false;
  // sizes and index ranges (enough for the navigation never to leave the arrays)
  const std::size_t nh = t.next_halfedge.size(), nv = t.vertex_halfedge.size(),
                    nf = t.face_halfedge.size();
  if(nh % 2 != 0 || t.target_vertex.size() != nh || t.incident_face.size() != nh ||
     t.signpost.size() != nh || t.edge_length.size() != nh / 2 || t.vertex_angle_sum.size() != nv ||
     next.size() != nv || kind_element.size() != 2 * nv || coordinates.size() != 3 * nv ||
     head.size() != m_on_edge_head.size() || nv < std::size_t(m_num_original_vertices))
    return false;
  auto in = [](int i, std::size_t n) { return i == null_index || (i >= 0 && std::size_t(i) < n); };
  for(std::size_t h = 0; h < nh; ++h)
    if(!in(t.next_halfedge[h], nh) || !in(t.target_vertex[h], nv) || !in(t.incident_face[h], nf))
      return false;
  for(int h : t.vertex_halfedge)
    if(!in(h, nh))
      return false;
  for(int h : t.face_halfedge)
    if(!in(h, nh))
      return false;
  for(int v : head)
    if(!in(v, nv))
      return false;
  for(int v : next)
    if(!in(v, nv))
      return false;
  if(!t.is_consistent())
    return false;
  {
    // the per-input-edge vertex lists: disjoint chains (no cycle to walk forever)
    std::vector<char> listed(nv, 0);
    for(int v : head)
      for(; v != null_index; v = next[v]) {
        if(listed[v])
          return false;
        listed[v] = 1;
      }
  }
  const Triangulation& I = input();
  std::vector<Surface_point> location(nv);
  for(std::size_t v = 0; v < nv; ++v) {
    Surface_point& p = location[v];
    const int kind = kind_element[2 * v], e = kind_element[2 * v + 1];
    if(kind < 0 || kind > 2)
      return false;
    p.kind = Surface_point::Kind(kind);
    p.element = e;
    const int cap = p.is_vertex() ? I.vertices_capacity()
                    : p.is_edge() ? I.edges_capacity()
                                  : I.faces_capacity();
    if(t.vertex_halfedge[v] != null_index && (e < 0 || e >= cap))
      return false;
    for(int c = 0; c < 3; ++c)
      p.coordinates[std::size_t(c)] = coordinates[3 * v + std::size_t(c)];
  }
  m_tri = std::move(t);
  m_location = std::move(location);
  m_on_edge_head = std::move(head);
  m_on_edge_next = std::move(next);
  return true;
}

template <class Layout>
bool Signpost_core<Layout>::stream_holds(std::istream& is, std::uint64_t bytes) {
  const std::istream::pos_type here = is.tellg();
  if(here == std::istream::pos_type(-1))
    return true;
  is.seekg(0, std::ios::end);
  const std::istream::pos_type end = is.tellg();
  is.seekg(here);
  return end != std::istream::pos_type(-1) && end >= here && std::uint64_t(end - here) >= bytes;
}

template <class Layout>
template <class T>
void Signpost_core<Layout>::write_block(std::ostream& os, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  os.write(reinterpret_cast<const char*>(&n), sizeof n);
  os.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
}

template <class Layout>
template <class T>
bool Signpost_core<Layout>::read_block(std::istream& is, std::vector<T>& v) {
  std::uint64_t n = 0;
  if(!is.read(reinterpret_cast<char*>(&n), sizeof n) || n > (std::uint64_t(1) << 32) ||
     !stream_holds(is, n * sizeof(T)))
    return false;
  v.resize(std::size_t(n));
  return bool(is.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T))));
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_STATE_IO_H
