// CCSDS OMM in XML (the NDM/XML schema, CCSDS 505.0-B-1), one <omm> or an
// <ndm> of many, as CelesTrak serves them. Each <omm>'s leaf elements
// (OBJECT_NAME, EPOCH, MEAN_MOTION, BSTAR, ...) are its keywords; units are
// attributes there and are not read. A bad <omm> is one error entry
// ("file:line: KEYWORD ..."); a file that is not well-formed XML is one
// error for the file.
#pragma once

#include <string_view>

#include "elsets/tle.hpp"

namespace swarmprop::detail {

tle_read_result parse_omm_xml(std::string_view text, std::string_view source);

}  // namespace swarmprop::detail
