// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared pieces of the libFuzzer targets and of the seed generator: the input file the readers
// are pointed at, the fixed meshes the inputs refer to, and an invariant check that aborts (so
// that libFuzzer reports the input) when a reader breaks its documented contract.

#ifndef CIT_FUZZ_COMMON_H
#define CIT_FUZZ_COMMON_H

#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace cit_fuzz {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using H = Mesh::Halfedge_index;
using F = Mesh::Face_index;

// A broken invariant is a finding like a crash: print why and abort, which libFuzzer turns into
// a saved crash input. Not an assert(), so that it also works when NDEBUG is defined.
#define CIT_FUZZ_CHECK(condition)                                                                  \
  do {                                                                                             \
    if(!(condition)) {                                                                             \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #condition);  \
      std::abort();                                                                                \
    }                                                                                              \
  } while(false)

// The readers take a file name, so every input is written to one file per process and the
// reader is pointed at it. The file is a memfd (an anonymous in-memory file) named through
// /proc/self/fd: nothing is left on disk, even when the process dies on a finding, and writes
// cost no disk I/O. Where memfd_create() or /proc is not available, a file in $TMPDIR (or /tmp)
// named after the target and the process id is used instead and removed at exit.
class Input_file
{
public:
  // The file of this process; `tag` names the fallback file.
  static Input_file& instance(const char* tag) {
    static Input_file file(tag);
    return file;
  }

  const std::string& path() const { return path_; }

  // Replaces the contents of the file with `size` bytes at `data`.
  void write(const std::uint8_t* data, std::size_t size) {
    if(fd_ >= 0) {
      CIT_FUZZ_CHECK(::ftruncate(fd_, 0) == 0);
      std::size_t done = 0;
      while(done < size) {
        const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
        CIT_FUZZ_CHECK(n > 0);
        done += static_cast<std::size_t>(n);
      }
      return;
    }
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    CIT_FUZZ_CHECK(f != nullptr);
    CIT_FUZZ_CHECK(size == 0 || std::fwrite(data, 1, size, f) == size);
    CIT_FUZZ_CHECK(std::fclose(f) == 0);
  }

private:
  explicit Input_file(const char* tag) {
#ifdef MFD_CLOEXEC
    fd_ = ::memfd_create(tag, MFD_CLOEXEC);
    if(fd_ >= 0) {
      path_ = "/proc/self/fd/" + std::to_string(fd_);
      if(::access(path_.c_str(), R_OK | W_OK) == 0)
        return;
      ::close(fd_);
      fd_ = -1;
    }
#endif
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/cit_fuzz_" + tag + "_" +
            std::to_string(::getpid());
    fallback_path() = path_;
    std::atexit([] { std::remove(fallback_path().c_str()); });
  }

  static std::string& fallback_path() {
    static std::string p;
    return p;
  }

  int fd_ = -1;
  std::string path_;
};

// Octahedron: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z (the fixture of test_vertex_images.cpp); 0-1,
// 2-3 and 4-5 are not edges. The source mesh of the vertex image target.
inline Mesh octahedron() {
  Mesh m;
  const V v[6] = {m.add_vertex(K::Point_3(1, 0, 0)), m.add_vertex(K::Point_3(-1, 0, 0)),
                  m.add_vertex(K::Point_3(0, 1, 0)), m.add_vertex(K::Point_3(0, -1, 0)),
                  m.add_vertex(K::Point_3(0, 0, 1)), m.add_vertex(K::Point_3(0, 0, -1))};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(const auto& f : faces)
    CIT_FUZZ_CHECK(m.add_face(v[f[0]], v[f[1]], v[f[2]]) != Mesh::null_face());
  return m;
}

// The target mesh of the vertex image target, built to reach every branch of the reader's
// second pass: the octahedron above with
// - a removed vertex created first, so that positions in vertices(m) differ from raw indices;
// - the face 2 0 5 removed, so that the edges 0-2, 0-5 and 2-5 are border edges;
// - the faces 3 1 5 and 0 3 5 merged into the quad 0 3 1 5 (the reader requires triangles and
//   must say so rather than misread a quad);
// - an isolated vertex 6 at (2, 2, 2), without any incident face.
// Positions 0..5 in vertices(m) are the octahedron's vertices, 6 the isolated one.
inline Mesh vertex_image_target() {
  Mesh m;
  const V dead = m.add_vertex(K::Point_3(9, 9, 9));
  const Mesh octa = octahedron();
  V v[6];
  for(int i = 0; i < 6; ++i)
    v[i] = m.add_vertex(octa.point(V(i)));
  const int triangles[5][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {1, 2, 5}};
  for(const auto& f : triangles)
    CIT_FUZZ_CHECK(m.add_face(v[f[0]], v[f[1]], v[f[2]]) != Mesh::null_face());
  CIT_FUZZ_CHECK(m.add_face(v[0], v[3], v[1], v[5]) != Mesh::null_face());
  // added before `dead` is removed, which would make add_vertex() reuse its slot (position 0)
  const V isolated = m.add_vertex(K::Point_3(2, 2, 2));
  m.remove_vertex(dead);
  // CGAL's validity check refuses isolated vertices: check a copy without it
  Mesh copy = m;
  copy.remove_vertex(isolated);
  CIT_FUZZ_CHECK(CGAL::is_valid_polygon_mesh(copy));
  CIT_FUZZ_CHECK(m.number_of_vertices() == 7);
  return m;
}

// The mesh of the landmark target: the icosphere with one subdivision (42 vertices) of
// generators.h, the mesh test_orbifold.cpp reads landmark files on.
inline Mesh landmark_mesh() {
  Mesh m;
  CGAL::Compatible_intrinsic_triangulations::make_icosphere(m, 1);
  return m;
}

} // namespace cit_fuzz

#endif // CIT_FUZZ_COMMON_H
