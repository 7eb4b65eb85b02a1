#include "cli/trajectory_request.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/cli_error.hpp"
#include "cli/values.hpp"

namespace swarmprop::cli {

namespace {

std::string lower(std::string text) {
    for (char& c : text) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return text;
}

std::optional<trajectory_format> parse_format(const std::string& name) {
    if (name == "csv") return trajectory_format::csv;
    if (name == "oem") return trajectory_format::oem;
    if (name == "h5" || name == "hdf5") return trajectory_format::hdf5;
    return std::nullopt;
}

}  // namespace

const char* trajectory_format_name(trajectory_format format) noexcept {
    switch (format) {
        case trajectory_format::csv:
            return "csv";
        case trajectory_format::oem:
            return "oem";
        case trajectory_format::hdf5:
            return "h5";
    }
    return "?";
}

trajectory_request parse_trajectory_request(const parsed_options& options,
                                            const std::filesystem::path& output, double step) {
    trajectory_request request;
    const auto every = options.value("output-step");
    if (!every) {
        for (const char* name : {"output-format", "frame"}) {
            if (options.has(name))
                throw usage_error("--" + std::string(name) + " " + *options.value(name) +
                                  ": applies to trajectories only; give --output-step SECONDS too");
        }
        return request;
    }
    request.sampled = true;
    request.output_step = positive_number(*every, "output-step");
    // A whole number of steps, with the grid's allowance for rounding
    // (grid_steps: a remainder below 1e-9 of a step is not a step).
    const double ratio = request.output_step / step;
    const double whole = std::round(ratio);
    if (!(whole >= 1.0) || !(std::fabs(std::fma(-whole, step, request.output_step)) <= 1e-9 * step) ||
        !(whole <= 9007199254740992.0)) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", step);
        throw usage_error("--output-step " + *every + ": not a whole multiple of --step " + text +
                          " (samples are taken at step ends)");
    }
    request.steps_per_sample = static_cast<std::size_t>(whole);

    if (const auto name = options.value("output-format")) {
        const auto format = parse_format(lower(*name));
        if (!format) throw usage_error("--output-format \"" + *name + "\": expected csv, oem or h5");
        request.format = *format;
    } else {
        const std::string ext = lower(output.extension().string());
        const auto format = ext.empty() ? std::nullopt : parse_format(ext.substr(1));
        if (!format)
            throw usage_error(
                "--output '" + output.string() +
                "': cannot tell the trajectory format from the extension; name it .csv, .oem or "
                ".h5, or give --output-format csv|oem|h5");
        request.format = *format;
    }
    if (const auto name = options.value("frame")) {
        const auto frame = parse_output_frame(lower(*name));
        if (!frame) throw usage_error("--frame \"" + *name + "\": expected gcrs, teme or itrs");
        request.frame = *frame;
    }
    return request;
}

std::size_t sample_count(std::size_t total, std::size_t steps_per_sample) noexcept {
    return (total + steps_per_sample - 1) / steps_per_sample + 1;
}

std::size_t sample_step(std::size_t sample, std::size_t total, std::size_t steps_per_sample) noexcept {
    const std::size_t k = sample * steps_per_sample;
    return k < total ? k : total;
}

}  // namespace swarmprop::cli
