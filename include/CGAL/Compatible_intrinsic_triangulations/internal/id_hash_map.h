// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ID_HASH_MAP_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ID_HASH_MAP_H

// Vertex ids of a CIT and the open-addressing hash maps from ids and id pairs to the indices of
// vertices and edges, with which Cit_core keeps the correspondence of both sides (cit_core.h).

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

typedef std::int64_t Vertex_id;

// MurmurHash3's 64-bit finalizer: ids are small consecutive integers, which a weak combination
// clusters into long probe runs and bucket chains
inline std::uint64_t mix_id_bits(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

struct Id_pair_hash
{
  std::size_t operator()(const std::pair<Vertex_id, Vertex_id>& p) const {
    return std::size_t(
        mix_id_bits(std::uint64_t(p.first) * 0x9E3779B97F4A7C15ull + std::uint64_t(p.second)));
  }
};

struct Id_hash
{
  std::size_t operator()(Vertex_id x) const { return std::size_t(mix_id_bits(std::uint64_t(x))); }
};

// A hash map from vertex ids or ordered vertex-id pairs (ids >= 0) to indices, with open
// addressing: linear probing, backward-shift deletion (no tombstones), a power-of-two capacity
// and a load of at most 1/2. The id and edge maps are queried and updated at every flip of a CIT
// build, where the node allocations and pointer chasing of std::unordered_map took an eighth of
// the build time. It has the part of the std::unordered_map interface the maps use (find, end,
// operator[], erase, size, clear, reserve): find returns a pointer to the entry and end() is
// null; entries move on insertion and erasure. There is no iteration.
template <class Key, class Hash>
class Id_hash_map
{
public:
  typedef Key key_type;
  typedef std::pair<Key, int> value_type;
  typedef value_type* iterator;
  typedef const value_type* const_iterator;

  std::size_t size() const { return m_count; }
  std::size_t count(const key_type& k) const { return find(k) == nullptr ? 0 : 1; }
  void clear() {
    for(value_type& x : m_slots)
      x.first = empty_key();
    m_count = 0;
  }
  /// makes room for `n` entries without growing
  void reserve(std::size_t n) {
    if(2 * n > m_slots.size())
      grow(2 * n);
  }
  iterator end() { return nullptr; }
  const_iterator end() const { return nullptr; }
  iterator find(const key_type& k) { return m_count == 0 ? nullptr : lookup(k); }
  const_iterator find(const key_type& k) const {
    return m_count == 0 ? nullptr : const_cast<Id_hash_map*>(this)->lookup(k);
  }
  int& at(const key_type& k) {
    iterator it = find(k);
    CGAL_assertion(it != nullptr);
    return it->second;
  }
  int& operator[](const key_type& k) {
    CGAL_precondition(!(k == empty_key()));
    if(2 * (m_count + 1) > m_slots.size())
      grow(2 * (m_count + 1));
    std::size_t i = home(k);
    while(!(m_slots[i].first == empty_key())) {
      if(m_slots[i].first == k)
        return m_slots[i].second;
      i = (i + 1) & m_mask;
    }
    m_slots[i] = value_type(k, 0);
    ++m_count;
    return m_slots[i].second;
  }
  void erase(iterator it) {
    std::size_t i = std::size_t(it - m_slots.data());
    for(std::size_t j = (i + 1) & m_mask; !(m_slots[j].first == empty_key()); j = (j + 1) & m_mask)
    {
      // the entry at j may fill the hole at i unless its home is in the cyclic range (i, j]
      const std::size_t h = home(m_slots[j].first);
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if(!stays) {
        m_slots[i] = m_slots[j];
        i = j;
      }
    }
    m_slots[i].first = empty_key();
    --m_count;
  }
  /// erases the entry of `k` if there is one; returns the number erased
  std::size_t erase(const key_type& k) {
    iterator it = find(k);
    if(it == nullptr)
      return 0;
    erase(it);
    return 1;
  }

private:
  static Key empty_key() { return empty_key(static_cast<Key*>(nullptr)); }
  static Vertex_id empty_key(Vertex_id*) { return -1; }
  static std::pair<Vertex_id, Vertex_id> empty_key(std::pair<Vertex_id, Vertex_id>*) {
    return {-1, -1};
  }
  std::size_t home(const key_type& k) const { return Hash()(k) & m_mask; }
  iterator lookup(const key_type& k) {
    for(std::size_t i = home(k);; i = (i + 1) & m_mask) {
      if(m_slots[i].first == k)
        return &m_slots[i];
      if(m_slots[i].first == empty_key())
        return nullptr;
    }
  }
  // at least `slots` slots (and at least twice as many as now)
  void grow(std::size_t slots) {
    std::size_t size = std::max<std::size_t>(64, 2 * m_slots.size());
    while(size < slots)
      size *= 2;
    std::vector<value_type> old(size, value_type(empty_key(), 0));
    old.swap(m_slots);
    m_mask = m_slots.size() - 1;
    m_count = 0;
    for(const value_type& x : old)
      if(!(x.first == empty_key()))
        (*this)[x.first] = x.second;
  }
  std::vector<value_type> m_slots;
  std::size_t m_count = 0, m_mask = 0;
};

typedef Id_hash_map<std::pair<Vertex_id, Vertex_id>, Id_pair_hash> Id_pair_map;
typedef Id_hash_map<Vertex_id, Id_hash> Id_map;

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ID_HASH_MAP_H
