// Writing the study's files into its output directory, all or nothing as far
// as POSIX allows: every file goes to a temporary beside its target first, and
// only when all are complete are they renamed over their targets.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace swarmprop::study {

struct output_file {
    std::string name;  // a plain file name inside the directory
    std::string text;
};

// Before the run: throws input_error naming `dir` when it exists but is not a
// directory (or is a symbolic link), or when it (or, if it does not exist yet,
// its parent) is not a writable directory. Creates nothing.
void check_output_directory(const std::filesystem::path& dir);

// Creates `dir` if needed (not its parents), writes every file to a temporary
// in it, then renames them over their targets. On a failure before the renames
// no target changes and the temporaries are removed. Throws input_error for a
// bad directory or file name, std::runtime_error for a failing write.
void write_output_files(const std::filesystem::path& dir, const std::vector<output_file>& files);

}  // namespace swarmprop::study
