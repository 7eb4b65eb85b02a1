// Test data that Debian's python3-sgp4 package installs (the SGP4
// verification set, sample OMMs): read where the package puts it, never
// copied into the repository. cmake/setup.sh installs the package.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

inline const std::string python_sgp4_dir = "/usr/lib/python3/dist-packages/sgp4/";

// The file's bytes; empty if it cannot be read (the caller's REQUIRE says why).
inline std::string read_python_sgp4_file(const std::string& name) {
    std::ifstream in(python_sgp4_dir + name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
