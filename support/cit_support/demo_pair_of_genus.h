// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CIT_SUPPORT_DEMO_PAIR_OF_GENUS_H
#define CIT_SUPPORT_DEMO_PAIR_OF_GENUS_H

// Support code of the tests, benchmarks, examples and cit_map (support/README.md): not part of
// the installed package.
//
/// \file demo_pair_of_genus.h
/// A built-in pair of closed surfaces of any genus: two different tessellations of one smooth
/// surface with \f$g\f$ handles, the second one deformed smoothly and non-isometrically, with
/// the images of their vertices on each other. For demos, tests and benchmarks of surfaces with
/// several handles that need no data files.

#include <cit_support/demo_pairs.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_type_config.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/use.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// holds the settings of `make_demo_pair_of_genus()`.
struct Demo_pair_of_genus_options
{
  /// the genus of both surfaces (the number of holes of the plate), at least 0 and at most 20.
  int genus = 2;

  /// sets the approximate number of faces of the first mesh A; the second mesh B gets about 15 %
  /// more. Must be at least `demo_pair_of_genus_minimum_faces(genus)`.
  std::size_t target_faces = 4000;

  /// the number of vertex-to-vertex images (anchors): vertices of A spread over the surface by
  /// farthest-point sampling, each paired with the nearest vertex of B, which is moved onto it
  /// before B is deformed. Their images have weight exactly 1 at the partner vertex, in both
  /// directions (merged pairs for the compatible intrinsic triangulation code).
  std::size_t anchors = 0;
};

/// reports what `make_demo_pair_of_genus()` built.
struct Demo_pair_of_genus_result
{
  /// the genus of both meshes.
  int genus = 0;
  /// the number of vertex-to-vertex images of A (the anchors placed), and of B (the same).
  std::size_t vertex_images = 0;
  /// the largest distance between a vertex and its image, before B is deformed, divided by the
  /// mean edge length of A: the two tessellations approximate one surface, so this is small
  /// (a few hundredths) unless the meshes are too coarse for the surface.
  double max_image_distance = 0.;
  /// the smallest cosine between the normal of a vertex (its faces' area-weighted normals) and
  /// the normal of the face holding its image, before B is deformed: positive unless the meshes
  /// are too coarse for the surface, and close to 1 on fine meshes.
  double min_normal_cosine = 1.;
  /// a one-line human readable description of the two meshes.
  std::string description;
};

/// returns the smallest `Demo_pair_of_genus_options::target_faces` that
/// `make_demo_pair_of_genus()` accepts for `genus`: four times the \f$36 g + 28\f$ faces of its
/// base plate. Coarser remeshings no longer resolve the rims of the holes: the two meshes are
/// then apart by a good part of an edge length, the closest-point images of nearby vertices of A
/// and B can disagree on their order, and such images are no bijection (measured: at three
/// times the plate, genus 2 gives one incompatible quad; from four times, every genus from 2 to
/// 20 builds, with 0, 4 or 12 anchors).
inline std::size_t demo_pair_of_genus_minimum_faces(int genus) {
  return genus < 0 ? 0 : 4 * (36 * std::size_t(genus) + 28);
}

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace demo_pair_of_genus {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using F = Mesh::Face_index;
using Vec3 = std::array<double, 3>;

// The plate's thickness, in units of its grid squares.
constexpr double plate_thickness = 0.6;

// A closed plate of (2g + 1) x 3 unit squares with the g squares (2i + 1, 1) cut out: the
// thickened planar region with g holes, its top at z = t/2, its bottom at z = -t/2 and one wall
// quad along each boundary edge; every quad is cut into two triangles, faces oriented outward.
// Centred at the origin. 36 g + 28 faces, Euler characteristic 2 - 2g.
inline void make_plate(int genus, Mesh& m) {
  const int nx = 2 * genus + 1, ny = 3;
  const auto is_hole = [&](int i, int j) { return j == 1 && i % 2 == 1 && i < nx; };
  const auto is_square = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < ny && !is_hole(i, j);
  };
  std::vector<V> top((nx + 1) * (ny + 1)), bottom((nx + 1) * (ny + 1));
  const auto id = [&](int i, int j) {
    return std::size_t(j) * std::size_t(nx + 1) + std::size_t(i);
  };
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      const double x = i - nx / 2., y = j - ny / 2.;
      top[id(i, j)] = m.add_vertex(K::Point_3(x, y, plate_thickness / 2));
      bottom[id(i, j)] = m.add_vertex(K::Point_3(x, y, -plate_thickness / 2));
    }
  const auto add = [&](V a, V b, V c) {
    const F f = m.add_face(a, b, c);
    CGAL_assertion(f != Mesh::null_face());
    CGAL_USE(f);
  };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      if(!is_square(i, j))
        continue;
      // corners counterclockwise seen from +z
      const std::array<std::size_t, 4> c{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      add(top[c[0]], top[c[1]], top[c[2]]);
      add(top[c[0]], top[c[2]], top[c[3]]);
      add(bottom[c[0]], bottom[c[2]], bottom[c[1]]);
      add(bottom[c[0]], bottom[c[3]], bottom[c[2]]);
      // walls along the sides whose neighbour is a hole or outside
      const std::array<std::array<int, 2>, 4> across{
          {{i, j - 1}, {i + 1, j}, {i, j + 1}, {i - 1, j}}};
      for(int k = 0; k < 4; ++k) {
        if(is_square(across[k][0], across[k][1]))
          continue;
        const std::size_t u = c[k], w = c[(k + 1) % 4]; // the top face traverses u -> w
        add(top[w], top[u], bottom[u]);
        add(top[w], bottom[u], bottom[w]);
      }
    }
  CGAL_postcondition(CGAL::is_closed(m) && CGAL::is_valid_polygon_mesh(m));
  CGAL_postcondition(long(m.number_of_vertices()) - long(m.number_of_edges()) +
                         long(m.number_of_faces()) ==
                     2 - 2 * long(genus));
}

// The smooth non-isometric deformation of B: an anisotropic scaling, then a shear of y along x
// and a shear of z over (x, y). Each of the three is a bijection of space, so an embedded
// surface stays embedded.
inline K::Point_3 deformed(const K::Point_3& p) {
  const double x = p.x(), y = 1.2 * p.y(), z = 1.5 * p.z();
  const double y2 = y + 0.2 * std::sin(1.3 * x);
  const double z2 = z + 0.25 * std::cos(0.9 * x) + 0.08 * y2 * y2;
  return K::Point_3(1.05 * x, y2, z2);
}

inline double mean_edge_length(const Mesh& m) {
  double sum = 0.;
  for(Mesh::Edge_index e : m.edges())
    sum += std::sqrt(
        CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return m.number_of_edges() == 0 ? 0. : sum / double(m.number_of_edges());
}

// The isotropic remeshing of a copy of the reference surface (5 iterations) at a target edge
// length, its elements renumbered contiguously.
inline Mesh remeshed_at(const Mesh& reference, double edge) {
  Mesh m = reference;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(m), edge, m,
                                                     CGAL::parameters::number_of_iterations(5));
  m.collect_garbage();
  return m;
}

// A remeshing of the reference surface with about `target_faces` faces (within 10 %): the edge
// length of equilateral triangles of that count, lengthened by the factor that remeshing's
// edges shorter than the target call for (measured: about 1.3 times as many faces), and
// corrected once from the face count obtained if that is off by more than 10 %.
inline Mesh remeshed(const Mesh& reference, double area, std::size_t target_faces) {
  double edge = 1.14 * std::sqrt(4. * area / (std::sqrt(3.) * double(target_faces)));
  Mesh m = remeshed_at(reference, edge);
  const double ratio = double(m.number_of_faces()) / double(target_faces);
  if(ratio > 1.1 || ratio < 0.9)
    m = remeshed_at(reference, edge * std::sqrt(ratio));
  return m;
}

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// A point of a face: the face and the weights of source(halfedge(f)), target(halfedge(f)),
// target(next(halfedge(f))).
struct Location
{
  F face;
  std::array<double, 3> weights{{0., 0., 0.}};
};

inline std::array<K::Point_3, 3> corners(const Mesh& m, F f) {
  const Mesh::Halfedge_index h = m.halfedge(f);
  return {m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))};
}

inline K::Vector_3 unit_normal(const Mesh& m, F f) {
  const std::array<K::Point_3, 3> c = corners(m, f);
  const K::Vector_3 n = CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

// The unit normal of a vertex: the sum of its faces' area-weighted normals, normalized.
inline K::Vector_3 vertex_normal(const Mesh& m, V v) {
  K::Vector_3 n(0, 0, 0);
  for(F f : CGAL::faces_around_target(m.halfedge(v), m)) {
    const std::array<K::Point_3, 3> c = corners(m, f);
    n = n + CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
  }
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

// The smallest barycentric weight of an image that is not an anchor: a closest point at a
// vertex or on an edge of the other mesh (where that mesh is convex, or where the two meshes
// cross) is moved this far inside the face, so that no image is a vertex-to-vertex image by
// accident and none lies exactly on an edge (1e-4 of the face's size; the correspondence is
// only approximate at the scale of the distance between the meshes anyway).
constexpr double minimum_weight = 1e-4;

// The closest point of `m` to p, as a location (barycentric weights clamped to
// [minimum_weight, 1] and renormalized).
inline Location locate(const Mesh& m, const Tree& tree, const K::Point_3& p) {
  const auto hit = tree.closest_point_and_primitive(p);
  Location loc;
  loc.face = hit.second;
  const std::array<K::Point_3, 3> c = corners(m, loc.face);
  const K::Vector_3 e1 = c[1] - c[0], e2 = c[2] - c[0], d = hit.first - c[0];
  const double d11 = e1 * e1, d12 = e1 * e2, d22 = e2 * e2, d1 = d * e1, d2 = d * e2;
  const double det = d11 * d22 - d12 * d12;
  double w1 = det > 0 ? (d22 * d1 - d12 * d2) / det : 1. / 3.;
  double w2 = det > 0 ? (d11 * d2 - d12 * d1) / det : 1. / 3.;
  std::array<double, 3> w{1. - w1 - w2, w1, w2};
  double sum = 0.;
  for(double& x : w) {
    x = (std::min)(1., (std::max)(minimum_weight, x));
    sum += x;
  }
  for(double& x : w)
    x /= sum;
  loc.weights = w;
  return loc;
}

// A location of vertex v with weight exactly 1 at v.
inline Location at_vertex(const Mesh& m, V v) {
  Location loc;
  const Mesh::Halfedge_index h = m.halfedge(v); // target(h) == v
  loc.face = m.face(h);
  const Mesh::Halfedge_index h0 = m.halfedge(loc.face);
  for(int k = 0; k < 3; ++k) {
    const V c = k == 0 ? m.source(h0) : k == 1 ? m.target(h0) : m.target(m.next(h0));
    loc.weights[k] = c == v ? 1. : 0.;
  }
  return loc;
}

// Is moving v to p harmless: no incident face turns by more than 60 degrees or gets an angle
// below 10 degrees?
inline bool can_move(const Mesh& m, V v, const K::Point_3& p) {
  Mesh::Halfedge_index h = m.halfedge(v);
  for(F f : CGAL::faces_around_target(h, m)) {
    const std::array<K::Point_3, 3> c = corners(m, f);
    std::array<K::Point_3, 3> moved = c;
    for(int k = 0; k < 3; ++k)
      if(c[k] == m.point(v))
        moved[k] = p;
    const K::Vector_3 n0 = CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
    const K::Vector_3 n1 = CGAL::cross_product(moved[1] - moved[0], moved[2] - moved[0]);
    const double l0 = std::sqrt(n0.squared_length()), l1 = std::sqrt(n1.squared_length());
    if(!(l0 > 0 && l1 > 0) || n0 * n1 < 0.5 * l0 * l1)
      return false;
    for(int k = 0; k < 3; ++k) {
      const K::Vector_3 a = moved[(k + 1) % 3] - moved[k], b = moved[(k + 2) % 3] - moved[k];
      const double s = std::sqrt(CGAL::cross_product(a, b).squared_length()), dt = a * b;
      if(std::atan2(s, dt) < 10. * CGAL_PI / 180.)
        return false;
    }
  }
  return true;
}

// Vertices of `a` spread over the surface: farthest-point sampling from vertex 0 in the
// Euclidean distance (deterministic).
inline std::vector<V> spread_vertices(const Mesh& a, std::size_t count) {
  std::vector<V> chosen;
  if(count == 0 || a.number_of_vertices() == 0)
    return chosen;
  std::vector<double> distance(a.number_of_vertices(), (std::numeric_limits<double>::max)());
  V next = *a.vertices().begin();
  while(chosen.size() < (std::min)(count, std::size_t(a.number_of_vertices()))) {
    chosen.push_back(next);
    double farthest = -1.;
    for(V v : a.vertices()) {
      const double d = CGAL::squared_distance(a.point(v), a.point(chosen.back()));
      distance[v.idx()] = (std::min)(distance[v.idx()], d);
      if(distance[v.idx()] > farthest) {
        farthest = distance[v.idx()];
        next = v;
      }
    }
  }
  return chosen;
}

// The mesh's points and faces (corners in Face_location order) as a soup for
// demo_pairs::build(), and its images as locations in the corner order of the faces built.
inline demo_pairs::Soup soup_of(const Mesh& m) {
  demo_pairs::Soup soup;
  for(V v : m.vertices())
    soup.points.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  for(F f : m.faces()) {
    const Mesh::Halfedge_index h = m.halfedge(f);
    soup.triangles.push_back({std::size_t(m.source(h).idx()), std::size_t(m.target(h).idx()),
                              std::size_t(m.target(m.next(h)).idx())});
  }
  return soup;
}

template <class TriangleMesh>
std::vector<demo_pairs::Located>
in_built_order(const std::vector<Location>& images,
               const demo_pairs::Soup& target_soup,
               const demo_pairs::Built_mesh<TriangleMesh>& target) {
  std::vector<demo_pairs::Located> located(images.size());
  for(std::size_t i = 0; i < images.size(); ++i) {
    const std::size_t f = images[i].face.idx();
    located[i].face = f;
    for(int k = 0; k < 3; ++k)
      for(int j = 0; j < 3; ++j)
        if(target.corners[f][k] == target_soup.triangles[f][j])
          located[i].weights[k] = images[i].weights[j];
  }
  return located;
}

} // namespace demo_pair_of_genus
} // namespace internal
#endif // DOXYGEN_RUNNING

/// fills `a` and `b` with two differently tessellated, non-isometric closed surfaces of genus
/// `options.genus` and `a_to_b`, `b_to_a` with the images of their vertices on each other.
///
/// The surface: a plate of \f$(2g + 1) \times 3\f$ unit squares, 0.6 thick, with \f$g\f$ square
/// holes in a row (\f$36 g + 28\f$ triangles), smoothed by Loop
/// subdivision into a reference mesh \f$R\f$ of at least 1.15 `options.target_faces` faces. A and
/// B are two isotropic remeshings of \f$R\f$ (CGAL's `isotropic_remeshing()`, 5 iterations,
/// target edge lengths for \f$T\f$ and \f$1.15\,T\f$ faces within 10 %, \f$T\f$ =
/// `options.target_faces`), so their vertices lie on \f$R\f$ but nowhere in the same pattern.
/// The image of a vertex is the closest point of the other mesh (an AABB tree), with barycentric
/// weights clamped to [0, 1] and renormalized; the two image maps are thus inverse to each other
/// up to the distance between two tessellations of one surface. Then B is deformed by a smooth
/// bijection of space (an anisotropic scaling and two shears, so that it stays embedded) while
/// its images, being barycentric, stay; A is not deformed.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \tparam ImageMapA a model of `WritablePropertyMap` from the vertices of `a` to PMP's
///         `Face_location` on `b` (see `make_demo_pair_genus0()`).
/// \tparam ImageMapB the same, from the vertices of `b` to locations on `a`.
/// \param a the first mesh; must be empty (its property maps are kept).
/// \param b the second mesh; must be empty.
/// \param a_to_b receives the image on `b` of every vertex of `a`.
/// \param b_to_a receives the image on `a` of every vertex of `b`.
/// \param options the genus, the size and the anchors of the pair.
/// \returns how far the images are from their vertices, and a description.
/// \pre `a` and `b` are empty, `0 <= options.genus <= 20` and
///      `options.target_faces >= demo_pair_of_genus_minimum_faces(options.genus)`.
template <class TriangleMesh, class ImageMapA, class ImageMapB>
Demo_pair_of_genus_result
make_demo_pair_of_genus(TriangleMesh& a,
                        TriangleMesh& b,
                        ImageMapA a_to_b,
                        ImageMapB b_to_a,
                        const Demo_pair_of_genus_options& options = Demo_pair_of_genus_options()) {
  namespace D = internal::demo_pair_of_genus;
  CGAL_precondition(options.genus >= 0 && options.genus <= 20);
  CGAL_precondition(options.target_faces >= demo_pair_of_genus_minimum_faces(options.genus));
  CGAL_precondition(CGAL::is_empty(a) && CGAL::is_empty(b));

  // the reference surface
  D::Mesh reference;
  D::make_plate(options.genus, reference);
  const std::size_t target_a = options.target_faces;
  const std::size_t target_b = options.target_faces + (options.target_faces * 3 + 19) / 20;
  int levels = 0;
  while(reference.number_of_faces() < target_b) {
    CGAL::Subdivision_method_3::Loop_subdivision(reference,
                                                 CGAL::parameters::number_of_iterations(1));
    ++levels;
  }
  const double area = CGAL::Polygon_mesh_processing::area(reference);

  // two tessellations of it
  D::Mesh ma = D::remeshed(reference, area, target_a);
  D::Mesh mb = D::remeshed(reference, area, target_b);

  // anchors: vertices of A, each with the nearest vertex of B moved onto it
  std::vector<std::pair<D::V, D::V>> anchors;
  std::vector<char> b_taken(mb.number_of_vertices(), 0);
  for(D::V va : D::spread_vertices(ma, options.anchors)) {
    D::V best;
    double best_distance = (std::numeric_limits<double>::max)();
    for(D::V vb : mb.vertices()) {
      const double d = CGAL::squared_distance(ma.point(va), mb.point(vb));
      if(!b_taken[vb.idx()] && d < best_distance) {
        best_distance = d;
        best = vb;
      }
    }
    if(best == D::V() || !D::can_move(mb, best, ma.point(va)))
      continue;
    mb.point(best) = ma.point(va);
    b_taken[best.idx()] = 1;
    anchors.emplace_back(va, best);
  }

  // the images: closest points, exact at the anchors
  D::Tree tree_a(faces(ma).first, faces(ma).second, ma);
  D::Tree tree_b(faces(mb).first, faces(mb).second, mb);
  tree_a.accelerate_distance_queries();
  tree_b.accelerate_distance_queries();
  std::vector<D::Location> images_a(ma.number_of_vertices()), images_b(mb.number_of_vertices());
  Demo_pair_of_genus_result result;
  result.genus = options.genus;
  double max_distance = 0.;
  const auto locate_all = [&](const D::Mesh& from, const D::Mesh& to, const D::Tree& tree,
                              std::vector<D::Location>& images) {
    for(D::V v : from.vertices()) {
      images[v.idx()] = D::locate(to, tree, from.point(v));
      max_distance = (std::max)(max_distance, std::sqrt(tree.squared_distance(from.point(v))));
      result.min_normal_cosine =
          (std::min)(result.min_normal_cosine,
                     D::vertex_normal(from, v) * D::unit_normal(to, images[v.idx()].face));
    }
  };
  locate_all(ma, mb, tree_b, images_a);
  locate_all(mb, ma, tree_a, images_b);
  for(const auto& anchor : anchors) {
    images_a[anchor.first.idx()] = D::at_vertex(mb, anchor.second);
    images_b[anchor.second.idx()] = D::at_vertex(ma, anchor.first);
  }
  const double edge_a = D::mean_edge_length(ma);
  result.max_image_distance = edge_a > 0 ? max_distance / edge_a : 0.;
  result.vertex_images = anchors.size();

  // B deformed, then both copied into the user's meshes
  for(D::V v : mb.vertices())
    mb.point(v) = D::deformed(mb.point(v));
  namespace P = internal::demo_pairs;
  const P::Soup soup_a = D::soup_of(ma), soup_b = D::soup_of(mb);
  const P::Built_mesh<TriangleMesh> built_a = P::build(soup_a.points, soup_a.triangles, a);
  const P::Built_mesh<TriangleMesh> built_b = P::build(soup_b.points, soup_b.triangles, b);
  P::put_images(built_a, built_b, D::in_built_order(images_a, soup_b, built_b), a_to_b);
  P::put_images(built_b, built_a, D::in_built_order(images_b, soup_a, built_a), b_to_a);

  const auto counts = [](const D::Mesh& m) {
    return std::to_string(m.number_of_vertices()) + " vertices, " +
           std::to_string(m.number_of_faces()) + " faces";
  };
  result.description =
      "genus " + std::to_string(options.genus) + " plate with " + std::to_string(options.genus) +
      " holes, Loop-subdivided " + std::to_string(levels) + " times (" +
      std::to_string(reference.number_of_faces()) + " faces); A: isotropic remeshing (" +
      counts(ma) + "); B: another isotropic remeshing, deformed (" + counts(mb) + ")" +
      (anchors.empty() ? std::string() : ", " + std::to_string(anchors.size()) + " anchors");
  return result;
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CIT_SUPPORT_DEMO_PAIR_OF_GENUS_H
