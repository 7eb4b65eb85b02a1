// GCRS -> ITRS (SPEC section 8): ERFA's matrix is a rotation, its third row
// is near the GCRS pole, the Earth turns about it at omega_E, UT1 = UTC from
// the leap-second table, and the node-interpolated matrix equals the direct one.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <erfa.h>

#include <cmath>
#include <numbers>

#include "environment/earth_orientation.hpp"
#include "swarmprop/constants.hpp"

using namespace swarmprop;
using detail::earth_orientation_at;

namespace {
constexpr double jd_2024 = 2460310.5;  // 2024-01-01 0h
}

TEST_CASE("earth orientation: a rotation whose pole is near the GCRS z axis", "[orientation]") {
    for (double days : {-8000.0, 0.0, 123.456, 9000.0}) {  // 2002 .. 2048
        const auto eo = earth_orientation_at(jd_2024, days);
        const Eigen::Matrix3d m = eo.gcrs_to_itrs;
        CHECK((m * m.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
        CHECK(std::abs(m.determinant() - 1.0) < 1e-14);
        CHECK(eo.pole == m.row(2).transpose());
        // Precession moves the pole 20.04"/yr (the rate in declination of the
        // general precession) from the J2000 one, nutation adds < 20" (9.2"
        // in obliquity, 17.2" sin(eps) in longitude) and the frame bias 0.02".
        const double years = std::abs(jd_2024 + days - constants::jd_j2000) / 365.25;
        const double arcsec = std::numbers::pi / (180.0 * 3600.0);
        const double angle = std::acos(eo.pole.z());
        INFO("days " << days << " pole angle " << angle / arcsec << " arcsec");
        CHECK(angle < (20.1 * years + 20.0) * arcsec);
        CHECK(angle > (20.0 * years - 20.0) * arcsec);
    }
}

TEST_CASE("earth orientation: the Earth turns about p at omega_E", "[orientation]") {
    const double dt = 1.0;  // s
    for (double days : {0.0, 77.7, 4000.25}) {
        const auto a = earth_orientation_at(jd_2024, days);
        const auto b = earth_orientation_at(jd_2024, days + dt / constants::seconds_per_day);
        // M maps ITRS(t) to ITRS(t + dt) components of a fixed vector: a
        // rotation by -omega dt about the pole (the ITRS z axis).
        const Eigen::Matrix3d m = b.gcrs_to_itrs * a.gcrs_to_itrs.transpose();
        const Eigen::Matrix3d skew = 0.5 * (m - m.transpose());
        const Eigen::Vector3d axis_angle(skew(2, 1), skew(0, 2), skew(1, 0));  // sin(theta) k
        const double rate = std::asin(axis_angle.norm()) / dt;
        INFO("days " << days << " rate " << rate);
        CHECK(std::abs(rate - detail::earth_rotation_rate) <= 1e-4 * detail::earth_rotation_rate);
        CHECK(axis_angle.normalized().z() < -1.0 + 1e-10);  // about -z_ITRS = -p
    }
}

TEST_CASE("earth orientation: UT1 = UTC from TT through the leap-second table", "[orientation]") {
    // 2024: TT - TAI = 32.184 s, TAI - UTC = 37 s.
    const auto ut1 = detail::ut1_from_tt(jd_2024, 0.25);
    CHECK(std::abs(((jd_2024 - ut1[0]) + (0.25 - ut1[1])) * 86400.0 - 69.184) < 1e-5);
    // 1999: TAI - UTC = 32 s.
    const auto old = detail::ut1_from_tt(2451179.5, 0.5);
    CHECK(std::abs(((2451179.5 - old[0]) + (0.5 - old[1])) * 86400.0 - 64.184) < 1e-5);
}

TEST_CASE("earth orientation: nodes + interpolation equal eraC2t06a at every time", "[orientation]") {
    const detail::earth_orientation_nodes nodes(jd_2024, 0.125);
    double worst = 0.0;
    for (double t = -5000.0; t < 10.0 * 86400.0; t += 1234.567) {
        const auto direct = earth_orientation_at(jd_2024, 0.125 + t / constants::seconds_per_day);
        const auto interpolated = nodes.at(t);
        worst = std::max(worst, (direct.gcrs_to_itrs - interpolated.gcrs_to_itrs).cwiseAbs().maxCoeff());
    }
    INFO("worst element difference " << worst);
    CHECK(worst < 1e-14);  // measured 5.6e-16: 4 nm at 7000 km
    CHECK(worst > 0.0);
}
