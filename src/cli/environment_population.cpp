#include "cli/environment_population.hpp"

#include <cmath>
#include <numbers>

#include "cli/scenario.hpp"
#include "cli/splitmix64.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/kepler.hpp"

namespace swarmprop::cli {

namespace {

constexpr double degree = std::numbers::pi / 180.0;
// XORed into the seed for the GEO debris (a stream of their own).
constexpr std::uint64_t geo_stream = 0x6e0de6e1ULL;

}  // namespace

study::environment_population environment_population(const environment_population_parameters& p) {
    if (p.planes < 0 || p.satellites_per_plane < 0 || p.fragments < 0 || p.geo_debris < 0)
        throw input_error("environment population: counts must not be negative");
    const bool shell = p.planes > 0 && p.satellites_per_plane > 0;
    if (!shell && p.fragments == 0 && p.geo_debris == 0) throw input_error("environment population: no objects");

    // The default scenario's generator for the shell and the fragments (its
    // area-to-mass ratios and breakup model); a one-satellite shell stands in
    // when there is none (generate_scenario needs one) and is dropped.
    scenario_parameters sp;
    sp.planes = shell ? p.planes : 1;
    sp.satellites_per_plane = shell ? p.satellites_per_plane : 1;
    sp.fragments = p.fragments;
    sp.seed = p.seed;
    const scenario leo = generate_scenario(sp);
    const std::size_t shell_count = shell ? std::size_t(p.planes) * std::size_t(p.satellites_per_plane) : 0;
    const std::size_t skip = shell ? 0 : 1;

    study::environment_population out;
    const std::size_t count = shell_count + std::size_t(p.fragments) + std::size_t(p.geo_debris);
    out.state = swarm_state(count);
    std::size_t kind_shell = 0, kind_fragments = 0, kind_geo = 0;
    if (shell) kind_shell = out.kinds.size(), out.kinds.push_back("walker-shell");
    if (p.fragments > 0) kind_fragments = out.kinds.size(), out.kinds.push_back("fragments");
    if (p.geo_debris > 0) kind_geo = out.kinds.size(), out.kinds.push_back("geo-debris");

    std::size_t lane = 0;
    const auto* cd = leo.state.data(area_mass_component::cd_area_mass);
    const auto* cr = leo.state.data(area_mass_component::cr_area_mass);
    for (std::size_t i = skip; i < leo.state.size(); ++i, ++lane) {
        out.state.set_lane(lane, leo.state.position(i), leo.state.velocity(i));
        out.state.set_area_mass(lane, cd[i], cr[i]);
        out.kind_of_lane.push_back(i < shell_count ? kind_shell : kind_fragments);
    }

    const double a = std::cbrt(constants::mu_earth * std::pow(86164.0905 / (2.0 * std::numbers::pi), 2));
    splitmix64 draw(p.seed ^ geo_stream);
    const double log_min = std::log(p.geo_area_mass_min);
    const double log_span = std::log(p.geo_area_mass_max) - log_min;
    for (int k = 0; k < p.geo_debris; ++k, ++lane) {
        const double inclination = 15.0 * degree * draw.next_open_unit();
        const double raan = 2.0 * std::numbers::pi * draw.next_open_unit();
        const double u = 2.0 * std::numbers::pi * draw.next_open_unit();
        const double area_mass = std::exp(log_min + log_span * draw.next_open_unit());
        const cartesian_state s = to_cartesian({a, 0.0, inclination, raan, 0.0, u}, constants::mu_earth);
        out.state.set_lane(lane, s.r, s.v);
        out.state.set_area_mass(lane, sp.drag_coefficient * area_mass, sp.radiation_pressure_coefficient * area_mass);
        out.kind_of_lane.push_back(kind_geo);
    }
    return out;
}

}  // namespace swarmprop::cli
