// Writers of sampled trajectories (`swarmprop propagate --output-step`).
//
// The run calls sample() once per sample time, in time order, with every
// object's state at that time in the output frame; nothing is kept in memory
// beyond one sample (the run's own copy) and fixed buffers. The output goes to
// a temporary beside the target (detail::atomic_file) and replaces the target
// only at commit(): a run that fails or is interrupted leaves no file. The
// per-object formats (OEM, and HDF5's chunks) are written from a scratch file
// (sample_spool.hpp) at commit().
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "cli/trajectory_request.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop::cli {

// What a file says about the run besides the states.
struct trajectory_metadata {
    std::span<const std::string> ids;
    std::span<const std::string> names;  // the input's names (element sets), or empty
    std::string epoch_text;  // as the summary shows it
    double epoch_tt1 = 0.0, epoch_tt2 = 0.0;
    output_frame frame = output_frame::gcrs;
    std::string method;
    double step = 0.0;         // s
    double output_step = 0.0;  // s
    double duration = 0.0;     // s
    std::string force_model;   // e.g. "earth,moon,sun; earth gravity point mass; atmosphere off"
    std::size_t samples = 0;   // how many sample() calls will come
};

// One sample: time after the start (s) and six arrays of ids.size() values in
// the output frame (m, m/s); `state` for the statuses and the columns the
// final-state CSV carries besides (stabilised steps, event time, attitude).
struct trajectory_sample {
    double t = 0.0;
    std::span<const double> x, y, z, vx, vy, vz;
    const swarm_state* state = nullptr;
};

class trajectory_writer {
public:
    virtual ~trajectory_writer() = default;
    virtual void sample(const trajectory_sample& s) = 0;
    // Completes the file and puts it in place; throws std::runtime_error
    // (then nothing is in place).
    virtual void commit() = 0;
};

std::unique_ptr<trajectory_writer> make_csv_trajectory_writer(const std::filesystem::path& path,
                                                              const trajectory_metadata& meta);
std::unique_ptr<trajectory_writer> make_oem_trajectory_writer(const std::filesystem::path& path,
                                                              const trajectory_metadata& meta);
std::unique_ptr<trajectory_writer> make_hdf5_trajectory_writer(const std::filesystem::path& path,
                                                               const trajectory_metadata& meta);

inline std::unique_ptr<trajectory_writer> make_trajectory_writer(trajectory_format format,
                                                                 const std::filesystem::path& path,
                                                                 const trajectory_metadata& meta) {
    switch (format) {
        case trajectory_format::csv:
            return make_csv_trajectory_writer(path, meta);
        case trajectory_format::oem:
            return make_oem_trajectory_writer(path, meta);
        case trajectory_format::hdf5:
            return make_hdf5_trajectory_writer(path, meta);
    }
    return nullptr;
}

}  // namespace swarmprop::cli
