#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/pending_outputs.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

std::string errno_text(int error) { return std::generic_category().message(error); }

// Distinguishes temporaries of several writers in one process (threads) and
// of several processes (the pid) writing into the same directory.
std::atomic<unsigned> g_temp_counter{0};

std::filesystem::path directory_of(const std::filesystem::path& target) {
    const std::filesystem::path parent = target.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

atomic_file::atomic_file(std::filesystem::path target) : m_target(std::move(target)) {
    if (m_target.empty()) throw input_error("the output path is empty");
    if (m_target.filename().empty()) {
        throw input_error("output path " + quoted(m_target) +
                          " ends with '/', so it names a directory, not a file");
    }
    std::error_code ec;
    if (std::filesystem::is_directory(m_target, ec)) {
        throw input_error("output path " + quoted(m_target) + " is a directory");
    }
    const std::filesystem::path directory = directory_of(m_target);
    // Hidden (leading dot) so that a crash leftover does not look like output.
    std::string stem = ".";
    stem += m_target.filename().string();
    stem += ".tmp-" + std::to_string(::getpid());
    // O_EXCL: never adopt a file someone else created under the same name.
    for (int attempt = 0; attempt < 100 && m_fd < 0; ++attempt) {
        m_temp = directory / (stem + "-" + std::to_string(g_temp_counter++));
        // Registered, so that a signal handler can remove it (pending_outputs.hpp).
        m_fd = create_pending_output(m_temp.c_str(), O_WRONLY | O_EXCL | O_CLOEXEC, 0666, &m_slot);
        if (m_fd < 0 && errno != EEXIST) break;
    }
    if (m_fd < 0) {
        const int error = errno;
        throw input_error("cannot create output file " + quoted(m_target) + " (temporary " +
                          quoted(m_temp) + "): " + errno_text(error));
    }
    // Replacing a file should not change who may read it: take over its mode
    // (the umask-limited default applies to new files).
    struct stat existing {};
    if (::stat(m_target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
        (void)::fchmod(m_fd, existing.st_mode & 07777);
    }
}

atomic_file::~atomic_file() {
    if (!m_committed) discard();
}

void atomic_file::write(std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(m_fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            const int error = errno;
            throw std::runtime_error("writing " + quoted(m_temp) + " failed: " + errno_text(error));
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
}

void atomic_file::commit() {
    // Without fsync before rename, a crash shortly after could leave the new
    // name pointing at an empty file on some file systems.
    if (::fsync(m_fd) != 0) {
        const int error = errno;
        throw std::runtime_error("flushing " + quoted(m_temp) + " to disk failed: " + errno_text(error));
    }
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) {
        const int error = errno;
        throw std::runtime_error("closing " + quoted(m_temp) + " failed: " + errno_text(error));
    }
    if (commit_pending_output(m_slot, m_temp.c_str(), m_target.c_str()) != 0) {
        const int error = errno;
        throw std::runtime_error("renaming " + quoted(m_temp) + " to " + quoted(m_target) +
                                 " failed: " + errno_text(error));
    }
    m_committed = true;
    // Make the rename itself durable; failing here cannot undo it, and the
    // data is complete either way, so an error is not worth reporting.
    const int dir_fd = ::open(directory_of(m_target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
        (void)::fsync(dir_fd);
        (void)::close(dir_fd);
    }
}

void atomic_file::discard() noexcept {
    if (m_fd >= 0) {
        (void)::close(m_fd);
        m_fd = -1;
    }
    if (!m_temp.empty()) discard_pending_output(m_slot, m_temp.c_str());
}

}  // namespace swarmprop::detail
