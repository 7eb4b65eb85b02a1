// A file that replaces its target all at once (internal to the I/O code).
//
// Output goes to a temporary file beside the target; commit() flushes it to
// disk and renames it over the target, which POSIX makes atomic within one
// directory. Until then, and whenever anything fails, the target keeps its old
// content (or stays absent) and the temporary is removed, so an interrupted or
// failed run never leaves a truncated result that looks like a real one. The
// temporary is registered (pending_outputs.hpp), so that a program's signal
// handler can remove it too (remove_unfinished_outputs, swarmprop/io.hpp).
#pragma once

#include <filesystem>
#include <string_view>

namespace swarmprop::detail {

class atomic_file {
public:
    // Creates the temporary. Throws input_error when the target is a directory
    // or its directory does not accept new files.
    explicit atomic_file(std::filesystem::path target);
    atomic_file(const atomic_file&) = delete;
    atomic_file& operator=(const atomic_file&) = delete;
    // Removes the temporary unless commit() succeeded.
    ~atomic_file();

    // Throws std::runtime_error (e.g. disk full); the destructor then cleans up.
    void write(std::string_view bytes);

    // fsync, close, rename over the target. Throws std::runtime_error, leaving
    // the target untouched, if any of them fails.
    void commit();

    // The temporary's path, for a library that writes the file by name
    // (HDF5): it may reopen and truncate it, but must close it before commit().
    const std::filesystem::path& temp_path() const noexcept { return m_temp; }

private:
    void discard() noexcept;

    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    int m_fd = -1;
    int m_slot = -1;  // in the registry of pending_outputs.hpp
    bool m_committed = false;
};

}  // namespace swarmprop::detail
