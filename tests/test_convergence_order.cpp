// Measured order of convergence of every method on the exact two-body problem
// (bodies = earth only), against kepler_propagate as the analytic reference.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "convergence.hpp"
#include "population.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

// Position error after 1.37 revolutions of an e = 0.05 orbit with n equal steps.
// Not a whole number of revolutions: after exactly one period, error terms that
// are derivatives of periodic functions cancel and can fake a higher order.
double one_orbit_error(method_id m, int n) {
    const kepler_elements el{9000e3, 0.05, 0.9, 0.3, 1.1, 0.4};
    test::two_body_case c = test::two_body(el, m);
    const double duration = 1.37 * c.period;
    propagator(c.options).propagate(c.state, 0.0, duration, duration / n);
    const cartesian_state exact = kepler_propagate(c.initial, constants::mu_earth, duration);
    return (c.state.position(0) - exact.r).norm() / el.a;
}

// Rounding leaves a floor of ~1e-14..1e-13 here (measured), growing slowly
// with the number of steps n, so points below max(3e-13, 1e-16 n) are not
// used. The smallest steps are used because high orders approach their
// asymptotic rate late (DOPRI5's small fifth-order error constant is overtaken
// by the sixth-order term down to errors of ~1e-9).
double measured_order(method_id m) {
    return test::measured_order([m](int n) { return one_orbit_error(m, n); },
                                [](int n) { return std::max(3e-13, 1e-16 * n); });
}

}  // namespace

TEST_CASE("every method converges with its nominal order on the two-body problem", "[convergence][slow]") {
    for (const method_info& m : method_registry()) {
        DYNAMIC_SECTION(m.name) {
            const double p = measured_order(m.id);
            INFO(m.name << ": measured order " << p << ", nominal " << m.order);
            CHECK(std::abs(p - m.order) < 0.3);
        }
    }
}
