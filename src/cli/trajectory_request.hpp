// The sampled-trajectory options of `swarmprop propagate` (issue 21):
// --output-step DT, --output-format csv|oem|h5, --frame gcrs|teme|itrs.
// With --output-step the --output file is a trajectory (states at the start,
// every DT and at the end) in the format of its extension or --output-format;
// without it the output is the final-state CSV as before.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include "cli/options.hpp"
#include "swarmprop/frames.hpp"

namespace swarmprop::cli {

enum class trajectory_format { csv, oem, hdf5 };

const char* trajectory_format_name(trajectory_format format) noexcept;

struct trajectory_request {
    bool sampled = false;              // --output-step given
    double output_step = 0.0;          // seconds
    std::size_t steps_per_sample = 0;  // output_step / step, exact
    trajectory_format format = trajectory_format::csv;
    output_frame frame = output_frame::gcrs;
};

// Checks the options against the run's step (usage_error naming the option
// and value): DT a multiple of the step (to 1e-9 of a step, the grid's own
// rounding allowance), a format from --output-format or the output's
// extension (.csv, .oem, .h5 / .hdf5), --frame and --output-format only with
// --output-step.
trajectory_request parse_trajectory_request(const parsed_options& options,
                                            const std::filesystem::path& output, double step);

// The step indices at which samples are taken in a grid of `total` steps:
// 0, m, 2m, ... below total, then total (m = steps_per_sample).
std::size_t sample_count(std::size_t total, std::size_t steps_per_sample) noexcept;
std::size_t sample_step(std::size_t sample, std::size_t total, std::size_t steps_per_sample) noexcept;

}  // namespace swarmprop::cli
