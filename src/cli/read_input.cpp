#include "cli/read_input.hpp"

#include "cli/cli_error.hpp"
#include "cli/ephemeris_span.hpp"

namespace swarmprop::cli {

std::optional<input_format> input_format_option(const parsed_options& options) {
    const auto text = options.value("input-format");
    if (!text) return std::nullopt;
    const std::optional<input_format> format = parse_input_format(*text);
    if (!format) {
        throw usage_error("--input-format \"" + *text +
                          "\": unknown format; valid: csv, tle, omm-kvn, omm-xml, omm-json, omm-csv");
    }
    return format;
}

input_objects read_run_input(propagate_request& request, const parsed_options& options, input_summary& summary) {
    input_options settings;
    settings.format = input_format_option(options);
    if (options.has("epoch"))
        settings.start = start_epoch{request.options.forces.epoch_jd_tt1, request.options.forces.epoch_jd_tt2};
    input_objects input = read_input_objects(request.input, settings);
    if (!input.from_element_sets) return input;

    const std::size_t n = input.objects.ids.size();
    summary.format = std::string(input_format_name(input.format)) + ": " + std::to_string(n) + " element set" +
                     (n == 1 ? "" : "s") + ", SGP4/SDP4 to the epoch, TEME -> GCRS";
    for (const sgp4_refusal& r : input.refusals) summary.refusals.emplace(r.lane, r.message);
    if (!options.has("epoch")) {
        request.options.forces.epoch_jd_tt1 = input.start.tt1;
        request.options.forces.epoch_jd_tt2 = input.start.tt2;
        request.epoch_text = input.start_utc_text + " (UTC; the latest element-set epoch)";
        check_ephemeris_span(request.options.forces, request.duration, input.start_utc_text,
                             *options.value("duration"), "--duration", true);
    }
    return input;
}

}  // namespace swarmprop::cli
