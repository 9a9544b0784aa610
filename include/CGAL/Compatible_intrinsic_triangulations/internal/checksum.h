// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CHECKSUM_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CHECKSUM_H

// A 64-bit checksum for the optimizer's checkpoints and the fingerprints of their inputs. It
// detects damage (changed, lost or added bytes), not tampering: it is not cryptographic.
//
// The data is consumed in 8-byte words. Each word w updates the state h by
//   h ^= w;  h *= odd constant;  h ^= h >> 32
// Each of the three operations is a bijection of h for a fixed w, and of w for a fixed h, so
// that changing any one word of the input always changes the result; the shift feeds the high
// bits back into the low ones, so that changes in several words cancel only by chance (about
// 2^-64). The length is mixed in at the end, so that inputs differing by trailing zero bytes
// differ too.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

class Checksum
{
public:
  /// adds `size` bytes
  void add_bytes(const void* data, std::size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    m_length += size;
    // complete a partial word first
    while(size > 0 && m_pending_size > 0) {
      m_pending |= std::uint64_t(*p++) << (8 * m_pending_size);
      --size;
      if(++m_pending_size == 8)
        flush_pending();
    }
    for(; size >= 8; size -= 8, p += 8) {
      std::uint64_t w = 0;
      for(int k = 0; k < 8; ++k) // little-endian whatever the machine
        w |= std::uint64_t(p[k]) << (8 * k);
      mix(w);
    }
    for(; size > 0; --size)
      m_pending |= std::uint64_t(*p++) << (8 * m_pending_size++);
  }
  void add(const std::string& s) {
    add(std::uint64_t(s.size()));
    add_bytes(s.data(), s.size());
  }
  void add(std::uint64_t x) { add_bytes_of(x); }
  void add(std::int64_t x) { add(std::uint64_t(x)); }
  void add(int x) { add(std::uint64_t(std::int64_t(x))); }
  void add(bool x) { add(std::uint64_t(x ? 1 : 0)); }
  /// the bit pattern of `x` (so that -0 and 0 differ, as they may lead elsewhere)
  void add(double x) {
    std::uint64_t bits = 0;
    static_assert(sizeof(bits) == sizeof(x), "64-bit doubles");
    std::memcpy(&bits, &x, sizeof(x));
    add(bits);
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(std::uint64_t(v.size()));
    for(const T& x : v)
      add(x);
  }

  /// the checksum of everything added so far (the object can go on adding)
  std::uint64_t value() const {
    Checksum c = *this;
    if(c.m_pending_size > 0)
      c.flush_pending();
    c.mix(m_length);
    c.mix(0x5bd1e9955bd1e995ULL);
    return c.m_state;
  }

  /// `value()` as 16 lowercase hexadecimal digits
  std::string hex() const { return to_hex(value()); }

  static std::string to_hex(std::uint64_t x) {
    char buf[17];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(x));
    return buf;
  }

  /// the checksum of a byte string
  static std::uint64_t of(const std::string& bytes) {
    Checksum c;
    c.add_bytes(bytes.data(), bytes.size());
    return c.value();
  }

private:
  template <class T>
  void add_bytes_of(const T& x) {
    unsigned char b[sizeof(T)];
    for(std::size_t k = 0; k < sizeof(T); ++k)
      b[k] = static_cast<unsigned char>((std::uint64_t(x) >> (8 * k)) & 0xff);
    add_bytes(b, sizeof(T));
  }
  void flush_pending() {
    mix(m_pending);
    m_pending = 0;
    m_pending_size = 0;
  }
  void mix(std::uint64_t w) {
    m_state ^= w;
    m_state *= 0x9e3779b97f4a7c15ULL;
    m_state ^= m_state >> 32;
  }

  std::uint64_t m_state = 0xcbf29ce484222325ULL;
  std::uint64_t m_pending = 0;
  int m_pending_size = 0;
  std::uint64_t m_length = 0;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CHECKSUM_H
