// SRP and the conical shadow (SPEC section 8, Montenbruck & Gill 2000 sec.
// 3.4.2): none in the umbra, full in sunlight, and in the penumbra and the
// annular eclipse the visible fraction of the Sun's disk that an independent
// integration of the two overlapping disks gives.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "environment/solar_radiation.hpp"
#include "swarmprop/constants.hpp"

using namespace swarmprop;

namespace {

const Eigen::Vector3d sun(constants::astronomical_unit, 0.0, 0.0);

// Visible fraction of a disk of radius a (the Sun) behind a disk of radius b
// (the Earth) whose centre is c away, both flat: along the line of centres,
// each chord perpendicular to it at u is covered over 2 min(half-chords); the
// covered area is the integral of that (midpoint rule on many points: the
// integrand is continuous, with square-root ends, so the error is ~n^-1.5).
double visible_fraction_by_integration(double a, double b, double c) {
    const double lo = std::max(-a, c - b), hi = std::min(a, c + b);
    double covered = 0.0;
    if (hi > lo) {
        const int n = 2'000'000;
        const double du = (hi - lo) / n;
        for (int i = 0; i < n; ++i) {
            const double u = lo + (i + 0.5) * du;
            const double sun_half = std::sqrt(std::max(a * a - u * u, 0.0));
            const double earth_half = std::sqrt(std::max(b * b - (u - c) * (u - c), 0.0));
            covered += 2.0 * std::min(sun_half, earth_half) * du;
        }
    }
    return 1.0 - covered / (std::numbers::pi * a * a);
}

// SPEC's a_s, b, c for an object at r.
void angles(const Eigen::Vector3d& r, double& a_s, double& b, double& c) {
    const Eigen::Vector3d to_sun = sun - r;
    a_s = std::asin(detail::sun_radius / to_sun.norm());
    b = std::asin(detail::shadow_earth_radius / r.norm());
    c = std::acos(-r.dot(to_sun) / (r.norm() * to_sun.norm()));
}

}  // namespace

TEST_CASE("SRP: zero in full shadow, the full pressure in sunlight", "[srp]") {
    const Eigen::Vector3d behind(-7e6, 0.0, 0.0);  // on the Sun line, behind the Earth
    CHECK(detail::shadow_factor(behind, sun) == 0.0);
    CHECK(detail::srp_acceleration(behind, sun, 0.02).norm() == 0.0);
    const Eigen::Vector3d lit(7e6, 0.0, 0.0);
    CHECK(detail::shadow_factor(lit, sun) == 1.0);
    const Eigen::Vector3d a = detail::srp_acceleration(lit, sun, 0.02);
    const double d = (lit - sun).norm();
    const double expected = 4.56e-6 * std::pow(constants::astronomical_unit / d, 2) * 0.02;
    CHECK(a.norm() == Approx(expected).epsilon(1e-15));
    CHECK(a.x() < 0.0);  // pushed away from the Sun
    CHECK(detail::shadow_factor({0.0, 7e6, 0.0}, sun) == 1.0);  // beside the Earth
}

TEST_CASE("SRP: the penumbra's fraction is the disks' visible area", "[srp]") {
    int penumbra_points = 0;
    for (double r : {7e6, 4.2164e7}) {
        // Around the shadow's edge: the offset from the Sun line.
        for (double y = 6.3e6; y < 6.5e6; y += 2.5e3) {
            const Eigen::Vector3d pos(-std::sqrt(r * r - y * y), y, 0.0);
            const double nu = detail::shadow_factor(pos, sun);
            if (nu == 0.0 || nu == 1.0) continue;
            double a_s, b, c;
            angles(pos, a_s, b, c);
            INFO("r " << r << " y " << y << " nu " << nu);
            CHECK(nu == Approx(visible_fraction_by_integration(a_s, b, c)).margin(1e-7));
            ++penumbra_points;
        }
    }
    CHECK(penumbra_points > 20);
}

TEST_CASE("SRP: beyond the umbra's apex, the annular eclipse", "[srp]") {
    // The umbra ends ~1.38e9 m behind the Earth; at 3e9 m on the Sun line the
    // Earth covers a central part of the Sun only.
    const Eigen::Vector3d far(-3e9, 1e6, 0.0);
    double a_s, b, c;
    angles(far, a_s, b, c);
    REQUIRE(c <= a_s - b);
    const double nu = detail::shadow_factor(far, sun);
    CHECK(nu == Approx(1.0 - b * b / (a_s * a_s)).epsilon(1e-15));
    CHECK(nu == Approx(visible_fraction_by_integration(a_s, b, c)).margin(1e-7));
}
