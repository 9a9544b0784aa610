// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map report: the counters and times of the CIT construction
// (CIT::Initialization_statistics), as the "stages" of report.json and the table of --verbose.
#ifndef CIT_MAP_STATISTICS_H
#define CIT_MAP_STATISTICS_H

#include "json.h"

#include <CGAL/Compatible_intrinsic_triangulations/Initialization_statistics.h>

#include <ostream>

namespace cit_map {

typedef CGAL::Compatible_intrinsic_triangulations::Initialization_statistics Stats;

// every field of `st`, by its name
Json stages_to_json(const Stats& st);

// one line per stage: its time and its counters
void print_stages(std::ostream& os, const Stats& st);

} // namespace cit_map

#endif // CIT_MAP_STATISTICS_H
