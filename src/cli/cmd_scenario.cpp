// `swarmprop scenario`: writes the default scenario file.
#include <cstdio>
#include <string>

#include "cli/cli_error.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/output_check.hpp"
#include "cli/scenario.hpp"
#include "cli/values.hpp"
#include "swarmprop/io.hpp"

namespace swarmprop::cli {

namespace {

constexpr option_spec scenario_options[] = {
    {"output", "FILE", "where to write the objects (CSV, replaced atomically)", true},
    {"seed", "N", "seed of the debris delta-v draws, 0 .. 2^64-1 (default 20240601)"},
};

}  // namespace

int run_scenario(arguments args) {
    const parsed_options options = parse_options(args, scenario_options);
    if (options.help_requested()) {
        std::fputs(format_help("swarmprop scenario --output FILE [--seed N]",
                               "Writes the default scenario, reproducibly for a given seed:\n"
                               "  - a Walker-delta shell 53 deg: 1584/72/1 (72 planes x 22 satellites, phasing 1)\n"
                               "    on circular orbits 550 km above the mean Earth radius, ids const-PNN-SNN;\n"
                               "  - 2000 fragments (ids deb-NNNN) of a breakup 3 h before the epoch of a parent\n"
                               "    on a circular 800 km, 98.6 deg sun-synchronous orbit, with isotropic\n"
                               "    delta-v (normal components, sigma 20 m/s, |dv| <= 150 m/s) and perigees\n"
                               "    above 200 km, drifted to the epoch on two-body orbits;\n"
                               "  - columns cd_area_mass, cr_area_mass (C_D A/m, C_R A/m; C_D 2.2, C_R 1.3):\n"
                               "    A/m 0.015 m^2/kg for the satellites, log-uniform 0.02 .. 0.1 for the\n"
                               "    fragments (sources: README, \"Default scenario\").\n"
                               "Geocentric ICRF/J2000-equator axes, m and m/s, at the epoch given to\n"
                               "`propagate --epoch` (J2000.0 by default).",
                               scenario_options)
                       .c_str(),
                   stdout);
        return exit_ok;
    }
    scenario_parameters parameters;
    if (const auto seed = options.value("seed")) parameters.seed = unsigned_integer(*seed, "seed");
    const std::filesystem::path output = *options.value("output");
    check_output_path(output, "output");

    const scenario generated = generate_scenario(parameters);
    write_objects_csv(output, generated.ids, generated.state);
    const std::size_t satellites = std::size_t(parameters.planes) * std::size_t(parameters.satellites_per_plane);
    std::printf("wrote %zu objects (%zu constellation satellites, %d debris fragments, seed %llu) to %s\n",
                generated.ids.size(), satellites, parameters.fragments,
                static_cast<unsigned long long>(parameters.seed), output.string().c_str());
    return exit_ok;
}

}  // namespace swarmprop::cli
