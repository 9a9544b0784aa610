// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map report: the JSON value of report.json (nlohmann-json) and its text.
#ifndef CIT_MAP_JSON_H
#define CIT_MAP_JSON_H

#include <nlohmann/json.hpp>

#include <string>

namespace cit_map {

// The members of an object keep the order in which they are set, so that the report reads
// top-down (inputs, options, results, timing). Non-finite numbers are written as null.
using Json = nlohmann::ordered_json;

// the text of report.json: two-space indentation; bytes of a file name that are not UTF-8 are
// replaced (nlohmann-json refuses them otherwise)
inline std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

} // namespace cit_map

#endif // CIT_MAP_JSON_H
