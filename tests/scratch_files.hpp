// Scratch directories under the build tree and whole-file reads (internal to the tests).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmprop::test {

// An empty directory build/<group>/<name>, created afresh.
inline std::filesystem::path fresh_scratch_dir(const std::string& group, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(SWARMPROP_BINARY_DIR) / group / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace swarmprop::test
