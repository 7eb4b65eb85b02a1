#include "cli/output_check.hpp"

#include <unistd.h>

#include <string>
#include <system_error>

#include "cli/cli_error.hpp"

namespace swarmprop::cli {

void check_output_path(const std::filesystem::path& path, std::string_view option) {
    const std::string where = "--" + std::string(option) + " '" + path.string() + "': ";
    if (path.empty()) throw usage_error("--" + std::string(option) + " '': the path is empty");
    // "x.csv/" may not exist as a directory, but as a path it names one.
    if (path.filename().empty())
        throw usage_error(where + "ends with '/', so it names a directory, not a file");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw usage_error(where + "is a directory, not a file");
    // The output replaces its target by rename: only a regular file may be
    // replaced, never a device, FIFO or socket (as root, --output /dev/null
    // would otherwise replace /dev/null), nor a symbolic link (the rename
    // would replace the link, not the file it names).
    const auto status = std::filesystem::symlink_status(path, ec);
    if (!ec && std::filesystem::exists(status)) {
        if (std::filesystem::is_symlink(status))
            throw usage_error(where + "is a symbolic link; give the path of the file itself");
        if (!std::filesystem::is_regular_file(status))
            throw usage_error(where + "exists and is not a regular file");
    }
    const std::filesystem::path parent = path.parent_path().empty() ? "." : path.parent_path();
    if (!std::filesystem::is_directory(parent, ec)) {
        throw usage_error(where + "directory '" + parent.string() + "' does not exist");
    }
    if (::access(parent.c_str(), W_OK) != 0) {
        throw usage_error(where + "directory '" + parent.string() + "' is not writable");
    }
}

}  // namespace swarmprop::cli
