// CCSDS OMM in KVN (keyword = value) form, one or many messages per file as
// CelesTrak and Space-Track serve them (CCSDS 502.0-B-3 section 7). Each
// message starts at CCSDS_OMM_VERS; a bad message is one error entry
// ("file:line: KEYWORD ...") and reading goes on with the next.
#pragma once

#include <string_view>

#include "elsets/tle.hpp"

namespace swarmprop::detail {

tle_read_result parse_omm_kvn(std::string_view text, std::string_view source);

}  // namespace swarmprop::detail
