// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_3_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_3_H

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Initialization_statistics.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/parallel.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/patch_repair.h>

#include <array>
#include <chrono>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// holds the options of `Compatible_intrinsic_triangulation_3::initialize()`.
struct Initialization_options
{
  /// keep vertex-to-vertex image pairs merged forever (anchors) instead of splitting them
  bool fix_anchors = false;
  /// an inserted vertex whose largest barycentric coordinate on its input face is at least
  /// `1 - snap_threshold` may be merged with the original vertex of that corner
  double snap_threshold = 0.005;
  /// barycentric weights of the images below this value are set to zero, so that an image
  /// within rounding of an input edge or vertex lies exactly on it (the traces of the edges
  /// around such a vertex could otherwise disagree on which side of the input edge it is).
  /// 1e-12 until 2026-12-24: images \f$10^{-11}\f$ to \f$10^{-9}\f$ of their face's size from
  /// an input edge still gave traces that cross that edge within rounding of the vertex, and
  /// overlays that could not be assembled; \f$10^{-8}\f$ moves an image by at most that part of
  /// its face. An image that this would turn into a vertex point is left on an edge (only its
  /// smallest weight is set to zero) unless the vertex's own image is turned into, or given as,
  /// this image's vertex: a vertex-to-vertex pair must be mutual
  double zero_weight = 1e-8;
  /// relative area margin of every flip (see `Signpost_tolerances`)
  double flip_min_relative_area = 1e-6;
  /// the merge patterns of the repair stage treat a patch corner as reflex when its angle is at
  /// least \f$\pi\f$ minus this (in the normalized angle, see the user manual): a corner that
  /// is straight up to rounding, such as an image on an input edge with the patch boundary
  /// along that edge, then counts as reflex, which it is for the purpose of the patterns (the
  /// other diagonal of its quad is degenerate). 0: the rule of the reference, at least
  /// \f$\pi\f$, which leaves such patches incompatible
  double straight_angle_tolerance = 1e-9;
  /// threads for the insertion of the images and the Delaunay flips (the two models are
  /// processed at once with 2 or more); the result does not depend on it
  int threads = 1;
  /// after the max-min-angle flips, flip corresponding edges (flippable on both sides) while a
  /// flip lowers the symmetric Dirichlet energy of its two faces by more than this relative
  /// amount; negative (the default): no such flips, the connectivity of the paper
  double energy_flip_margin = -1;
  /// rounds of patch repair when incompatible patches remain: the images of the vertices inside
  /// each patch are replaced by those of a bijection between the two sides' patches (two Tutte
  /// embeddings of the patches onto one disk, their common boundary fixed), the rest of the map
  /// untouched, and the CIT is built again; round k grows the patches by k rings of faces. 0: fail
  /// as the reference does. The optimizer's trial builds never repair.
  int patch_repair_rounds = 4;
  /// when FlipToCompatible leaves incompatible edges, flip them on each model in turn toward the
  /// Delaunay triangulation of the same vertices in the *other* model's metric (its chordal
  /// distances), then run FlipToCompatible again, before the paper's repair stages. Where a map
  /// stretches a region along one direction and compresses it across (an anisotropic map, as
  /// between a long thin limb and a short thick one), the two models' own Delaunay triangulations
  /// differ over that whole region, which the local subroutines of FlipToCompatible cannot
  /// reconcile; for a map that is affine over the region, these flips reach one common
  /// triangulation. Not in the paper; `false`: the construction of the paper
  bool flip_toward_other_metric = true;
  /// an image that cannot be inserted as given, because it is, in double precision, the image of
  /// another vertex or a vertex already merged (as where an embedding collapsed a region), is
  /// moved toward the centroid of its input face, by \f$10^{-9}\f$ of the way and then 8 times
  /// more at each try, until it can be inserted; vertex-to-vertex images (anchors) are never
  /// moved. `false`: such images are an error (`ERROR_INCONSISTENT_VERTEX_IMAGES` or
  /// `ERROR_DEGENERATE_INSERTION`), as in the reference
  bool separate_coinciding_images = true;
};

/// \ingroup PkgCITRef
/// is a compatible intrinsic triangulation (CIT) of two closed triangle meshes A and B of equal
/// genus: a signpost intrinsic triangulation over A and one over B with identical connectivity,
/// so that mapping each intrinsic triangle of A linearly onto its partner on B is a continuous,
/// bijective, piecewise-linear map.
///
/// `initialize()` builds it from vertex images (every vertex of A located on B and vice versa)
/// with the pipeline of Takayama 2022, Sec. 4: insertion of the images, intrinsic Delaunay
/// flipping, merging of nearby vertex pairs, FlipToCompatible, splitting of merged vertices and
/// max-min-angle flips.
///
/// Sides are numbered 0 (A) and 1 (B). Vertices correspond through shared identities: A's input
/// vertex `a` on A and its inserted copy on B, B's input vertex `b` on B and its copy on A.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam Traits_ a model of `CompatibleIntrinsicTriangulationTraits_3` (default: the traits
///         of `Signpost_intrinsic_triangulation_3`)
template <class TriangleMesh, class Traits_ = CGAL::Default>
class Compatible_intrinsic_triangulation_3
{
public:
  /// the signpost triangulation type of each side
  typedef Signpost_intrinsic_triangulation_3<TriangleMesh, Traits_> Signpost;
  /// the traits class
  typedef typename Signpost::Traits Traits;
  /// a point of an input mesh (PMP's `Face_location`)
  typedef typename Signpost::Face_location Face_location;
  /// an index of an intrinsic element (-1 is null)
  typedef int Index;

  /// the kind of an intrinsic vertex
  enum Vertex_kind {
    ORIGINAL, ///< an input vertex of this side
    INSERTED, ///< the image of an input vertex of the other side
    MERGED,   ///< an input vertex of both sides at once (temporarily, before splitting)
    ANCHOR    ///< a merged pair kept merged (`Initialization_options::fix_anchors`)
  };

  /// reads both meshes (see `Signpost_intrinsic_triangulation_3::initialize()`); check
  /// `error_code()`
  template <class NamedParametersA = parameters::Default_named_parameters,
            class NamedParametersB = parameters::Default_named_parameters>
  Compatible_intrinsic_triangulation_3(
      const TriangleMesh& a,
      const TriangleMesh& b,
      const NamedParametersA& np_a = parameters::default_values(),
      const NamedParametersB& np_b = parameters::default_values()) {
    m_input_error[0] = m_fresh[0].initialize(a, np_a);
    m_input_error[1] = m_fresh[1].initialize(b, np_b);
    if(m_input_error[0] == OK && m_input_error[1] == OK) {
      const auto euler = [](const Signpost& s) {
        return s.number_of_vertices() - s.number_of_edges() + s.number_of_faces();
      };
      if(euler(m_fresh[0]) != euler(m_fresh[1]))
        m_input_error[1] = ERROR_GENUS_MISMATCH;
    }
    m_sp = m_fresh;
    repoint();
  }

  /// copies the whole state
  Compatible_intrinsic_triangulation_3(const Compatible_intrinsic_triangulation_3& o)
    : m_fresh(o.m_fresh)
    , m_sp(o.m_sp)
    , m_core(o.m_core)
    , m_input_error(o.m_input_error)
    , m_message(o.m_message)
    , m_options(o.m_options)
    , m_built_from(o.m_built_from) {
    repoint();
    std::lock_guard<std::mutex> lock(o.m_overlay_mutex);
    m_overlay = o.m_overlay;
    m_overlay_edge_images = o.m_overlay_edge_images;
  }
  /// copies the whole state
  Compatible_intrinsic_triangulation_3& operator=(const Compatible_intrinsic_triangulation_3& o) {
    m_fresh = o.m_fresh;
    m_sp = o.m_sp;
    m_core = o.m_core;
    m_input_error = o.m_input_error;
    m_message = o.m_message;
    m_options = o.m_options;
    m_built_from = o.m_built_from;
    repoint();
    if(this != &o) {
      std::scoped_lock lock(m_overlay_mutex, o.m_overlay_mutex);
      m_overlay = o.m_overlay;
      m_overlay_edge_images = o.m_overlay_edge_images;
    }
    return *this;
  }

  /// returns the first input problem found by the constructor for side `side` (the genus
  /// mismatch is reported on side 1)
  Error_code error_code(int side) const { return m_input_error[side]; }
  /// returns `OK` if both meshes were read without problem, else the first problem
  Error_code error_code() const {
    return m_input_error[0] != OK ? m_input_error[0] : m_input_error[1];
  }

  /// builds the CIT from the vertex images: `a_to_b` maps every vertex of A to a
  /// `Face_location` on B, `b_to_a` every vertex of B to one on A (readable property maps).
  /// Returns `OK` on success; otherwise `message()` and `number_of_incompatible_edges()`
  /// describe what is left.
  template <class ImageMapA, class ImageMapB>
  Error_code initialize(const ImageMapA& a_to_b,
                        const ImageMapB& b_to_a,
                        const Initialization_options& options = Initialization_options()) {
    if(error_code() != OK) {
      invalidate_overlay();
      m_message = get_error_message(error_code());
      return error_code();
    }
    // images as surface points of the other input mesh, weights below zero_weight set to zero
    std::array<std::vector<Surface_point>, 2> images;
    std::array<std::vector<Face_location>, 2> given;
    for(int s = 0; s < 2; ++s) {
      const Signpost& P = m_fresh[s];
      images[s].resize(P.number_of_original_vertices());
      given[s].resize(P.number_of_original_vertices());
      for(int i = 0; i < P.number_of_original_vertices(); ++i) {
        given[s][i] = s == 0 ? get(a_to_b, P.input_vertex(i)) : get(b_to_a, P.input_vertex(i));
        if(!m_fresh[1 - s].is_valid_location(given[s][i])) {
          invalidate_overlay();
          m_core.valid = false;
          const char* names[2] = {"A", "B"};
          m_message = std::string("the image of vertex ") + std::to_string(i) + " of " + names[s] +
                      " is not a location on " + names[1 - s] +
                      " (a face of that mesh and finite, non-negative weights with a positive "
                      "sum)";
          return ERROR_INCONSISTENT_VERTEX_IMAGES;
        }
        Face_location loc = given[s][i];
        for(auto& w : loc.second)
          if(w < options.zero_weight)
            w = 0;
        images[s][i] = m_fresh[1 - s].to_surface_point(loc);
      }
    }
    // An image that the zeroing alone made a vertex is kept off that vertex unless the image of
    // the vertex is this one's vertex (a vertex-to-vertex pair must be mutual): only its
    // smallest weight is set to zero, which leaves it on the edge, a rounding from the vertex.
    for(int s = 0; s < 2; ++s)
      for(std::size_t i = 0; i < images[s].size(); ++i) {
        if(!images[s][i].is_vertex())
          continue;
        int given_zeros = 0;
        for(const auto& w : given[s][i].second)
          given_zeros += w == 0 ? 1 : 0;
        const std::size_t j = std::size_t(images[s][i].element);
        const bool mutual = j < images[1 - s].size() && images[1 - s][j].is_vertex() &&
                            std::size_t(images[1 - s][j].element) == i;
        if(given_zeros >= 2 || mutual)
          continue;
        Face_location loc = given[s][i];
        int smallest = 0;
        for(int k = 1; k < 3; ++k)
          if(loc.second[k] < loc.second[smallest])
            smallest = k;
        loc.second[smallest] = 0;
        images[s][i] = m_fresh[1 - s].to_surface_point(loc);
      }
    return initialize_from_points(images, options);
  }

#ifndef DOXYGEN_RUNNING
  /// `initialize()` from the images as surface points of the other input mesh (index-based).
  /// While incompatible patches remain, the images inside them are repaired (see
  /// `Initialization_options::patch_repair_rounds`) and the CIT is built again from the repaired
  /// images, which `built_image()` then returns.
  Error_code initialize_from_points(const std::array<std::vector<Surface_point>, 2>& images,
                                    const Initialization_options& options) {
    const auto t_start = std::chrono::steady_clock::now();
    Error_code ec = build_from_points(images, options);
    if(ec != ERROR_INCOMPATIBLE_CONNECTIVITY || options.patch_repair_rounds <= 0)
      return ec;
    std::array<std::vector<Surface_point>, 2> repaired = images;
    long repaired_patches = 0, repaired_images = 0;
    int rounds = 0;
    for(int round = 0; round < options.patch_repair_rounds && ec == ERROR_INCOMPATIBLE_CONNECTIVITY;
        ++round)
    {
      ++rounds;
      // each round grows the patches by one more ring of compatible faces
      const internal::Patch_repair_counts k =
          internal::Patch_repair<typename Signpost::Layout>(m_core).repair(repaired, round);
      if(k.images == 0)
        continue; // nothing changed: the core still holds the failed state, grown next round
      repaired_patches += k.repaired;
      repaired_images += k.images;
      ec = build_from_points(repaired, options);
    }
    if(ec == OK) // the repaired vertices are off the images given, as merged ones may be
      for(int s = 0; s < 2; ++s)
        for(std::size_t i = 0; i < images[s].size(); ++i)
          if(!(repaired[s][i] == images[s][i]))
            m_core.moved[s][i] = 1;
    m_core.stats.repair_rounds = rounds;
    m_core.stats.repaired_patches = repaired_patches;
    m_core.stats.repaired_images = repaired_images;
    m_core.stats.seconds_total = m_core.seconds_since(t_start);
    if(ec != OK)
      m_message +=
          " after " + std::to_string(rounds) + " patch repair round" + (rounds == 1 ? "" : "s");
    return ec;
  }

private:
  // one CIT construction from the images, without patch repair
  Error_code build_from_points(const std::array<std::vector<Surface_point>, 2>& images,
                               const Initialization_options& options);

public:
#endif

#ifndef DOXYGEN_RUNNING
  /// moves the vertex images inside the current CIT instead of building a new one (the
  /// incremental trials of the optimizer): every vertex whose image changed is relocated within
  /// its star on the other side, the connectivity kept, then corresponding edges are flipped
  /// while that raises the smallest angle, or, with `Initialization_options::energy_flip_margin`
  /// (the connectivity phase), while that lowers the energy by more than the margin: there the
  /// current connectivity was chosen for its energy, max-min-angle flips would undo that
  /// choice, and the energy after a small move would not approach the current one. Returns
  /// `OK`, or
  /// `ERROR_INFEASIBLE_OPERATION` if an image leaves the star of its vertex (or a merged
  /// vertex would move): the CIT is then no longer compatible. With `held` not null, the
  /// images that cannot reach their targets stay where they are instead (a partial move; their
  /// number goes to `*held`) and only a merged vertex that would move makes it fail.
  /// \pre `is_compatible()`
  Error_code relocate_images_from_points(const std::array<std::vector<Surface_point>, 2>& images,
                                         int* held = nullptr) {
    invalidate_overlay();
    if(!m_core.valid) {
      m_message = "no compatible triangulation to move the images in";
      return ERROR_NOT_COMPATIBLE;
    }
    int relocations = 0;
    std::vector<std::pair<int, int>> held_back;
    if(!m_core.relocate_images(images, relocations, held ? &held_back : nullptr)) {
      m_core.valid = false;
      m_message = "an image cannot move inside the star of its vertex";
      return ERROR_INFEASIBLE_OPERATION;
    }
    if(m_options.energy_flip_margin >= 0)
      m_core.flip_to_lower_energy(m_options.energy_flip_margin);
    else
      m_core.flip_to_maximize_min_angle();
    m_core.normalize_orientations();
    // the images the CIT now has: those held back kept their old ones
    m_built_from = images;
    for(const auto& si : held_back)
      m_built_from[si.first][si.second] =
          m_core.tri[1 - si.first].location(corresponding_vertex(si.first, si.second));
    if(held)
      *held = int(held_back.size());
    m_message.clear();
    return OK;
  }
#endif

#ifndef DOXYGEN_RUNNING
  /// gives the current CIT energy-lowering pair flips of relative `margin` in place (what a
  /// build with `Initialization_options::energy_flip_margin` does after its max-min-angle
  /// flips), for a CIT that a build from its images need not give back; later builds use
  /// the margin too. \pre `is_compatible()`
  void flip_to_lower_energy_in_place(double margin) {
    invalidate_overlay();
    m_options.energy_flip_margin = margin;
    m_core.flip_to_lower_energy(margin);
    m_core.normalize_orientations();
  }

  /// writes the built CIT exactly (the optimizer's checkpoints); see `read_state()`
  void write_state(std::ostream& os) const { m_core.write_state(os); }
  /// restores a CIT written by `write_state()` for the same meshes, with the images and the
  /// options it was built from; false (not compatible, `message()` says why) if the data are
  /// truncated or inconsistent
  bool read_state(std::istream& is,
                  const std::array<std::vector<Surface_point>, 2>& built_from,
                  const Initialization_options& options) {
    invalidate_overlay();
    if(error_code() != OK) {
      m_message = get_error_message(error_code());
      return false;
    }
    m_options = options;
    m_built_from = built_from;
    reset_core(options);
    if(!m_core.read_state(is)) {
      m_sp = m_fresh;
      repoint();
      m_core.valid = false;
      m_message = "the saved triangulations are truncated or inconsistent";
      return false;
    }
    m_message.clear();
    return true;
  }
#endif

  /// returns the options of the last `initialize()`
  const Initialization_options& initialization_options() const { return m_options; }

  /// returns a description of the last failure (empty after a success)
  const std::string& message() const { return m_message; }

  /// returns the intrinsic triangulation of side `side` (0: over A, 1: over B)
  const Signpost& triangulation(int side) const { return m_sp[side]; }

  /// returns whether the last `initialize()` succeeded
  bool is_compatible() const { return m_core.valid; }

  /// describes a region where the two connectivities still disagree
  struct Incompatible_patch
  {
    std::vector<Index> faces_a; ///< its faces on side A (not compatible with a face of B)
    std::vector<Index> faces_b; ///< the matching region on side B
    /// its vertices, as input vertices (model 0 = A, 1 = B; input index)
    std::vector<std::pair<int, int>> vertices;
  };

  /// returns the incompatible patches left (empty after a success): regions of faces of A
  /// without a compatible partner, each grown from a compatible edge on its border, with the
  /// region of B next to the same edge
  std::vector<Incompatible_patch> incompatible_patches() const {
    std::vector<Incompatible_patch> out;
    for(const auto& pp : m_core.extract_patches(false)) {
      Incompatible_patch P;
      P.faces_a = pp.first.faces;
      P.faces_b = pp.second.faces;
      for(int v : pp.first.vertices)
        P.vertices.push_back(input_vertex_of(0, v));
      out.push_back(std::move(P));
    }
    return out;
  }

  /// returns the number of intrinsic edges of A without a partner on B
  int number_of_incompatible_edges() const { return m_core.count_incompatible_edges(); }

  /// returns the vertex of the other side corresponding to vertex `v` of `side`, or -1
  Index corresponding_vertex(int side, Index v) const {
    auto it = m_core.vertex_of[1 - side].find(m_core.id[side][v]);
    return it == m_core.vertex_of[1 - side].end() ? -1 : it->second;
  }
  /// returns the edge of the other side joining the vertices corresponding to the ends of
  /// edge `e` of `side`, or -1
  Index corresponding_edge(int side, Index e) const { return m_core.partner_edge(side, e); }
  /// returns the halfedge of the other side whose source and target correspond to those of `h`
  Index corresponding_halfedge(int side, Index h) const { return m_core.partner_halfedge(side, h); }
  /// returns the face of the other side with corresponding corners in the same order, or -1
  Index corresponding_face(int side, Index f) const {
    if(!m_core.is_face_compatible(side, f))
      return -1;
    return m_sp[1 - side].face(m_core.partner_halfedge(side, m_sp[side].halfedge_of_face(f)));
  }
  /// returns the current image of input vertex `i` of `side` on the other side's input mesh:
  /// the location of its intrinsic vertex there (its image as given to `initialize()`, unless
  /// merging or relocation moved it; an input vertex for merged pairs and anchors)
  /// \pre `is_compatible()`
  Face_location current_image(int side, Index i) const {
    CGAL_precondition(is_compatible());
    const internal::Vertex_id x = m_core.id[side][i];
    auto it = m_core.vertex_of[1 - side].find(x);
    CGAL_assertion(it != m_core.vertex_of[1 - side].end());
    return m_sp[1 - side].face_location(it->second);
  }

  /// returns the image of input vertex `i` of `side` that the current CIT was built from (by
  /// `initialize()`, or by the last accepted step of `optimize()`), after the snapping of
  /// `Initialization_options::zero_weight`, and after the patch repair of
  /// `Initialization_options::patch_repair_rounds` (these are then not the images given).
  /// Building a CIT again from these images gives the same CIT; `current_image()` can differ
  /// where merging moved a vertex.
  /// \pre `is_compatible()`
  Face_location built_image(int side, Index i) const {
    CGAL_precondition(is_compatible());
    return m_sp[1 - side].to_face_location(m_built_from[side][i]);
  }

  /// returns the kind of vertex `v` of `side`
  Vertex_kind vertex_kind(int side, Index v) const {
    if(m_core.is_merged(side, v))
      return m_core.is_anchor(side, v) ? ANCHOR : MERGED;
    return v < m_core.n[side] ? ORIGINAL : INSERTED;
  }
  /// returns the input vertex index (of A for side-independent ids below `nA`, else of B) that
  /// vertex `v` of `side` stands for: a pair (model, input index); merged vertices give A's
  std::pair<int, int> input_vertex_of(int side, Index v) const {
    const internal::Vertex_id x = m_core.id[side][v];
    if(m_core.is_merged_id(x))
      return {0, m_core.decode_merged(x).first};
    return x < m_core.n[0] ? std::make_pair(0, int(x)) : std::make_pair(1, int(x - m_core.n[0]));
  }

  /// returns the symmetric Dirichlet energy of the map (paper Eq. 1), both surfaces scaled to
  /// area 1; at least 4, and 4 exactly for an isometry
  /// (NaN unless `is_compatible()`)
  double energy() const {
    return m_core.valid ? m_core.energy() : std::numeric_limits<double>::quiet_NaN();
  }

  /// returns the smallest corner angle over both intrinsic meshes
  double minimum_angle() const { return m_core.minimum_angle(); }

  /// returns the counters and times of the last `initialize()`
  const Initialization_statistics& statistics() const { return m_core.stats; }

  /// checks, independently of the construction: both intrinsic meshes are valid signpost
  /// triangulations; the connectivities are identical (every vertex, edge and face has a
  /// partner, with the same orientation); every vertex of a side sits at its image on the
  /// other side's input mesh up to `tolerance` times the mean input edge length, unless it was
  /// merged or repaired (`number_of_moved_vertices()`); no face is degenerate. Writes the first
  /// problem to `os`.
  template <class ImageMapA, class ImageMapB>
  bool is_valid(const ImageMapA& a_to_b,
                const ImageMapB& b_to_a,
                std::ostream* os = nullptr,
                double tolerance = 1e-6) const {
    auto bad = [&](const std::string& what) {
      if(os)
        *os << "invalid CIT: " << what << '\n';
      return false;
    };
    for(int s = 0; s < 2; ++s)
      if(!m_sp[s].is_valid(os))
        return bad(std::string("intrinsic mesh of side ") + char('0' + s));
    if(m_sp[0].number_of_vertices() != m_sp[1].number_of_vertices() ||
       m_sp[0].number_of_edges() != m_sp[1].number_of_edges() ||
       m_sp[0].number_of_faces() != m_sp[1].number_of_faces())
      return bad("element counts differ");
    for(int s = 0; s < 2; ++s) {
      const Signpost& P = m_sp[s];
      const Signpost& Q = m_sp[1 - s];
      for(int v = 0; v < P.vertex_capacity(); ++v) {
        if(!P.is_vertex_alive(v))
          continue;
        const int w = corresponding_vertex(s, v);
        if(w < 0 || !Q.is_vertex_alive(w) || corresponding_vertex(1 - s, w) != v)
          return bad("vertex without a partner");
      }
      for(int f = 0; f < P.face_capacity(); ++f) {
        if(!P.is_face_alive(f))
          continue;
        // corners of f and the face of Q through the partner of its first halfedge
        const int h = P.halfedge_of_face(f);
        const int g = corresponding_halfedge(s, h);
        if(g < 0)
          return bad("edge without a partner");
        int hh = h, gg = g;
        for(int k = 0; k < 3; ++k) {
          if(corresponding_vertex(s, P.source(hh)) != Q.source(gg) ||
             corresponding_vertex(s, P.target(hh)) != Q.target(gg))
            return bad("faces are not chained alike (orientation or connectivity differs)");
          hh = P.next(hh);
          gg = Q.next(gg);
        }
        if(!(P.face_area(f) > 0))
          return bad("degenerate face");
      }
      // locations: an input vertex of P is original on P and inserted on Q at its image
      const double scale = tolerance * mean_input_edge_length(1 - s);
      for(int i = 0; i < m_core.n[s]; ++i) {
        if(m_core.is_merged(s, i))
          continue; // merged or anchor: at an input vertex of both sides
        const int w = corresponding_vertex(s, i);
        const Face_location img =
            s == 0 ? get(a_to_b, m_sp[0].input_vertex(i)) : get(b_to_a, m_sp[1].input_vertex(i));
        const Surface_point target = Q.to_surface_point(img);
        const std::array<double, 3> p = Q.position(Q.location(w)), q = Q.position(target);
        const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                   (p[2] - q[2]) * (p[2] - q[2]));
        if(d > scale && !moved_by_merging(s, i))
          return bad("vertex " + std::to_string(i) + " of side " + char('0' + s) +
                     " is not at its image (distance " + std::to_string(d) + ")");
      }
    }
    return true;
  }

  /// returns the number of input vertices of side `side` whose copy on the other side was
  /// moved off its image by merging (a nearby-pair collapse, or a vertex-to-vertex image split
  /// apart again) or by the patch repair (`Initialization_options::patch_repair_rounds`);
  /// `is_valid()` does not require these to sit at their images
  int number_of_moved_vertices(int side) const {
    return int(std::count(m_core.moved[side].begin(), m_core.moved[side].end(), 1));
  }

  /// \name The map between the two surfaces
  /// The map sends each intrinsic triangle of A linearly onto its partner on B. Its common
  /// refinement with both input meshes (the overlay, paper Sec. 5) is computed on the first
  /// call of one of these functions or of `extract_overlay_mesh()`, and kept until the CIT
  /// changes. Calls from several threads are safe.
  /// @{

  /// builds the overlay if needed and returns `OK`, `ERROR_NOT_COMPATIBLE` if no CIT was built,
  /// or `ERROR_OVERLAY_FAILED` (then `overlay_message()` says why)
  Error_code overlay_status() const { return overlay().error; }
  /// returns why the overlay failed (empty if it did not)
  const std::string& overlay_message() const { return overlay().message; }
  /// returns the time spent building the overlay, in seconds (0 if it was not built yet)
  double overlay_seconds() const {
    std::lock_guard<std::mutex> lock(m_overlay_mutex);
    return m_overlay ? m_overlay->seconds : 0.;
  }

  /// returns the image on B of a point `p` of A (a `Face_location` on A), or nothing if
  /// `overlay_status()` is not `OK` or `p` is not a location on A (see
  /// `Signpost_intrinsic_triangulation_3::is_valid_location()`). The result is exact at the overlay
  /// vertices and linear inside each overlay polygon (on a fan of triangles from its first corner),
  /// so `map_to_a()` inverts it up to rounding.
  std::optional<Face_location> map_to_b(const Face_location& p) const { return map_point(0, p); }
  /// returns the image on A of a point `p` of B; see `map_to_b()`
  std::optional<Face_location> map_to_a(const Face_location& p) const { return map_point(1, p); }

  /// writes to `out` the image of input edge `e` of side `side` on the other input mesh: the
  /// `Face_location`s of the overlay vertices along it, from the image of its source to that of
  /// its target (consecutive points lie in a common face of the other mesh). The edge is the
  /// `e`-th of `edges()` of the input mesh of `side`. Returns `overlay_status()`.
  template <class OutputIterator>
  Error_code edge_image(int side, Index e, OutputIterator out) const {
    const Overlay_cache& o = overlay();
    if(o.error != OK)
      return o.error;
    const internal::Overlay_data& d = o.data;
    CGAL_precondition(e >= 0 && e + 1 < int(d.edge_image_offsets[side].size()));
    for(int k = d.edge_image_offsets[side][e]; k < d.edge_image_offsets[side][e + 1]; ++k)
      *out++ =
          m_sp[1 - side].to_face_location(d.location[d.edge_image_vertices[side][k]][1 - side]);
    return OK;
  }
  /// @}

#ifndef DOXYGEN_RUNNING
  /// the overlay data (built if needed); check `error` first
  struct Overlay_cache
  {
    Error_code error = ERROR_NOT_COMPATIBLE;
    std::string message;
    internal::Overlay_data data;
    double seconds = 0;
  };
  const Overlay_cache& overlay() const {
    std::lock_guard<std::mutex> lock(m_overlay_mutex);
    if(!m_overlay)
      m_overlay = build_overlay(false);
    return *m_overlay;
  }
  /// the overlay's vertices and edge images (`data` has no polygons and no point location
  /// unless the whole overlay was built already), as the optimizer needs them; cheaper than
  /// `overlay()`, with the same vertices and edge images
  const Overlay_cache& overlay_edge_images() const {
    std::lock_guard<std::mutex> lock(m_overlay_mutex);
    if(m_overlay)
      return *m_overlay;
    if(!m_overlay_edge_images)
      m_overlay_edge_images = build_overlay(true);
    return *m_overlay_edge_images;
  }
  /// the image (on the other input mesh) of input vertex i of `side` the CIT was built from
  const Surface_point& built_from(int side, Index i) const { return m_built_from[side][i]; }
  /// drops the cached overlay (the next query rebuilds it; benchmarks use this)
  void invalidate_overlay() {
    std::lock_guard<std::mutex> lock(m_overlay_mutex);
    m_overlay.reset();
    m_overlay_edge_images.reset();
  }
  const internal::Cit_core<typename Signpost::Layout>& core() const { return m_core; }
  internal::Cit_core<typename Signpost::Layout>& core() { return m_core; }
#endif

private:
  void repoint() { m_core.tri.p = {{&m_sp[0].core(), &m_sp[1].core()}}; }
  // the triangulations back to the input meshes and an empty correspondence with the
  // tolerances of `options`
  void reset_core(const Initialization_options& options);

  std::shared_ptr<const Overlay_cache> build_overlay(bool edge_images_only) const;

  // maps p on side P to the other side through the overlay polygon containing it
  std::optional<Face_location> map_point(int P, const Face_location& p) const;
  double mean_input_edge_length(int side) const {
    return m_sp[side].core().input_geometry().mean_edge_length;
  }
  bool moved_by_merging(int side, int i) const { return m_core.moved[side][i] != 0; }

  std::array<Signpost, 2> m_fresh; // the input triangulations, kept for re-initialization
  std::array<Signpost, 2> m_sp;
  internal::Cit_core<typename Signpost::Layout> m_core;
  std::array<Error_code, 2> m_input_error{{ERROR_EMPTY_MESH, ERROR_EMPTY_MESH}};
  std::string m_message;
  Initialization_options m_options;
  std::array<std::vector<Surface_point>, 2> m_built_from; // the images of the last initialize()
  mutable std::mutex m_overlay_mutex;
  mutable std::shared_ptr<const Overlay_cache> m_overlay;
  mutable std::shared_ptr<const Overlay_cache> m_overlay_edge_images; // without polygons
};

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#include <CGAL/Compatible_intrinsic_triangulations/internal/compatible_intrinsic_triangulation_3_impl.h>

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_3_H
