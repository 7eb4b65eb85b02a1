// The near-Earth environment of a run as its checkpoint snapshot records it
// (issue 20): the options, and the identity of the model files they read, so
// that a resume goes on with the very same forces or is refused.
#pragma once

#include <string>

#include "cli/snapshot_file.hpp"
#include "swarmprop/environment.hpp"

namespace swarmprop::cli {

// "off", "exponential", "harris-priester" (the --atmosphere names) or "table".
std::string atmosphere_option_name(atmosphere_model model);

// The options recorded in `run`; input_error "<snapshot>: ..." for a record
// no swarmprop writes (an unknown atmosphere, a degree beyond the maximum).
environment_options snapshot_environment(const snapshot_run& run, const std::string& snapshot);

// Fills the size and checksum64 of the gravity-model file (geopotential
// degree >= 2; an empty path is the shipped default) and of the atmosphere
// table (atmosphere "table") into `run`; zeros for files the run does not read.
void record_environment_files(snapshot_run& run);

// For a resume: the files `run` names must still be the ones it recorded;
// input_error naming the file and the snapshot otherwise.
void check_environment_files(const snapshot_run& run, const std::string& snapshot);

}  // namespace swarmprop::cli
