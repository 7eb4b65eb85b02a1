// The geopotential in the propagation, end to end (issue 20, phase 1): the
// secular J2 rates of a LEO orbit against first-order theory, the
// conservation of energy and of the polar angular momentum in a zonal field,
// and degree 0 giving exactly the point-mass bits.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "environment/earth_orientation.hpp"
#include "environment/geopotential.hpp"
#include "environment/gravity_field.hpp"
#include "population.hpp"
#include "scratch_files.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double pi = std::numbers::pi;
// EGM2008's GM, R and normalised zonal coefficients Cbar_20, Cbar_30, Cbar_40.
constexpr double field_gm = 3.986004415e14, field_radius = 6378136.3;
constexpr double c20 = -4.84165143790815e-04, c30 = 9.57161207093473e-07, c40 = 5.39965866638991e-07;

// A .gfc file of the zonal terms given (degree 2 .. max), nothing else.
std::string zonal_field_file(const std::string& name, const std::vector<double>& zonals) {
    const auto dir = test::fresh_scratch_dir("geopotential_orbits", name);
    const int max_degree = int(zonals.size()) + 1;
    std::string text = "begin_of_head\nmodelname test_zonal\nearth_gravity_constant 3.986004415E+14\n"
                       "radius 6378136.3\nmax_degree " + std::to_string(max_degree) +
                       "\nnorm fully_normalized\nend_of_head\n";
    char line[128];
    for (std::size_t k = 0; k < zonals.size(); ++k) {
        std::snprintf(line, sizeof line, "gfc %d 0 %.15e 0.0\n", int(k) + 2, zonals[k]);
        text += line;
    }
    const auto path = dir / (name + ".gfc");
    test::write_file_bytes(path, text);
    return path.string();
}

propagator_options geopotential_options(method_id method, const std::string& file, int degree) {
    propagator_options opt;
    opt.method = method;
    opt.forces.moon = opt.forces.sun = false;
    opt.threads = 1;
    opt.stabilise = stabilise_mode::off;
    opt.environment.geopotential_degree = degree;
    opt.environment.gravity_model_path = file;
    return opt;
}

// Least-squares slope of y(t).
double slope(const std::vector<double>& t, const std::vector<double>& y) {
    double mt = 0.0, my = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        mt += t[i];
        my += y[i];
    }
    mt /= double(t.size());
    my /= double(t.size());
    double sty = 0.0, stt = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        sty += (t[i] - mt) * (y[i] - my);
        stt += (t[i] - mt) * (t[i] - mt);
    }
    return sty / stt;
}

// Adds the multiple of 2 pi to `angle` that puts it nearest `previous`.
double unwrapped(double angle, double previous) {
    return angle + 2.0 * pi * std::nearbyint((previous - angle) / (2.0 * pi));
}

}  // namespace

TEST_CASE("J2 node and perigee rates match first-order theory", "[geopotential][slow]") {
    // a = 7000 km, e = 0.01, i = 50 deg; J2 alone (Cbar_20 of EGM2008), RK4
    // at 30 s for 10 days; node and argument of perigee of the osculating
    // elements sampled every 300 s, rates by a linear fit (the short-period
    // terms, ~1e-3 rad in the node and ~0.1 rad in the perigee at e = 0.01,
    // average out over 150 revolutions: their effect on the slope is
    // O(amplitude x period / duration^2), below 1e-12 rad/s).
    const std::string file = zonal_field_file("j2", {c20});
    const propagator prop(geopotential_options(method_id::rk4, file, 2));
    swarm_state state(1);
    const cartesian_state s0 = to_cartesian({7000e3, 0.01, 50.0 * pi / 180.0, 0.3, 0.5, 0.0}, constants::mu_earth);
    state.set_lane(0, s0.r, s0.v);
    const double step = 30.0, duration = 10.0 * 86400.0;
    const std::size_t steps = grid_steps(duration, step), every = 10;
    std::vector<double> t, node, perigee, a, e, inc;
    for (std::size_t k = 0; k <= steps; k += every) {
        if (k > 0) prop.propagate_steps(state, 0.0, duration, step, k - every, k);
        const kepler_elements el = to_elements({state.position(0), state.velocity(0)}, constants::mu_earth);
        t.push_back(double(k) * step);
        node.push_back(node.empty() ? el.raan : unwrapped(el.raan, node.back()));
        perigee.push_back(perigee.empty() ? el.argp : unwrapped(el.argp, perigee.back()));
        a.push_back(el.a);
        e.push_back(el.e);
        inc.push_back(el.i);
    }
    REQUIRE(state.status(0) == lane_status::ok);
    // First-order secular rates with the mean elements (the time averages of
    // the osculating ones): Vallado (2013), "Fundamentals of Astrodynamics
    // and Applications", 4th ed., eqs. 9-41 and 9-42:
    //   dOmega/dt = -(3/2) n J2 (R/p)^2 cos i,
    //   domega/dt = (3/4) n J2 (R/p)^2 (4 - 5 sin^2 i),  p = a (1 - e^2).
    auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (const double x : v) s += x;
        return s / double(v.size());
    };
    const double am = mean(a), em = mean(e), im = mean(inc);
    const double j2 = -c20 * std::sqrt(5.0);
    const double n = std::sqrt(constants::mu_earth / (am * am * am));
    const double p = am * (1.0 - em * em);
    const double k = n * j2 * (field_radius / p) * (field_radius / p);
    const double node_rate = -1.5 * k * std::cos(im);
    const double perigee_rate = 0.75 * k * (4.0 - 5.0 * std::sin(im) * std::sin(im));
    const double node_fit = slope(t, node), perigee_fit = slope(t, perigee);
    WARN("node rate " << node_fit << " rad/s vs theory " << node_rate << " (ratio " << node_fit / node_rate
                      << "); perigee rate " << perigee_fit << " vs " << perigee_rate << " (ratio "
                      << perigee_fit / perigee_rate << ")");
    CHECK(std::abs(node_fit / node_rate - 1.0) < 0.01);
    CHECK(std::abs(perigee_fit / perigee_rate - 1.0) < 0.01);
}

TEST_CASE("a zonal field conserves energy and polar angular momentum with SY4 and SY6",
          "[geopotential][slow]") {
    // J2, J3, J4: the potential is symmetric about the Earth's pole p, so in
    // the inertial frame E = v^2/2 - mu/r - U(r) and h.p are constants of the
    // motion but for the pole's own motion (precession, ~6.7e-7 rad per day,
    // and nutation): d(h.p)/dt = h.dp/dt exactly, so |h.p - h0.p0| is
    // bounded by |h| times the pole's path, ~|h| |p(t) - p(0)| (checked with
    // a factor 1.5 for nutation's wiggles); U changes by ~J2 times the pole's
    // angle, ~1e-9 of E per day. U from the scalar reference at the ITRS
    // position. 3 days at 30 s; a symplectic method keeps the error bounded:
    // no drift, the error in the last day no larger than twice the first
    // day's plus the pole's share.
    const std::string file = zonal_field_file("zonal", {c20, c30, c40});
    const detail::gravity_field field = detail::read_gravity_field(file, 4);
    const detail::geopotential reference(field, 4);
    propagator_options base = geopotential_options(method_id::sy4, file, 4);
    const detail::earth_orientation_nodes orientation(base.forces.epoch_jd_tt1, base.forces.epoch_jd_tt2);
    for (const method_id method : {method_id::sy4, method_id::sy6}) {
        base.method = method;
        const propagator prop(base);
        swarm_state state(1);
        const cartesian_state s0 =
            to_cartesian({7000e3, 0.01, 50.0 * pi / 180.0, 0.3, 0.5, 0.0}, constants::mu_earth);
        state.set_lane(0, s0.r, s0.v);
        const double step = 30.0, duration = 3.0 * 86400.0;
        const std::size_t steps = grid_steps(duration, step), every = 20;
        auto invariants = [&](double t) {
            const Eigen::Vector3d r = state.position(0), v = state.velocity(0);
            const detail::earth_orientation eo = orientation.at(t);
            const double u = reference.potential(eo.gcrs_to_itrs * r);
            const double energy = 0.5 * v.squaredNorm() - constants::mu_earth / r.norm() - u;
            return std::pair{energy, r.cross(v).dot(eo.pole)};
        };
        const auto [e0, h0] = invariants(0.0);
        const Eigen::Vector3d p0 = orientation.at(0.0).pole;
        const double h_norm = state.position(0).cross(state.velocity(0)).norm();
        double first_day = 0.0, last_day = 0.0, worst_h = 0.0, worst_h_bound = 0.0;
        for (std::size_t k = every; k <= steps; k += every) {
            prop.propagate_steps(state, 0.0, duration, step, k - every, k);
            const double t = double(k) * step;
            const auto [e1, h1] = invariants(t);
            const double de = std::abs((e1 - e0) / e0);
            if (t <= 86400.0) first_day = std::max(first_day, de);
            if (t > 2.0 * 86400.0) last_day = std::max(last_day, de);
            const double pole_path = (orientation.at(t).pole - p0).norm();
            const double dh = std::abs(h1 - h0) / h_norm;
            worst_h = std::max(worst_h, dh);
            worst_h_bound = std::max(worst_h_bound, dh / (1.5 * pole_path + 1e-12));
        }
        WARN(swarmprop::method(method).name << ": relative energy error, day 1 max " << first_day << ", day 3 max "
                                 << last_day << "; |h.p - h0.p0| / |h| max " << worst_h
                                 << ", its ratio to 1.5 x the pole's motion max " << worst_h_bound);
        CHECK(last_day < 3e-8);
        CHECK(last_day <= 2.0 * first_day + 3e-9);
        CHECK(worst_h_bound <= 1.0);
    }
}

TEST_CASE("geopotential degree 0 or 1 gives the point-mass bits", "[geopotential]") {
    for (const bool bodies : {false, true}) {
        for (const method_id method : {method_id::rk4, method_id::sy4, method_id::rk8}) {
            propagator_options plain;
            plain.method = method;
            plain.threads = 1;
            plain.forces.moon = plain.forces.sun = bodies;
            swarm_state a = test::mixed_population(67);
            propagator(plain).propagate(a, 100.0, 5000.0, 60.0);
            for (const int degree : {0, 1}) {
                propagator_options zero = plain;
                zero.environment.geopotential_degree = degree;
                zero.environment.gravity_model_path = "/nonexistent/not-read.gfc";
                // A geopotential run first on this thread: its stage data
                // must not leak into the next run's.
                {
                    propagator_options on = plain;
                    on.environment.geopotential_degree = 4;
                    swarm_state c = test::mixed_population(67);
                    propagator(on).propagate(c, 100.0, 600.0, 60.0);
                }
                swarm_state b = test::mixed_population(67);
                propagator(zero).propagate(b, 100.0, 5000.0, 60.0);
                INFO("method " << swarmprop::method(method).name << ", bodies " << bodies << ", degree " << degree);
                for (int c = 0; c < 6; ++c) {
                    const auto comp = static_cast<component>(c);
                    CHECK(std::memcmp(a.data(comp), b.data(comp), sizeof(double) * a.size()) == 0);
                }
            }
        }
    }
}

TEST_CASE("propagator refuses a bad geopotential", "[geopotential]") {
    propagator_options opt;
    opt.environment.geopotential_degree = -1;
    CHECK_THROWS_WITH(propagator(opt), Catch::Contains("geopotential_degree = -1"));
    opt.environment.geopotential_degree = 121;
    CHECK_THROWS_WITH(propagator(opt), Catch::Contains("above the kernels' 120"));
    opt.environment.geopotential_degree = 91;  // the shipped file has 90
    CHECK_THROWS_WITH(propagator(opt), Catch::Contains("max_degree is 90"));
    opt.environment.geopotential_degree = 4;
    opt.environment.gravity_model_path = "/nonexistent/x.gfc";
    CHECK_THROWS_WITH(propagator(opt), Catch::Contains("/nonexistent/x.gfc"));
}

TEST_CASE("the geopotential changes a LEO orbit by the expected amount", "[geopotential]") {
    // One revolution of a 7000 km orbit with EGM2008 8x8 against the point
    // mass: J2 moves the satellite by kilometres (node, perigee and the
    // in-track drift), the other terms by far less. Also: Cowell and Encke
    // (stabilise always) agree with the geopotential on.
    propagator_options plain;
    plain.method = method_id::rk8;
    plain.threads = 1;
    plain.forces.moon = plain.forces.sun = false;
    plain.stabilise = stabilise_mode::off;
    propagator_options geo = plain;
    geo.environment.geopotential_degree = 8;
    propagator_options encke = geo;
    encke.stabilise = stabilise_mode::always;
    const cartesian_state s0 = to_cartesian({7000e3, 0.01, 50.0 * pi / 180.0, 0.3, 0.5, 0.0}, constants::mu_earth);
    swarm_state a(1), b(1), c(1);
    a.set_lane(0, s0.r, s0.v);
    b.set_lane(0, s0.r, s0.v);
    c.set_lane(0, s0.r, s0.v);
    const double period = 2.0 * pi * std::sqrt(std::pow(7000e3, 3) / constants::mu_earth);
    propagator(plain).propagate(a, 0.0, period, 10.0);
    propagator(geo).propagate(b, 0.0, period, 10.0);
    propagator(encke).propagate(c, 0.0, period, 10.0);
    const double moved = (a.position(0) - b.position(0)).norm();
    WARN("EGM2008 8x8 vs point mass after one revolution: " << moved << " m; Encke vs Cowell "
                                                            << (b.position(0) - c.position(0)).norm() << " m");
    CHECK(moved > 1e3);
    CHECK(moved < 1e5);
    CHECK((b.position(0) - c.position(0)).norm() < 1e-3);
}
