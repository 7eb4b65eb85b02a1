#include "cli/environment_record.hpp"

#include <tuple>

#include "swarmprop/atmosphere.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::cli {

namespace {

std::string gravity_file(const snapshot_run& run) {
    return run.gravity_model_path.empty() ? default_gravity_model_path() : run.gravity_model_path;
}

void check_file(const std::string& path, std::uint64_t bytes, std::uint64_t checksum, const char* what,
                const std::string& snapshot) {
    const auto [now_checksum, now_bytes] = file_checksum(path);
    if (now_checksum == checksum && now_bytes == bytes) return;
    throw input_error(snapshot + ": the " + what + " '" + path + "' is not the file the run began with (" +
                      std::to_string(bytes) + " bytes then, " + std::to_string(now_bytes) + " bytes" +
                      (now_bytes == bytes ? " with other content" : "") +
                      " now); a resumed run must use the same model");
}

}  // namespace

std::string atmosphere_option_name(atmosphere_model model) {
    switch (model) {
        case atmosphere_model::off:
            return "off";
        case atmosphere_model::exponential:
            return "exponential";
        case atmosphere_model::harris_priester:
            return "harris-priester";
        case atmosphere_model::table:
            return "table";
    }
    return "off";
}

environment_options snapshot_environment(const snapshot_run& run, const std::string& snapshot) {
    environment_options env;
    if (run.geopotential_degree > std::uint64_t(max_geopotential_degree))
        throw input_error(snapshot + ": geopotential degree " + std::to_string(run.geopotential_degree) +
                          " is beyond " + std::to_string(max_geopotential_degree));
    env.geopotential_degree = int(run.geopotential_degree);
    env.gravity_model_path = run.gravity_model_path;
    if (run.atmosphere == "table") {
        env.atmosphere = atmosphere_model::table;
    } else if (const auto model = parse_atmosphere_model(run.atmosphere)) {
        env.atmosphere = *model;
    } else {
        throw input_error(snapshot + ": unknown atmosphere '" + run.atmosphere + "'");
    }
    env.atmosphere_table_path = run.atmosphere_table_path;
    env.harris_priester_exponent = run.harris_priester_exponent;
    env.decay_altitude = run.decay_altitude;
    return env;
}

void record_environment_files(snapshot_run& run) {
    run.gravity_model_bytes = run.gravity_model_checksum = 0;
    run.atmosphere_table_bytes = run.atmosphere_table_checksum = 0;
    if (run.geopotential_degree >= 2)
        std::tie(run.gravity_model_checksum, run.gravity_model_bytes) = file_checksum(gravity_file(run));
    if (run.atmosphere == "table")
        std::tie(run.atmosphere_table_checksum, run.atmosphere_table_bytes) = file_checksum(run.atmosphere_table_path);
}

void check_environment_files(const snapshot_run& run, const std::string& snapshot) {
    if (run.geopotential_degree >= 2)
        check_file(gravity_file(run), run.gravity_model_bytes, run.gravity_model_checksum, "gravity model", snapshot);
    if (run.atmosphere == "table")
        check_file(run.atmosphere_table_path, run.atmosphere_table_bytes, run.atmosphere_table_checksum,
                   "atmosphere table", snapshot);
}

}  // namespace swarmprop::cli
