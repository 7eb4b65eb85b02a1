#include "cli/sample_spool.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarmprop::cli {

namespace {

// 64 K records, 3.5 MiB: large writes, small fixed memory.
constexpr std::size_t buffer_records = std::size_t{1} << 16;

std::runtime_error failure(const std::string& where, const char* what, int error) {
    return std::runtime_error(where + ": " + what + ": " + std::strerror(error));
}

}  // namespace

sample_spool::sample_spool(const std::filesystem::path& near, std::size_t objects) : m_objects(objects) {
    const std::filesystem::path dir = near.parent_path().empty() ? "." : near.parent_path();
    m_where = "scratch file for '" + near.string() + "' in '" + dir.string() + "'";
#ifdef O_TMPFILE
    m_fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
#endif
    if (m_fd < 0) {
        // File systems without O_TMPFILE: a named file, unlinked at once.
        std::string name = (dir / ".swarmprop-spool-XXXXXX").string();
        m_fd = ::mkstemp(name.data());
        if (m_fd < 0) throw failure(m_where, "cannot create", errno);
        ::unlink(name.c_str());
    }
    m_buffer.reserve(buffer_records);
}

sample_spool::~sample_spool() {
    if (m_fd >= 0) ::close(m_fd);
}

void sample_spool::append(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                          std::span<const double> vx, std::span<const double> vy, std::span<const double> vz,
                          const lane_status* status) {
    for (std::size_t i = 0; i < m_objects; ++i) {
        spool_record r{{x[i], y[i], z[i], vx[i], vy[i], vz[i]}, status[i]};
        m_buffer.push_back(r);
        if (m_buffer.size() == buffer_records) flush();
    }
    ++m_samples;
}

void sample_spool::flush() {
    if (m_buffer.empty()) return;
    write_all(m_buffer.data(), m_buffer.size() * sizeof(spool_record));
    m_buffer.clear();
}

void sample_spool::write_all(const void* data, std::size_t bytes) {
    const char* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(m_fd, p, bytes);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw failure(m_where, "cannot write", errno);
        }
        p += n;
        bytes -= std::size_t(n);
    }
}

void sample_spool::read(std::size_t sample, std::size_t first, std::span<spool_record> out) const {
    if (sample >= m_samples || first + out.size() > m_objects)
        throw std::logic_error("sample_spool::read: beyond the samples written");
    char* p = reinterpret_cast<char*>(out.data());
    std::size_t bytes = out.size() * sizeof(spool_record);
    off_t offset = off_t((sample * m_objects + first) * sizeof(spool_record));
    while (bytes > 0) {
        const ssize_t n = ::pread(m_fd, p, bytes, offset);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw failure(m_where, "cannot read", errno);
        }
        if (n == 0) throw std::runtime_error(m_where + ": shorter than written");
        p += n;
        bytes -= std::size_t(n);
        offset += n;
    }
}

}  // namespace swarmprop::cli
