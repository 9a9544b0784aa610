// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map options: the text of --help, the reference of the options, output files and exit
// codes (one string, kept apart from the parser in options.cpp).

#include "options.h"

namespace cit_map {

namespace {

const char* const help_text = R"(usage:
  cit_map --mesh-a A --mesh-b B --map-ab AtoB.txt --map-ba BtoA.txt [options]
  cit_map --mesh-a A --mesh-b B --landmarks-a FILE --landmarks-b FILE [--cones i,j,k[,l]]
          [options]
  cit_map --data-dir DIR [options]
  cit_map --demo [genus0|genus1|genus2|...|genus20] [--demo-faces N] [options]
  cit_map --help

examples:
  cit_map --demo genus1 --demo-faces 1000 --steps 20 --out out
  cit_map --data-dir vase --steps 0 --out out      (build and check the CIT only)

Builds a compatible intrinsic triangulation (CIT, Takayama 2022, Sec. 4) of two closed triangle
meshes A and B of equal genus from the images of their vertices on each other, checks it with
is_valid(), optimizes the map (lowers its symmetric Dirichlet energy by moving the vertex
images, Sec. 6; see --steps), writes the optimized vertex images, the overlay of the final CIT
(the common refinement of A and B, Sec. 5) as a pair of OBJ files, the images of the input edges
of each mesh on the other and a JSON report.

inputs (exactly one of the three forms):
  --mesh-a FILE       mesh A (OFF, OBJ or PLY, read with CGAL::IO::read_polygon_mesh; an OBJ
                      file with texture coordinates (vt) is read with them, per corner)
  --mesh-b FILE       mesh B (same formats)
  --map-ab FILE       images of A's vertices on B: lines 'src dst w' (0-based vertex indices of
                      A and B, barycentric weight w); 1 line per vertex point, 2 per edge point,
                      3 per face point; as in the reference, a face point with a weight below
                      0.005 is snapped onto the opposite edge when read (not the images computed
                      from --landmarks-a/-b: they are used exactly as computed)
  --map-ba FILE       images of B's vertices on A, same format
  --snap-threshold T  the snapping threshold of the image files (--map-ab/--map-ba, --data-dir,
                      --demo) instead of 0.005 (from 0 to 0.5; 0: the images are used exactly as
                      written, for example the optimized images of an earlier run)
  --landmarks-a FILE  instead of --map-ab/--map-ba (closed genus-0 meshes only): landmarks of A,
                      one 0-based vertex index per line, or SHREC .vts lines 'index x y z' (the
                      coordinates must match the vertex); the detected layout is printed. The
                      initial vertex images come from orbifold Tutte embeddings of both meshes
                      (4 cones, parallelogram orbifold, mean-value weights) and are written to
                      OUT/AtoB_initial.txt and OUT/BtoA_initial.txt before the CIT is built. If
                      no CIT builds from them, they are computed again with the conductivity
                      updates stopped as soon as no embedding triangle is collapsed (a map
                      more uneven, but one the CIT construction may handle)
  --landmarks-b FILE  landmarks of B, same format; line i corresponds to line i of --landmarks-a
  --cones i,j,k,l     positions (0-based lines) in the landmark files of the 4 landmarks used as
                      cones, in seam order; default: all landmarks if there are 4, else chosen
                      automatically (well-spread tips, lowest error on the other landmarks;
                      if no CIT builds from their images, the next subsets are tried)
  --initial-map KIND  with --landmarks-a/-b: tutte (default; the embeddings above) or
                      low-distortion (both embeddings then minimize a conformal distortion with
                      every landmark pulled onto its partner, from area-preserving to nearly
                      conformal; the CIT is built from each stage until one builds without
                      the patch repair, and the stage of lowest CIT energy is kept: all
                      landmarks become anchors; slower, and the initial map is far more even;
                      if no stage of a cone subset builds, its stages are computed again
                      with the landmarks of the incompatible patches unmatched, up to 3
                      times, before the next subset; if no subset builds, the search runs
                      again with the cones matched only (the other landmarks are then not
                      anchors), and if that fails too, the tutte images are used)
  --data-dir DIR      the reference's layout: DIR/A-orig-refined.obj and DIR/B-orig-refined.obj
                      if DIR/A-orig-refined.obj exists, else DIR/A-orig.obj and DIR/B-orig.obj;
                      plus DIR/AtoB.txt and DIR/BtoA.txt
  --demo [KIND]       a built-in generated pair with vertex images: genus0 (ellipsoid / bumpy
                      ellipsoid) or genus1 (two different tori), with analytic images
                      (demo_pairs.h); genus2 to genus20: a plate with G holes smoothed by Loop
                      subdivision, remeshed twice, the second deformed, closest-point images
                      and 4 anchors (demo_pair_of_genus.h). Without KIND genus0 and genus1 run
                      one after the other, in OUT/genus0 and OUT/genus1.
  --demo-faces N      approximate number of faces of each demo mesh (default 2000, at least 20;
                      from genus 2 at least 144 G + 112)

options:
  --out DIR           output directory (default cit_out), created if needed. Refused if DIR is an
                      input file or if a file written into DIR would overwrite an input file.
  --fix-anchors       keep vertex-to-vertex image pairs merged (anchors) instead of splitting them
                      (always on with --landmarks-a/-b: the cones become anchors)
  --steps N           optimize the map after the CIT is built (paper Sec. 6) for at most N
                      accepted steps; default: until converged; 0: build the CIT only. A
                      progress line per step goes to stderr (unless --quiet). Ctrl-C
                      (SIGINT), SIGTERM (timeout, kill, Slurm) and SIGHUP stop after the
                      current step and still write every output, with the optimization
                      status "cancelled" (a second signal terminates at once)
  --incremental-trials on|off  when a line-search trial's CIT cannot be built from its images,
                      move the images inside the current CIT instead (on, the default), or
                      count the step infeasible as the reference does (off)
  --other-metric-flips on|off  where FlipToCompatible leaves incompatible edges, flip them on
                      each surface toward the Delaunay triangulation of the same vertices in
                      the other surface's metric before the paper's repair stages (on, the
                      default: it resolves anisotropic maps, which stretch a region along one
                      direction and compress it across), or build as the paper does (off)
  --laplacian-weight W  initial weight of the Laplacian preconditioner (default 1 on the
                      surfaces scaled to area 1; the reference implementation uses 1e9, which
                      makes the first hundred steps nearly pure Laplacian smoothing)
  --energy-flips WHEN  when the CIT's connectivity gets energy-lowering flips after the paper's
                      max-min-angle flips (corresponding edges flipped while that lowers the
                      energy of their two faces; see the manual): after-convergence (default:
                      the optimizer converges with the paper's connectivity, then goes on with
                      them), always (the initial CIT too; rebuilds the final CIT of a run whose
                      report has optimization.energy_flips_from_step from its optimized
                      images, with --steps 0) or never (the paper's connectivity throughout)
  --threads N         threads of the CIT build and the optimizer (the two models are
                      processed at once where they can, the line-search builds run in
                      parallel; results do not depend on N). Default: the hardware threads
  --checkpoint FILE   save the whole optimizer state to FILE every K accepted steps and at the
                      end (temporary file + rename: FILE is never left half written)
  --checkpoint-every K  steps between checkpoints (default 1)
  --resume FILE       continue the optimization saved in FILE by a run on the same inputs: the
                      CIT is rebuilt from the saved images and the continued run takes the
                      steps the uninterrupted run would have taken (--steps counts both runs).
                      FILE may also be the --checkpoint file of the continued run
  --uv-atlas-a KIND   generate texture coordinates on A (replacing those of its file, if any):
                      cylindrical, spherical (around a principal axis) or per-face (every face
                      its own chart, every edge a seam); see uv_atlas.h
  --uv-atlas-b KIND   the same for B
  --texture-a IMG     the texture image of A: write DIR/overlay_AonB.mtl with map_Kd IMG
                      (relative to DIR when possible), so that a viewer shows A's texture on B.
                      IMG = checker: DIR/checker.png, a 16 x 16 checkerboard (needs stb). A must
                      have texture coordinates
  --texture-b IMG     the same for B's texture on A (DIR/overlay_BonA.mtl)
  --render            write pictures of the map (DIR/map_*.png, DIR/distortion_*.png; needs
                      stb; see the output files below)
  --quiet             print nothing on stdout (errors still go to stderr)
  --verbose           also print the inputs, the vertex-image statistics and the per-stage
                      counters and times of the CIT construction
  --help, -h          print this help and exit

output files (in DIR):
  report.json         always written once DIR is accepted, also on failure:
                        status             "ok" | "cit_failed" | "overlay_failed" | "input_error"
                        message            empty on success, else what went wrong
                        input.a, input.b   file, vertices, edges, faces, genus = (2 - V + E - F) / 2,
                                           texture_coordinates ("file", the atlas kind or null)
                        input.map_ab/ba    file and vertex/edge/face/snapped image counts
                        input.demo         description of the generated pair (--demo only)
                        options            fix_anchors, energy_flips, steps (-1: until
                                           converged),
                                           uv_atlas_a/b, texture_a/b, render
                        initialization     landmark input only: orbifold type, weights, cones
                                           (positions and vertices), chosen automatically,
                                           flipped and collapsed embedding triangles, unlocated
                                           points, seconds (null otherwise)
                        landmark_error     landmark input only: mean and max distance between
                                           each non-cone landmark's image and its partner,
                                           relative to the bounding-box diagonal (both
                                           directions)
                        cit                vertices, edges, faces (per side, equal on success),
                                           incompatible_edges, incompatible_patches (faces_a,
                                           faces_b, vertices: mesh, vertex; on failure),
                                           merged_vertices, anchors,
                                           moved_vertices, min_angle_deg, valid,
                                           validation_message, error (code, message)
                        energy.initial     symmetric Dirichlet energy (>= 4, both surfaces scaled to
                                           area 1); null if no CIT was built
                        energy.final       the energy of the final (optimized) CIT, whose overlay
                                           is written; equal to energy.initial with --steps 0
                        optimization       steps (accepted), converged, status ("converged" |
                                           "max_steps" | "cancelled" | "not_compatible"),
                                           stalled (converged because neither mode found any
                                           step, rather than by the energy threshold),
                                           mode_switches, cit_builds (line-search trials),
                                           cit_builds_failed (trials without a CIT),
                                           history_resets, transport_failures (frame transports
                                           that fell back to the identity),
                                           energy_flips_from_step (the step after which the
                                           CIT has energy flips, null if it had none then) and
                                           energy_before_energy_flips (the energy there),
                                           step_seconds_median; null with --steps 0 or if no CIT
                                           was built
                        overlay            status ("ok" | "failed"), message, build_s (seconds
                                           to build the overlay), polygons, vertices, area_a,
                                           area_b (sums of the polygon areas at the positions on
                                           A and on B: the areas of A and B); null if no valid
                                           CIT was built
                        timing_s           generate (--demo), read, build, validate, optimize
                                           (null with --steps 0), overlay (building it and
                                           writing its files), render (--render), total,
                                           render_pictures (seconds per picture)
                        stages             every counter and time of Initialization_statistics
  energy.csv          unless --steps 0: 'step,energy,step_size,mode,seconds', row 0 the initial
                      state, then one row per accepted step (mode second or first, seconds since
                      the start of the optimization); flushed after every row
  AtoB_optimized.txt, BtoA_optimized.txt
                      unless --steps 0: the vertex images of the optimized map (the current
                      images of the final CIT), in the --map-ab/--map-ba format, full precision
  overlay_BonA.obj    the overlay polygons at their positions on A (A's input coordinates), with
                      per-corner texture coordinates (vt) of B carried over through the map when
                      B has them (seams of B's atlas stay seams); mtllib/usemtl with --texture-b
  overlay_AonB.obj    the same polygons at their positions on B, with A's texture coordinates.
                      Both files have the same vertex list and the same polygon list, in the same
                      order (one polygon per overlay face, counterclockwise), full precision
  overlay_BonA.mtl    with --texture-b (overlay_AonB.mtl with --texture-a): the material with
                      the texture image; checker.png with the texture 'checker'
  edges_AonB.ply      the images of A's input edges on B: ASCII PLY, element vertex (double x, y,
                      z; polylines share the vertices of equal positions), element edge (int vertex1,
                      vertex2), each edge image a polyline of consecutive edges
  edges_BonA.ply      the images of B's input edges on A
  distortion_on_A.ply, distortion_on_B.ply
                      the overlay polygons on A and on B coloured by the map's distortion (the
                      symmetric Dirichlet density per polygon, 4 for an isometry, on the
                      logarithmic colour scale of distortion_*.png): ASCII PLY, every polygon
                      with its own vertices; vertex and face colours (red, green, blue) and the
                      face scalar 'distortion' (and 'quality', the same). MeshLab shows the
                      colours and reads 'quality' as the face quality; Blender (File > Import
                      > PLY) imports the vertex colours as a colour attribute (viewport
                      shading: Attribute); ParaView shows the 'RGB' array (Map Scalars off)
  energy.png          unless --steps 0 (needs stb): the energy per step on a logarithmic scale
                      above 4, the step size below it, second- and first-order steps in two
                      colours and the mode switches as dashed lines
  map_A.png, map_AonB.png, map_B.png, map_BonA.png
                      with --render: A with its pattern and B with A's pattern carried by the
                      map (map_AonB), and the same from B. The pattern is the side's texture
                      when it has texture coordinates (--uv-atlas, the OBJ's own, with
                      --texture-a/-b as the image, else a checkerboard), otherwise a solid
                      checkerboard in its own 3D coordinates (no atlas, so no seam), coloured
                      by a rainbow along its longest principal axis. The landmarks (or the
                      anchors) are dots of the same colour on both surfaces
  distortion_A.png, distortion_B.png
                      with --render: the distortion of the map per overlay polygon on A and
                      on B, with its colour bar (from 4 to the density exceeded on 2 % of
                      the area) and the energy
                      Every picture is 1200 x 600: two opposite views of A along its
                      principal axis of least variance (the middle axis up), and of B from the
                      same sides, turned by the rotation that best aligns B with A through
                      the map
  A.off, B.off, AtoB.txt, BtoA.txt
                      --demo only: the generated meshes and vertex images, so that
                        cit_map --mesh-a DIR/A.off --mesh-b DIR/B.off \
                                --map-ab DIR/AtoB.txt --map-ba DIR/BtoA.txt
                      reruns the same computation (the demo itself reads these files back)
  With --demo and no KIND, DIR/genus0/ and DIR/genus1/ hold the files above, and DIR/report.json
  holds the overall status and both reports under "runs".

stdout: one summary line per CIT (unless --quiet); with --verbose, the details above.
stderr: errors, naming the file and the line or the element at fault; unless --quiet, with
  landmarks one line per CIT build of the initial map's search ('initial map: CIT build K (cone
  subset C, Tutte images|a low-distortion stage): built, energy E|not built, N incompatible
  edges  elapsed T s'), and one progress line per optimizer step ('step K  energy E  step size
  S  mode second|first  elapsed T s  ~R s left', the estimate only with --steps N), updated in
  place on a terminal.

exit status:
  0   a valid CIT was built
  1   the inputs were read but no valid CIT could be built, or its overlay failed (report.json
      says why: status "cit_failed" or "overlay_failed")
  2   bad command line, bad input (unreadable or invalid mesh, malformed or inconsistent vertex
      images, genus mismatch), or an output directory that cannot be used
)";

} // namespace

void print_help(std::ostream& os) { os << help_text; }

} // namespace cit_map
