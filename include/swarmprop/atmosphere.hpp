// What the atmosphere models of environment_options are (issue 20, SPEC
// section 8), for front ends: their names and sources, and an up-front check
// of a user's table, so that a malformed file is reported before any work.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarmprop/environment.hpp"
#include "swarmprop/export.hpp"

namespace swarmprop {

// One built-in model: its option name (`--atmosphere NAME`), its source and
// range of validity, for `swarmprop models`.
struct atmosphere_info {
    atmosphere_model model;
    std::string name;    // "off", "exponential", "harris-priester"
    std::string source;  // the publication and table
    std::string range;   // heights it covers
};
SWARMPROP_API std::vector<atmosphere_info> builtin_atmospheres();

// The built-in model called `name` ("off", "exponential", "harris-priester");
// nothing for any other text (the CLI then takes it as a table's path).
SWARMPROP_API std::optional<atmosphere_model> parse_atmosphere_model(std::string_view name);

// A user's table (SPEC section 8 format), read and checked as the propagator
// reads it. Throws input_error "path:line: ..." for an unreadable or
// malformed file.
struct atmosphere_table_info {
    std::string path;
    std::size_t layers = 0;
    double lowest_base_height = 0.0;   // m, first row's h0
    double highest_base_height = 0.0;  // m, last row's h0
};
SWARMPROP_API atmosphere_table_info read_atmosphere_table_info(const std::string& path);

// "off", "exponential (Vallado 2013, Table 8-4)", "harris-priester (...,
// n = 6)" or "table FILE".
SWARMPROP_API std::string atmosphere_name(const environment_options& environment);

}  // namespace swarmprop
