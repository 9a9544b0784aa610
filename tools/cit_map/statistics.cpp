// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map report: the fields of Initialization_statistics, listed once (visit_statistics) for
// both the report and the table of --verbose.

#include "statistics.h"

#include <array>
#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace cit_map {

namespace {

// Calls visit(stage, name, value) for every field of `st`, grouped by the stage of the
// construction it belongs to, in the order of the stages. The values are counters (long), the
// merges per pattern (std::array<long, 5>) and the stage times in seconds (double).
template <class Visitor>
void visit_statistics(const Stats& st, Visitor&& visit) {
  // A structured binding must have as many names as the struct has members: a field added to
  // Initialization_statistics stops this from compiling until it is visited below as well.
  [[maybe_unused]] const auto& [c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15,
                                c16, c17, c18, c19, c20, c21, t1, t2, t3, t4, t5, t6, t7, t8, t9,
                                t10] = st;
#define CIT_MAP_VISIT(stage, field) visit(stage, #field, st.field)
  CIT_MAP_VISIT("insert", insertions);
  CIT_MAP_VISIT("insert", separated_images);
  CIT_MAP_VISIT("insert", seconds_insert);
  CIT_MAP_VISIT("delaunay", delaunay_flips);
  CIT_MAP_VISIT("delaunay", seconds_delaunay);
  CIT_MAP_VISIT("merge_nearby", nearby_merges);
  CIT_MAP_VISIT("merge_nearby", seconds_merge_nearby);
  CIT_MAP_VISIT("flip_to_compatible", simple_flips);
  CIT_MAP_VISIT("flip_to_compatible", simple_co_flips);
  CIT_MAP_VISIT("flip_to_compatible", flip_compatible);
  CIT_MAP_VISIT("flip_to_compatible", flat_polygon_flips);
  CIT_MAP_VISIT("flip_to_compatible", double_flips);
  CIT_MAP_VISIT("flip_to_compatible", ftc_rounds);
  CIT_MAP_VISIT("flip_to_compatible", other_metric_flips);
  CIT_MAP_VISIT("flip_to_compatible", seconds_ftc);
  CIT_MAP_VISIT("explore", exploration_flips);
  CIT_MAP_VISIT("explore", seconds_explore);
  CIT_MAP_VISIT("merge_patterns", merge_patterns);
  CIT_MAP_VISIT("merge_patterns", seconds_merge_patterns);
  CIT_MAP_VISIT("convexify", relocations);
  CIT_MAP_VISIT("convexify", seconds_convexify);
  CIT_MAP_VISIT("split", splits);
  CIT_MAP_VISIT("split", seconds_split);
  CIT_MAP_VISIT("min_angle", min_angle_flips);
  CIT_MAP_VISIT("min_angle", energy_flips);
  CIT_MAP_VISIT("min_angle", seconds_min_angle);
  CIT_MAP_VISIT("orientation", orientation_switches);
  CIT_MAP_VISIT("patch_repair", repair_rounds);
  CIT_MAP_VISIT("patch_repair", repaired_patches);
  CIT_MAP_VISIT("patch_repair", repaired_images);
  CIT_MAP_VISIT("total", seconds_total);
#undef CIT_MAP_VISIT
}

} // namespace

Json stages_to_json(const Stats& st) {
  Json j = Json::object();
  visit_statistics(st, [&](const char*, const char* name, const auto& value) { j[name] = value; });
  return j;
}

void print_stages(std::ostream& os, const Stats& st) {
  struct Row
  {
    std::string stage, time = "-", counters;
  };
  std::vector<Row> rows;
  visit_statistics(st, [&](const char* stage, const char* name, const auto& value) {
    if(rows.empty() || rows.back().stage != stage)
      rows.push_back(Row{stage, "-", ""});
    Row& row = rows.back();
    std::ostringstream text;
    typedef std::decay_t<decltype(value)> Value;
    if constexpr(std::is_same<Value, double>::value) {
      text << std::fixed << std::setprecision(4) << value << " s";
      row.time = text.str();
      return;
    } else if constexpr(std::is_same<Value, long>::value) {
      text << name << ' ' << value;
    } else {
      text << name;
      for(long v : value)
        text << ' ' << v;
    }
    row.counters += (row.counters.empty() ? "" : ", ") + text.str();
  });
  os << "stages (seconds, counters):\n";
  for(const Row& row : rows)
    os << "  " << std::left << std::setw(20) << row.stage << std::right << std::setw(10) << row.time
       << (row.counters.empty() ? std::string() : "  " + row.counters) << '\n';
}

} // namespace cit_map
