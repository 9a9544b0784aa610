// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_BLOCKS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_BLOCKS_H

// Sparse matrices of 2x2 blocks (two variables per vertex), as the optimizer's: the in-place
// congruence by a block-diagonal matrix (the temporal transport of its Hessians), a weighted sum
// with a kept pattern (its system matrices), and the assembly of its preconditioner.
//
// Assembly of the optimizer's preconditioner P = (S L)^T M (S L) + D (paper Sec. 6.4) into a
// sparse pattern computed once. L is a connection Laplacian over the edges of the input meshes
// (2x2 blocks: -sum w I on the diagonal, w t^-1 at (i, j) and w t at (j, i) for an edge from
// i to j with weight w and frame transport t from i to j), S and M are block diagonal (a metric
// and a mass per vertex) and D is the identity on the fixed variables. The pattern of P (the
// 2-rings of the input meshes) depends only on the edges and on which vertices are fixed, both
// constant during an optimization, whereas the general sparse product recomputes it, with two
// transpositions, at every step. Here P is the sum over the vertices k of
// L_k^T G_k L_k (L_k the block row of k, G_k = m_k S_k^T S_k), added block by block at positions
// found when the pattern was built.

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <vector>

#include <CGAL/Compatible_intrinsic_triangulations/internal/parallel.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// H <- A^T H A in place for the block-diagonal A = diag(A_0, A_1, ...) of 2x2 blocks, when
/// the pattern of H is made of whole 2x2 blocks (both columns of a block column with the same
/// rows, which come in pairs 2k, 2k + 1); false (H unchanged) otherwise. The pattern does not
/// change, unlike with the general product.
inline bool congruence_by_blocks(Eigen::SparseMatrix<double>& H,
                                 const std::vector<Eigen::Matrix2d>& A) {
  const int n = int(H.cols());
  if(!H.isCompressed() || H.rows() != n || n % 2 != 0 || int(A.size()) * 2 != n)
    return false;
  const int* outer = H.outerIndexPtr();
  const int* inner = H.innerIndexPtr();
  double* v = H.valuePtr();
  for(int l = 0; 2 * l < n; ++l) {
    const int p0 = outer[2 * l], p1 = outer[2 * l + 1], size = p1 - p0;
    if(outer[2 * l + 2] - p1 != size || size % 2 != 0)
      return false;
    for(int m = 0; m < size; m += 2)
      if(inner[p0 + m] % 2 != 0 || inner[p0 + m + 1] != inner[p0 + m] + 1 ||
         inner[p1 + m] != inner[p0 + m] || inner[p1 + m + 1] != inner[p0 + m] + 1)
        return false;
  }
  for(int l = 0; 2 * l < n; ++l) {
    const int p0 = outer[2 * l], p1 = outer[2 * l + 1], size = p1 - p0;
    for(int m = 0; m < size; m += 2) {
      Eigen::Matrix2d X;
      X << v[p0 + m], v[p1 + m], v[p0 + m + 1], v[p1 + m + 1];
      X = A[inner[p0 + m] / 2].transpose() * X * A[l];
      v[p0 + m] = X(0, 0);
      v[p0 + m + 1] = X(1, 0);
      v[p1 + m] = X(0, 1);
      v[p1 + m + 1] = X(1, 1);
    }
  }
  return true;
}

/// a weighted sum of sparse matrices of one size, whose pattern (the union of theirs) is
/// computed once by `set_terms()`: `evaluate()` then only adds values, so that the pattern can
/// be analysed (a Cholesky factorization's symbolic phase) before the values are known.
class Sparse_sum
{
public:
  typedef Eigen::SparseMatrix<double> Sparse;

  /// the pattern of the sum of the compressed matrices `terms` (of one size, sorted rows in
  /// every column, as Eigen makes them)
  void set_terms(const std::vector<const Sparse*>& terms) {
    const int rows = terms.empty() ? 0 : int(terms[0]->rows());
    const int cols = terms.empty() ? 0 : int(terms[0]->cols());
    std::vector<int> outer(cols + 1, 0), inner, marker(rows, -1), extra;
    inner.reserve(terms.empty() ? 0 : std::size_t(terms[0]->nonZeros()) * 2);
    for(int c = 0; c < cols; ++c) {
      // the rows of the term with the most entries in this column (sorted), then the rows of
      // the others that it lacks (few: sorted apart and merged)
      std::size_t base = 0;
      for(std::size_t q = 1; q < terms.size(); ++q)
        if(column_size(*terms[q], c) > column_size(*terms[base], c))
          base = q;
      const Sparse& b = *terms[base];
      const int* b_first = b.innerIndexPtr() + b.outerIndexPtr()[c];
      const int* b_last = b.innerIndexPtr() + b.outerIndexPtr()[c + 1];
      for(const int* r = b_first; r != b_last; ++r)
        marker[*r] = c;
      extra.clear();
      for(std::size_t q = 0; q < terms.size(); ++q) {
        if(q == base)
          continue;
        const Sparse& t = *terms[q];
        for(int p = t.outerIndexPtr()[c]; p < t.outerIndexPtr()[c + 1]; ++p) {
          const int r = t.innerIndexPtr()[p];
          if(marker[r] != c) {
            marker[r] = c;
            extra.push_back(r);
          }
        }
      }
      std::sort(extra.begin(), extra.end());
      const std::size_t at = inner.size();
      inner.resize(at + std::size_t(b_last - b_first) + extra.size());
      std::merge(b_first, b_last, extra.begin(), extra.end(), inner.begin() + std::ptrdiff_t(at));
      outer[c + 1] = int(inner.size());
    }
    const std::vector<double> zeros(inner.size(), 0.0);
    m_sum = Eigen::Map<const Sparse>(rows, cols, int(inner.size()), outer.data(), inner.data(),
                                     zeros.data());
    m_sum.makeCompressed();
    // where each term's entries go: a walk along the sorted rows of each column of the sum
    m_position.assign(terms.size(), std::vector<int>());
    for(std::size_t q = 0; q < terms.size(); ++q) {
      const Sparse& t = *terms[q];
      std::vector<int>& pos = m_position[q];
      pos.resize(std::size_t(t.nonZeros()));
      for(int c = 0; c < cols; ++c) {
        int at = m_sum.outerIndexPtr()[c];
        for(int p = t.outerIndexPtr()[c]; p < t.outerIndexPtr()[c + 1]; ++p) {
          while(m_sum.innerIndexPtr()[at] < t.innerIndexPtr()[p])
            ++at;
          pos[p] = at;
        }
      }
    }
  }

  /// the pattern of the sum (zero values until `evaluate()`)
  const Sparse& pattern() const { return m_sum; }

  /// the sum of weights[q] times terms[q], matrices with the patterns of the terms given to
  /// `set_terms()` (for instance the same matrices with new values). A term whose number of
  /// entries differs is refused: the sum is then empty, and so is every later one until the
  /// next `set_terms()`.
  const Sparse& evaluate(const std::vector<const Sparse*>& terms,
                         const std::vector<double>& weights) {
    bool same = terms.size() == m_position.size() && weights.size() == terms.size();
    for(std::size_t q = 0; same && q < terms.size(); ++q)
      same = std::size_t(terms[q]->nonZeros()) == m_position[q].size() && terms[q]->isCompressed();
    if(!same) {
      // the positions refer to the pattern being dropped
      m_position.clear();
      m_sum.resize(0, 0);
      return m_sum;
    }
    double* v = m_sum.valuePtr();
    std::fill(v, v + m_sum.nonZeros(), 0.0);
    for(std::size_t q = 0; q < terms.size(); ++q) {
      const double* tv = terms[q]->valuePtr();
      const std::vector<int>& pos = m_position[q];
      const double w = weights[q];
      for(std::size_t p = 0; p < pos.size(); ++p)
        v[pos[p]] += w * tv[p];
    }
    return m_sum;
  }

private:
  static int column_size(const Sparse& m, int c) {
    return m.outerIndexPtr()[c + 1] - m.outerIndexPtr()[c];
  }

  std::vector<std::vector<int>> m_position;
  Sparse m_sum;
};

class Bilaplacian_assembler
{
public:
  typedef Eigen::SparseMatrix<double> Sparse;
  typedef std::array<int, 2> Edge;

  /// whether `set_layout()` was called with these arguments last
  bool has_layout(int vertices,
                  const std::vector<char>& fixed,
                  const std::vector<Edge>& edges,
                  int split) const {
    return m_ready && vertices == m_vertices && split == m_split && fixed == m_fixed &&
           edges == m_edges;
  }

  /// the pattern of the matrices `assemble()` gives (empty before `set_layout()`)
  const Sparse& pattern() const { return m_pattern; }

  /// the pattern for `vertices` vertices (two variables each), the fixed ones (no edge may
  /// join a fixed vertex) and the edges of L. No edge may join a vertex below `split` to one
  /// at or above it for the two ranges to be assembled on two threads (else they are not).
  void set_layout(int vertices,
                  const std::vector<char>& fixed,
                  const std::vector<Edge>& edges,
                  int split) {
    m_vertices = vertices;
    m_fixed = fixed;
    m_edges = edges;
    m_split = std::clamp(split, 0, vertices);
    m_split_independent = std::none_of(edges.begin(), edges.end(), [this](const Edge& e) {
      return (e[0] < m_split) != (e[1] < m_split);
    });
    // rings: the vertex itself, then its neighbours through the edges in their order
    std::vector<int> degree(vertices, 1);
    for(const Edge& e : edges) {
      ++degree[e[0]];
      ++degree[e[1]];
    }
    m_ring_offsets.assign(vertices + 1, 0);
    for(int k = 0; k < vertices; ++k)
      m_ring_offsets[k + 1] = m_ring_offsets[k] + degree[k];
    m_ring.assign(m_ring_offsets[vertices], Ring_entry());
    std::vector<int> fill(m_ring_offsets.begin(), m_ring_offsets.end() - 1);
    for(int k = 0; k < vertices; ++k)
      m_ring[fill[k]++] = Ring_entry{k, -1, false};
    for(int e = 0; e < int(edges.size()); ++e) {
      const int i = edges[e][0], j = edges[e][1];
      m_ring[fill[i]++] = Ring_entry{j, e, true};
      m_ring[fill[j]++] = Ring_entry{i, e, false};
    }
    // column blocks: the row blocks of every pair of a ring; a fixed vertex has its diagonal
    std::vector<std::vector<int>> rows(vertices);
    for(int k = 0; k < vertices; ++k) {
      if(m_fixed[k]) {
        rows[k].push_back(k);
        continue;
      }
      for(int b = m_ring_offsets[k]; b < m_ring_offsets[k + 1]; ++b)
        for(int a = m_ring_offsets[k]; a < m_ring_offsets[k + 1]; ++a)
          rows[m_ring[b].vertex].push_back(m_ring[a].vertex);
    }
    const int n = 2 * vertices;
    std::vector<int> outer(n + 1, 0);
    for(int c = 0; c < vertices; ++c) {
      std::sort(rows[c].begin(), rows[c].end());
      rows[c].erase(std::unique(rows[c].begin(), rows[c].end()), rows[c].end());
      const int per_column = m_fixed[c] ? 1 : 2 * int(rows[c].size());
      outer[2 * c + 1] = outer[2 * c] + per_column;
      outer[2 * c + 2] = outer[2 * c + 1] + per_column;
    }
    std::vector<int> inner(outer[n]);
    for(int c = 0; c < vertices; ++c)
      for(int half = 0; half < 2; ++half) {
        int p = outer[2 * c + half];
        if(m_fixed[c]) {
          inner[p] = 2 * c + half;
          continue;
        }
        for(int r : rows[c]) {
          inner[p++] = 2 * r;
          inner[p++] = 2 * r + 1;
        }
      }
    const std::vector<double> zeros(outer[n], 0.0);
    m_pattern = Eigen::Map<const Sparse>(n, n, outer[n], outer.data(), inner.data(), zeros.data());
    m_pattern.makeCompressed();
    // per ring pair (a, b): where block (a, b) starts in the columns of b
    m_pair_offsets.assign(vertices + 1, 0);
    for(int k = 0; k < vertices; ++k) {
      const int r = m_fixed[k] ? 0 : degree[k];
      m_pair_offsets[k + 1] = m_pair_offsets[k] + r * r;
    }
    m_pair_position.assign(m_pair_offsets[vertices], {{0, 0}});
    for(int k = 0; k < vertices; ++k) {
      if(m_fixed[k])
        continue;
      int q = m_pair_offsets[k];
      for(int b = m_ring_offsets[k]; b < m_ring_offsets[k + 1]; ++b) {
        const int c = m_ring[b].vertex;
        for(int a = m_ring_offsets[k]; a < m_ring_offsets[k + 1]; ++a, ++q) {
          const int r = m_ring[a].vertex;
          const int in_block =
              int(std::lower_bound(rows[c].begin(), rows[c].end(), r) - rows[c].begin());
          m_pair_position[q] = {{outer[2 * c] + 2 * in_block, outer[2 * c + 1] + 2 * in_block}};
        }
      }
    }
    m_ready = true;
  }

  /// P for edge weights `w`, transports `t` (from the first vertex's frame to the second's)
  /// and their inverses `t_inverse`, per edge, and the G_k = m_k S_k^T S_k per vertex; the
  /// two vertex ranges on two threads when `parallel`
  void assemble(const std::vector<double>& w,
                const std::vector<Eigen::Matrix2d>& t,
                const std::vector<Eigen::Matrix2d>& t_inverse,
                const std::vector<Eigen::Matrix2d>& G,
                bool parallel,
                Sparse& P) const {
    P = m_pattern;
    double* values = P.valuePtr();
    const int* outer = P.outerIndexPtr();
    auto range = [&](int k0, int k1) {
      std::vector<Eigen::Matrix2d> B, C;
      for(int k = k0; k < k1; ++k) {
        if(m_fixed[k]) {
          values[outer[2 * k]] = 1;
          values[outer[2 * k + 1]] = 1;
          continue;
        }
        const int begin = m_ring_offsets[k], size = m_ring_offsets[k + 1] - begin;
        // the blocks of row k of L, and G_k times them
        B.resize(size);
        C.resize(size);
        double diagonal = 0;
        for(int a = 1; a < size; ++a) {
          const Ring_entry& r = m_ring[begin + a];
          diagonal += w[r.edge];
          B[a] = w[r.edge] * (r.first ? t_inverse[r.edge] : t[r.edge]);
        }
        B[0] = -diagonal * Eigen::Matrix2d::Identity();
        for(int a = 0; a < size; ++a)
          C[a] = G[k] * B[a];
        const std::array<int, 2>* position = m_pair_position.data() + m_pair_offsets[k];
        for(int b = 0; b < size; ++b)
          for(int a = 0; a < size; ++a, ++position) {
            const Eigen::Matrix2d X = B[a].transpose() * C[b];
            double* c0 = values + (*position)[0];
            double* c1 = values + (*position)[1];
            c0[0] += X(0, 0);
            c0[1] += X(1, 0);
            c1[0] += X(0, 1);
            c1[1] += X(1, 1);
          }
      }
    };
    run_beside(
        parallel && m_split_independent, [&] { range(0, m_split); },
        [&] { range(m_split, m_vertices); });
  }

private:
  struct Ring_entry
  {
    int vertex = 0;
    int edge = -1;      // -1 for the vertex itself
    bool first = false; // whether the ring's owner is the edge's first vertex
  };

  bool m_ready = false, m_split_independent = false;
  int m_vertices = 0, m_split = 0;
  std::vector<char> m_fixed;
  std::vector<Edge> m_edges;
  std::vector<int> m_ring_offsets;
  std::vector<Ring_entry> m_ring;
  std::vector<int> m_pair_offsets;
  std::vector<std::array<int, 2>> m_pair_position;
  Sparse m_pattern;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_BLOCKS_H
