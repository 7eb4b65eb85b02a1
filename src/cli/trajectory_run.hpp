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

// Lanes that left `ok` during the run. Writes request.output (atomically, at
// the end); throws usage_error for an input the format cannot take (attitude
// in a frame other than GCRS), std::runtime_error when writing fails.
std::size_t run_sampled(const propagator& engine, object_table& table, const propagate_request& request,
                        std::size_t steps_total, progress_meter& meter);

}  // namespace swarmprop::cli
