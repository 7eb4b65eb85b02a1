// The atmosphere models' names, sources and the table check (atmosphere.hpp).
#include <cstdio>

#include "environment/exponential_atmosphere.hpp"
#include "swarmprop/atmosphere.hpp"

namespace swarmprop {

std::vector<atmosphere_info> builtin_atmospheres() {
    return {
        {atmosphere_model::off, "off", "no drag (the technote's force model; the default)", "-"},
        {atmosphere_model::exponential, "exponential",
         "Vallado (2013), Fundamentals of Astrodynamics and Applications, 4th ed., Table 8-4 "
         "(US Standard Atmosphere 1976 below 25 km, CIRA-72 above)",
         "0 .. 1000 km (the last layer open upwards)"},
        {atmosphere_model::harris_priester, "harris-priester",
         "Montenbruck & Gill (2000), Satellite Orbits, sec. 3.5.2, Table 3.8 (mean solar activity), "
         "diurnal bulge from the Sun's position, cos^n(psi/2), n = 2 .. 6 (default 6)",
         "100 .. 1000 km (0 outside)"},
    };
}

std::optional<atmosphere_model> parse_atmosphere_model(std::string_view name) {
    if (name == "off") return atmosphere_model::off;
    if (name == "exponential") return atmosphere_model::exponential;
    if (name == "harris-priester") return atmosphere_model::harris_priester;
    return std::nullopt;
}

atmosphere_table_info read_atmosphere_table_info(const std::string& path) {
    const detail::exponential_atmosphere table = detail::read_atmosphere_table(path);
    const auto& layers = table.layers();
    atmosphere_table_info info;
    info.path = path;
    info.layers = layers.size();
    if (!layers.empty()) {
        info.lowest_base_height = layers.front().base_height;
        info.highest_base_height = layers.back().base_height;
    }
    return info;
}

std::string atmosphere_name(const environment_options& environment) {
    switch (environment.atmosphere) {
        case atmosphere_model::off:
            return "off";
        case atmosphere_model::exponential:
            return "exponential (Vallado 2013, Table 8-4)";
        case atmosphere_model::harris_priester: {
            char n[32];
            std::snprintf(n, sizeof n, "%.17g", environment.harris_priester_exponent);
            return "harris-priester (Montenbruck & Gill 2000, Table 3.8, n = " + std::string(n) + ")";
        }
        case atmosphere_model::table:
            return "table " + environment.atmosphere_table_path;
    }
    return "unknown";
}

}  // namespace swarmprop
