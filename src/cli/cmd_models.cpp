// `swarmprop models`: the gravity models `propagate --geopotential` can use
// and the atmospheres of `--atmosphere`, with their sources.
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/text_table.hpp"
#include "swarmprop/atmosphere.hpp"
#include "swarmprop/environment.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::cli {

namespace {

std::string shown(double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%.10g", x);
    return text;
}

}  // namespace

int run_models(arguments args) {
    const std::span<const option_spec> no_options{};
    const parsed_options options = parse_options(args, no_options);
    if (options.help_requested()) {
        std::fputs(format_help("swarmprop models",
                               "Lists the gravity model `propagate --geopotential N` reads when no\n"
                               "--gravity-model FILE is given (the shipped EGM2008 to degree 90): its file,\n"
                               "GM, reference radius and highest degree. N may be at most that degree (and\n"
                               "120). A missing or malformed file is reported, exit status 2.\n"
                               "Then the atmospheres `propagate --atmosphere NAME` knows, with their sources\n"
                               "(any other NAME is a table file h0_km,rho0_kg_m3,H_km, SPEC section 8).",
                               no_options)
                       .c_str(),
                   stdout);
        return 0;
    }
    const gravity_model_info info = read_gravity_model_info(default_gravity_model_path());
    text_table table({"model", "GM (m^3/s^2)", "radius (m)", "max degree", "file"});
    table.add_row({"default", shown(info.gm), shown(info.radius), std::to_string(info.max_degree), info.path});
    std::fputs(table.render().c_str(), stdout);
    std::fputs("\n", stdout);
    text_table atmospheres({"atmosphere", "heights", "source"});
    for (const atmosphere_info& a : builtin_atmospheres()) atmospheres.add_row({a.name, a.range, a.source});
    atmospheres.add_row({"FILE", "its rows", "a table h0_km,rho0_kg_m3,H_km (SPEC section 8)"});
    std::fputs(atmospheres.render().c_str(), stdout);
    return 0;
}

}  // namespace swarmprop::cli
