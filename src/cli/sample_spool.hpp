// A scratch file of samples for the per-object trajectory formats.
//
// The run produces samples in time order (all objects at t0, then at t1 ...);
// OEM wants one segment per object and HDF5 chunks that span samples and
// objects. Holding the trajectory in memory would cost objects x samples x
// 56 bytes (a million objects for a day at 30-minute samples: 2.7 GB), so the
// samples go to this file as they come, and the writers read them back in
// blocks at the end: memory is one fixed buffer, disk the trajectory once.
//
// The file is created in the output's directory (where the output needs the
// same space anyway; /tmp may be RAM) and unlinked at once (O_TMPFILE, or
// mkstemp and unlink), so that nothing is left behind whatever ends the
// process, a crash or SIGKILL included.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "swarmprop/lane_status.hpp"

namespace swarmprop::cli {

struct spool_record {
    double state[6];  // x, y, z (m), vx, vy, vz (m/s), output frame
    lane_status status;
    std::uint8_t padding[7] = {};
};
static_assert(sizeof(spool_record) == 56);

class sample_spool {
public:
    // Throws std::runtime_error naming `near` when the scratch cannot be created.
    sample_spool(const std::filesystem::path& near, std::size_t objects);
    sample_spool(const sample_spool&) = delete;
    sample_spool& operator=(const sample_spool&) = delete;
    ~sample_spool();

    std::size_t objects() const noexcept { return m_objects; }
    std::size_t samples() const noexcept { return m_samples; }

    // Appends one sample (objects() records); throws std::runtime_error.
    void append(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                std::span<const double> vx, std::span<const double> vy, std::span<const double> vz,
                const lane_status* status);
    // Sends what append() buffered to the file; call before reading.
    void flush();
    // Records of objects [first, first + out.size()) at `sample`.
    void read(std::size_t sample, std::size_t first, std::span<spool_record> out) const;

private:
    void write_all(const void* data, std::size_t bytes);

    std::string m_where;  // for messages
    int m_fd = -1;
    std::size_t m_objects = 0;
    std::size_t m_samples = 0;
    std::vector<spool_record> m_buffer;
};

}  // namespace swarmprop::cli
