// The up-front check that a run stays where the Sun and Moon ephemerides are
// valid, with a message that names the options the user gave (the library
// checks the same span when it runs, but can only name its own times).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "swarmprop/force_model.hpp"

namespace swarmprop::cli {

// Throws usage_error naming --epoch (its text, or the default J2000.0 when
// epoch_text is empty) and span_option with span_text, unless the run from
// the epoch over duration_s seconds is covered (ephemeris_covers). With
// bodies_option the message adds that --bodies earth has no such limit.
void check_ephemeris_span(const force_model& forces, double duration_s,
                          const std::optional<std::string>& epoch_text, std::string_view span_text,
                          std::string_view span_option, bool bodies_option);

}  // namespace swarmprop::cli
