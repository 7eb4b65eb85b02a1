// Reads a whole input file into memory (internal to the readers), with the
// messages every reader gives for a path that cannot be read.
#pragma once

#include <filesystem>
#include <string>

namespace swarmprop::detail {

// The file's bytes. Throws input_error naming the path for a directory, a file
// that cannot be opened (with the system's reason) or a read error.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace swarmprop::detail
