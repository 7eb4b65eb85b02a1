// OMM in CSV: a header row of OMM keywords (CelesTrak's "CSV" format:
// OBJECT_NAME,OBJECT_ID,EPOCH,MEAN_MOTION,...), one element set per row.
// The metadata SGP4 implies (theory, centre, frame, time system) may be
// absent. A bad row is one error entry ("file:line: KEYWORD ..."); a header
// that is not usable, or text that is not CSV, is one error for the file.
#pragma once

#include <string_view>

#include "elsets/tle.hpp"

namespace swarmprop::detail {

tle_read_result parse_omm_csv(std::string_view text, std::string_view source);

}  // namespace swarmprop::detail
