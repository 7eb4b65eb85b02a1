#include "study/technote_orbit.hpp"

#include <cmath>
#include <numbers>

#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/kepler.hpp"

namespace swarmprop::study {

namespace {

// Fractional part of k * alpha: the additive recurrence of Weyl/Kronecker,
// evenly spread over [0, 1) for irrational alpha.
double recurrence(std::size_t k, double alpha) {
    const double x = double(k) * alpha;
    return x - std::floor(x);
}

}  // namespace

swarm_state technote_population(std::size_t lanes) {
    if (lanes == 0) throw input_error("technote_population: the population needs at least one lane");
    const double two_pi = 2.0 * std::numbers::pi;
    swarm_state state(lanes);
    for (std::size_t k = 0; k < lanes; ++k) {
        kepler_elements el{technote_sma, technote_eccentricity, technote_inclination_deg * std::numbers::pi / 180.0,
                           0.0, 0.0, 0.0};
        if (k > 0) {
            const double u = (double(k) - 0.5) / double(lanes - 1);
            el.i = std::acos(1.0 - 2.0 * u);
            el.raan = two_pi * recurrence(k, std::numbers::phi - 1.0);
            el.argp = two_pi * recurrence(k, std::numbers::sqrt2 - 1.0);
            el.nu = two_pi * recurrence(k, std::numbers::sqrt3 - 1.0);
        }
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        state.set_lane(k, c.r, c.v);
    }
    return state;
}

}  // namespace swarmprop::study
