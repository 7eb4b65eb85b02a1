#include "cli/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cli/splitmix64.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/kepler.hpp"

namespace swarmprop::cli {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

std::string numbered(const char* pattern, int a, int b = 0) {
    char text[32];
    std::snprintf(text, sizeof text, pattern, a, b);
    return text;
}

// area_mass: A/m (m^2/kg); the columns get C_D A/m and C_R A/m.
void add_object(const scenario_parameters& p, scenario& out, std::size_t lane, std::string id,
                const cartesian_state& s, double area_mass) {
    out.ids.push_back(std::move(id));
    out.state.set_lane(lane, s.r, s.v);
    out.state.set_extra_acceleration(lane, Eigen::Vector3d::Zero());
    out.state.set_area_mass(lane, p.drag_coefficient * area_mass, p.radiation_pressure_coefficient * area_mass);
}

double perigee_altitude(const cartesian_state& s) {
    const kepler_elements el = to_elements(s, constants::mu_earth);
    return el.a * (1.0 - el.e) - constants::earth_mean_radius;
}

// Walker delta: plane p has RAAN 360 p / P; satellite s of plane p sits at
// argument of latitude 360 s / S + 360 F p / T (T = P S), all circular.
void add_constellation(const scenario_parameters& p, scenario& out, std::size_t& lane) {
    const int total = p.planes * p.satellites_per_plane;
    const double a = constants::earth_mean_radius + p.shell_altitude_m;
    for (int plane = 0; plane < p.planes; ++plane) {
        for (int slot = 0; slot < p.satellites_per_plane; ++slot) {
            const double u = 360.0 * slot / p.satellites_per_plane + 360.0 * p.phasing * plane / total;
            const kepler_elements el{a, 0.0, p.shell_inclination_deg * degree, 360.0 * plane / p.planes * degree,
                                     0.0, u * degree};
            add_object(p, out, lane++, numbered("const-P%02d-S%02d", plane + 1, slot + 1),
                       to_cartesian(el, constants::mu_earth), p.satellite_area_mass);
        }
    }
}

void add_debris(const scenario_parameters& p, scenario& out, std::size_t& lane) {
    const kepler_elements parent_el{constants::earth_mean_radius + p.parent_altitude_m, 0.0,
                                    p.parent_inclination_deg * degree, p.parent_raan_deg * degree, 0.0,
                                    p.parent_latitude_argument_deg * degree};
    const cartesian_state parent = to_cartesian(parent_el, constants::mu_earth);
    normal_source normal(p.seed);
    splitmix64 area_mass(p.seed ^ area_mass_stream);
    const double log_min = std::log(p.fragment_area_mass_min);
    const double log_span = std::log(p.fragment_area_mass_max) - log_min;
    // Rejection keeps the stream deterministic; the bound only guards against
    // parameters under which (almost) every draw is rejected.
    const long max_draws = 1000L * p.fragments + 1000;
    long draws = 0;
    for (int k = 0; k < p.fragments;) {
        if (++draws > max_draws) {
            throw input_error("scenario: too few fragment draws meet the perigee bound of " +
                              std::to_string(p.min_perigee_altitude_m / 1000.0) + " km");
        }
        const Eigen::Vector3d dv(normal.next(), normal.next(), normal.next());
        const Eigen::Vector3d delta_v = p.delta_v_sigma_mps * dv;
        if (delta_v.norm() > p.delta_v_max_mps) continue;
        const cartesian_state at_breakup{parent.r, parent.v + delta_v};
        if (perigee_altitude(at_breakup) < p.min_perigee_altitude_m) continue;
        // Two-body drift conserves the orbit, hence the perigee checked above.
        add_object(p, out, lane++, numbered("deb-%04d", k + 1),
                   kepler_propagate(at_breakup, constants::mu_earth, p.breakup_before_epoch_s),
                   std::exp(log_min + log_span * area_mass.next_open_unit()));
        ++k;
    }
}

}  // namespace

scenario generate_scenario(const scenario_parameters& p) {
    if (p.planes <= 0 || p.satellites_per_plane <= 0 || p.fragments < 0) {
        throw input_error("scenario: plane, satellite and fragment counts must be positive");
    }
    scenario out;
    const std::size_t count = std::size_t(p.planes) * std::size_t(p.satellites_per_plane) + std::size_t(p.fragments);
    out.state = swarm_state(count);
    out.ids.reserve(count);
    std::size_t lane = 0;
    add_constellation(p, out, lane);
    add_debris(p, out, lane);
    return out;
}

}  // namespace swarmprop::cli
