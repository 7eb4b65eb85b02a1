// The objects of `swarmprop propagate --input`: our CSV, or element sets
// (TLE, OMM KVN/XML/JSON/CSV) that SGP4 takes to the run's start
// (swarmprop/element_sets.hpp). Apart from propagate's other options so
// that the format rules live in one place.
#pragma once

#include <string>
#include <unordered_map>

#include "cli/options.hpp"
#include "cli/propagate_request.hpp"
#include "swarmprop/element_sets.hpp"

namespace swarmprop::cli {

// What the summary says about the input beyond its path.
struct input_summary {
    std::string format;  // e.g. "tle: 3 element sets, SGP4/SDP4 to the epoch, TEME -> GCRS"
    std::unordered_map<std::size_t, std::string> refusals;  // lane -> SGP4's refusal, named
};

// --input-format's value, checked (usage_error naming it); nullopt when the
// option is absent (the content decides).
std::optional<input_format> input_format_option(const parsed_options& options);

// Reads request.input in its format. For element sets the run's start is
// --epoch, else the latest element-set epoch: request's epoch (forces and
// epoch_text) is set to it and the ephemeris span checked again. Throws
// input_error for bad content (exit status 2).
input_objects read_run_input(propagate_request& request, const parsed_options& options, input_summary& summary);

}  // namespace swarmprop::cli
