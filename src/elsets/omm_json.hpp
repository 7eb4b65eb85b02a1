// OMM in JSON: an array of objects (or one object) whose keys are OMM
// keywords (CCSDS 502.0-B-3 names), as CelesTrak (FORMAT=json) and
// Space-Track serve them; values are JSON numbers or strings (Space-Track
// quotes every number), null for an absent keyword. The metadata SGP4
// implies (theory, centre, frame, time system) may be absent, as in the CSV
// form. A bad object is one error entry ("file:line: array element [i]:
// KEYWORD ..."; lines are those of the keyword, so also a one-line file
// names the element); text that is not JSON is one error for the file.
#pragma once

#include <string_view>

#include "elsets/tle.hpp"

namespace swarmprop::detail {

tle_read_result parse_omm_json(std::string_view text, std::string_view source);

}  // namespace swarmprop::detail
