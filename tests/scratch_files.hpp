// Scratch directories under the build tree and whole-file reads (internal to the tests).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace swarmprop::test {

// An empty directory build/<group>/<name>, created afresh (never under /tmp:
// parallel ctest runs of several build trees must not meet).
inline std::filesystem::path fresh_scratch_dir(const std::string& group, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(SWARMPROP_BINARY_DIR) / group / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_file_bytes(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
}

inline std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The columns of the technote study's accuracy.csv (issue 6).
inline const std::string technote_accuracy_header =
    "method,step_s,sma_mean_km,sma_std_km,pea_mean_km,pea_std_km,apa_mean_km,apa_std_km,evals_per_step,"
    "ns_per_object_step";

// The first line of a text and the number of lines after it.
inline std::pair<std::string, int> header_and_row_count(const std::string& text) {
    std::istringstream lines(text);
    std::string header, line;
    std::getline(lines, header);
    int rows = 0;
    while (std::getline(lines, line)) ++rows;
    return {header, rows};
}

}  // namespace swarmprop::test
