// The checkpoint snapshot of `swarmprop propagate --checkpoint`: everything a
// run needs to go on from a step boundary and end with the bits of a run
// never interrupted (the state's arrays, the step reached, and every setting
// that determines the result), as one binary file (README, "Checkpoint and
// resume", gives the layout).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "swarmprop/io.hpp"

namespace swarmprop::cli {

// Bumped whenever the layout changes; a reader refuses every other version.
inline constexpr std::uint32_t snapshot_format_version = 3;  // 2: object names, 3: environment

// The settings of the run, as the CLI took them.
struct snapshot_run {
    std::string method;  // registry name
    double step = 0.0;
    double duration = 0.0;
    std::string epoch_text;  // as the summary shows it
    double epoch_jd_tt1 = 0.0;
    double epoch_jd_tt2 = 0.0;
    bool moon = true;
    bool sun = true;
    std::string stabilise;  // stabilise_mode_name()
    double stabilise_threshold = 0.0;
    bool gravity_gradient = true;
    std::string isa;  // isa_name() of the kernels that ran (sse2 rounds differently)
    double checkpoint_every = 0.0;  // simulated seconds
    std::string input_path;         // for the summary
    std::uint64_t input_bytes = 0;  // identity of the input file
    std::uint64_t input_checksum = 0;

    // The near-Earth environment (issue 20): a resume with another is
    // refused, and so is one whose model files changed since (their checksum64
    // and size; zeros when the run reads no such file).
    std::uint64_t geopotential_degree = 0;
    std::string gravity_model_path;  // as given: empty = the shipped default
    std::uint64_t gravity_model_bytes = 0;
    std::uint64_t gravity_model_checksum = 0;
    std::string atmosphere = "off";  // "off", "exponential", "harris-priester" or "table"
    std::string atmosphere_table_path;
    std::uint64_t atmosphere_table_bytes = 0;
    std::uint64_t atmosphere_table_checksum = 0;
    double harris_priester_exponent = 6.0;
    double decay_altitude = 100000.0;
};

struct run_snapshot {
    std::string swarmprop_version;
    snapshot_run run;
    std::uint64_t steps_done = 0;   // steps 0 .. steps_done-1 of the grid are in `objects`
    std::uint64_t steps_total = 0;  // grid_steps(duration, step)
    std::uint64_t lanes_failed = 0;  // lanes that left `ok` so far
    object_table objects;
};

// This build's version: CMake's PROJECT_VERSION "+" the sources' identity
// (cmake/swarmprop_source_id.cmake).
const char* swarmprop_version() noexcept;

// Writes `snapshot` to `path` atomically (a temporary beside it, fsync,
// rename: a crash leaves the previous snapshot or the new one). Throws like
// detail::atomic_file.
void write_snapshot(const std::filesystem::path& path, const run_snapshot& snapshot);

// Reads and checks a snapshot: throws input_error "snapshot 'PATH': ..."
// for a file that cannot be read, is truncated, is not a snapshot (magic), has
// another format version, fails its checksum, or was written by another
// swarmprop version.
run_snapshot read_snapshot(const std::filesystem::path& path);

// checksum64 of a file's bytes and their number; throws input_error naming
// `path` when it cannot be read.
std::pair<std::uint64_t, std::uint64_t> file_checksum(const std::filesystem::path& path);

}  // namespace swarmprop::cli
