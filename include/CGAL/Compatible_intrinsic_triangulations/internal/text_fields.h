// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tokens of the text readers (vertex images, landmarks, OBJ): whitespace-separated fields, whole
// tokens parsed as indices or reals without locale, hexadecimal floats or trailing bytes, and the
// failure of a reading pass.

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TEXT_FIELDS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TEXT_FIELDS_H

#include <charconv>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace IO {
namespace internal {

// a failure of one of the passes of a reader: its 1-based line (0: no line) and reason
struct Line_failure
{
  std::size_t line = 0;
  std::string reason;
  Line_failure() = default;
  Line_failure(std::size_t line, std::string reason)
    : line(line)
    , reason(std::move(reason)) {}
  bool failed() const { return !reason.empty(); }
  // "<file>:<line>: <reason>", or "<file>: <reason>" when no single line is at fault
  std::string message(const std::string& filename) const {
    return line == 0 ? filename + ": " + reason
                     : filename + ":" + std::to_string(line) + ": " + reason;
  }
};

// splits `line` at ASCII whitespace; an embedded NUL byte stays inside its field
inline std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  const std::size_t n = line.size();
  auto is_space = [](char ch) {
    return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n' || ch == '\v' || ch == '\f';
  };
  while(i < n) {
    while(i < n && is_space(line[i]))
      ++i;
    std::size_t j = i;
    while(j < n && !is_space(line[j]))
      ++j;
    if(j > i)
      fields.push_back(line.substr(i, j - i));
    i = j;
  }
  return fields;
}

enum class Index_parse { OK, NOT_INTEGER, NEGATIVE, TOO_LARGE };

inline Index_parse parse_index(const std::string& s, std::size_t& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  bool negative = false;
  if(first != last && (*first == '+' || *first == '-')) {
    negative = (*first == '-');
    ++first;
  }
  if(first == last || *first < '0' || *first > '9')
    return Index_parse::NOT_INTEGER;
  unsigned long long v = 0;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if(ec == std::errc::result_out_of_range) {
    // still make sure the token is made of digits only
    for(const char* p = first; p != last; ++p)
      if(*p < '0' || *p > '9')
        return Index_parse::NOT_INTEGER;
    return negative ? Index_parse::NEGATIVE : Index_parse::TOO_LARGE;
  }
  if(ec != std::errc() || ptr != last)
    return Index_parse::NOT_INTEGER;
  if(negative && v != 0)
    return Index_parse::NEGATIVE;
  if(v > static_cast<unsigned long long>(std::numeric_limits<std::size_t>::max()))
    return Index_parse::TOO_LARGE;
  value = static_cast<std::size_t>(v);
  return Index_parse::OK;
}

// Parses a whole token as a double (locale independent). Accepts "nan"/"inf" so that the caller
// can report them as non-finite; overflow gives +-inf, underflow a (sub)normal or zero.
inline bool parse_real(const std::string& s, double& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if(first != last && *first == '+' && (last - first) > 1 && first[1] != '+' && first[1] != '-')
    ++first;
  double v = 0;
  auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if(ptr != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return false;
  if(ec == std::errc::result_out_of_range) {
    // the token is syntactically a number: let strtod give the saturated value
    v = std::strtod(s.c_str(), nullptr);
  }
  value = v;
  return true;
}

} // namespace internal
} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TEXT_FIELDS_H
