#include "study/study_output.hpp"

#include <unistd.h>

#include <memory>
#include <system_error>

#include "io/atomic_file.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::study {

void check_output_directory(const std::filesystem::path& dir) {
    const std::string where = "output directory '" + dir.string() + "': ";
    std::error_code ec;
    const auto status = std::filesystem::symlink_status(dir, ec);
    const bool exists = !ec && std::filesystem::exists(status);
    if (exists && std::filesystem::is_symlink(status))
        throw input_error(where + "is a symbolic link; give the directory itself");
    if (exists && !std::filesystem::is_directory(status)) throw input_error(where + "exists and is not a directory");
    const std::filesystem::path parent = dir.has_parent_path() ? dir.parent_path() : ".";
    const std::filesystem::path must_be_writable = exists ? dir : parent;
    if (!exists && !std::filesystem::is_directory(parent, ec))
        throw input_error(where + "its parent '" + parent.string() + "' is not a directory");
    if (::access(must_be_writable.c_str(), W_OK | X_OK) != 0)
        throw input_error(where + "'" + must_be_writable.string() + "' is not writable");
}

void write_output_files(const std::filesystem::path& dir, const std::vector<output_file>& files) {
    for (const output_file& f : files)
        if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "." || f.name == "..")
            throw input_error("output file name '" + f.name + "' is not a plain file name");
    check_output_directory(dir);
    std::error_code ec;
    std::filesystem::create_directory(dir, ec);
    if (ec) throw input_error("output directory '" + dir.string() + "': cannot create it: " + ec.message());
    // All temporaries complete before the first rename.
    std::vector<std::unique_ptr<detail::atomic_file>> pending;
    for (const output_file& f : files) {
        pending.push_back(std::make_unique<detail::atomic_file>(dir / f.name));
        pending.back()->write(f.text);
    }
    for (auto& p : pending) p->commit();
}

}  // namespace swarmprop::study
