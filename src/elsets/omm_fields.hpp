// The keywords of one CCSDS Orbit Mean-elements Message (OMM, CCSDS
// 502.0-B-3) as its reader found them, and their translation into the
// element-set record SGP4 reads. Shared by the KVN reader (and, later, the
// XML, JSON and CSV ones: they differ in syntax, not in keywords).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "elsets/tle.hpp"

namespace swarmprop::detail {

struct omm_value {
    std::string text;      // the value, blanks and any "[unit]" removed
    std::size_t line = 0;  // 1-based line (or element) where it stands
};

using omm_fields = std::map<std::string, omm_value, std::less<>>;

// Fills `out` from one OMM's keywords; false with `error` ("source:line:
// KEYWORD ...") for a missing mandatory keyword, a malformed value, or a
// message SGP4 cannot use (MEAN_ELEMENT_THEORY other than SGP4, REF_FRAME
// other than TEME, TIME_SYSTEM other than UTC, CENTER_NAME other than
// EARTH). `line` is where the message starts (named for missing keywords).
// `metadata_implied`: the CSV and JSON forms CelesTrak serves carry no
// MEAN_ELEMENT_THEORY, CENTER_NAME, REF_FRAME or TIME_SYSTEM (they are SGP4
// element sets by definition); absent, those are taken as SGP4, EARTH, TEME
// and UTC, present they are checked as usual.
bool elset_from_omm(const omm_fields& fields, std::string_view source, std::size_t line, tle_elset& out,
                    std::string& error, bool metadata_implied = false);

}  // namespace swarmprop::detail
