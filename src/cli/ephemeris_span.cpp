#include "cli/ephemeris_span.hpp"

#include "cli/cli_error.hpp"

namespace swarmprop::cli {

void check_ephemeris_span(const force_model& forces, double duration_s,
                          const std::optional<std::string>& epoch_text, std::string_view span_text,
                          std::string_view span_option, bool bodies_option) {
    if (ephemeris_covers(forces, 0.0, duration_s)) return;
    const std::string epoch = epoch_text ? "--epoch \"" + *epoch_text + "\"" : "the default epoch J2000.0";
    const std::string hint = bodies_option ? "; only --bodies earth runs outside it" : "";
    throw usage_error(epoch + " with " + std::string(span_option) + " " + std::string(span_text) +
                      ": the run reaches outside 1900-2100 (TT), where the Sun and Moon ephemerides "
                      "(ERFA) are valid" +
                      hint);
}

}  // namespace swarmprop::cli
