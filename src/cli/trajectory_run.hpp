// The run of `swarmprop propagate --output-step`: propagates in parts that end
// at the sample times (propagator::propagate_steps: the parts give the bits of
// one call, so a sample is the state a run ending then computes) and hands
// each sample, in the output frame, to the trajectory writer.
#pragma once

#include <cstddef>

#include "cli/progress_meter.hpp"
#include "cli/propagate_request.hpp"
#include "swarmprop/io.hpp"
#include "swarmprop/propagator.hpp"

namespace swarmprop::cli {

struct sampled_run {
    std::size_t lanes_failed = 0;  // lanes that left `ok` during the run
    std::size_t samples = 0;
    double writing_seconds = 0.0;  // frame conversion, writer calls and commit
};

// Writes request.output (atomically, at the end); throws usage_error for an
// input the format cannot take (attitude in a frame other than GCRS),
// std::runtime_error when writing fails.
sampled_run run_sampled(const propagator& engine, object_table& table, const propagate_request& request,
                        std::size_t steps_total, progress_meter& meter);

}  // namespace swarmprop::cli
