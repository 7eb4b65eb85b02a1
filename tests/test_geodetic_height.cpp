// The fast geodetic height (Bowring) against ERFA's exact eraGc2gd: SPEC
// section 8 asks for 1 m from 0 to 40,000 km, poles included.
#include <catch2/catch.hpp>

#include <erfa.h>
#include <erfam.h>

#include <cmath>
#include <numbers>
#include <random>

#include "environment/geodetic_height.hpp"

using namespace swarmprop;

namespace {

double erfa_height(const Eigen::Vector3d& r) {
    double xyz[3] = {r.x(), r.y(), r.z()}, elong = 0, phi = 0, height = 0;
    REQUIRE(eraGc2gd(ERFA_WGS84, xyz, &elong, &phi, &height) == 0);
    return height;
}

// The point at geodetic latitude lat, longitude lon, height h (eraGd2gc).
Eigen::Vector3d geodetic_point(double lat, double lon, double h) {
    double xyz[3];
    REQUIRE(eraGd2gc(ERFA_WGS84, lon, lat, h, xyz) == 0);
    return {xyz[0], xyz[1], xyz[2]};
}

}  // namespace

TEST_CASE("geodetic height agrees with eraGc2gd from 0 to 40,000 km", "[height]") {
    std::mt19937_64 rng(84);
    std::uniform_real_distribution<double> lat(-std::numbers::pi / 2, std::numbers::pi / 2),
        lon(-std::numbers::pi, std::numbers::pi), logh(0.0, std::log(4e7));
    double worst = 0.0;
    auto check = [&](const Eigen::Vector3d& r) {
        const double e = erfa_height(r), f = detail::geodetic_height(r);
        worst = std::max(worst, std::abs(e - f));
        INFO("r " << r.transpose() << " erfa " << e << " fast " << f);
        CHECK(std::abs(e - f) < 1.0);
    };
    for (int i = 0; i < 20000; ++i) check(geodetic_point(lat(rng), lon(rng), std::exp(logh(rng)) - 1.0));
    for (double h : {0.0, 1.0, 1e5, 5e5, 2e6, 3.6e7, 4e7})
        for (double la : {-90.0, -89.9999, -45.0, 0.0, 1e-9, 30.0, 89.99999, 90.0})
            check(geodetic_point(la * std::numbers::pi / 180.0, 0.7, h));
    check({0.0, 0.0, 6356752.314245 + 400e3});  // exactly on the axis
    check({0.0, 0.0, -6356752.314245 - 4e7});
    INFO("worst difference " << worst << " m");
    CHECK(worst < 1e-6);  // what it measures, ~1e-8 m: far inside the SPEC's 1 m
}
