// TEME -> GCRS: UTC -> TT from the leap-second table, a rotation that round
// trips, and agreement with an independent ERFA path (IAU 2006/2000A,
// CIO-based, through the pseudo-Earth-fixed frame that defines TEME) to the
// IAU 1980 vs 2006 model difference.
#include <catch2/catch.hpp>

#include <erfa.h>

#include <algorithm>
#include <cmath>

#include "elsets/teme.hpp"

using namespace swarmprop::detail;

namespace {

constexpr double arcsec = 3.14159265358979323846 / (180.0 * 3600.0);

// Rotation angle of a^T b (radians).
double angle_between(const matrix3& a, const matrix3& b) {
    double trace = 0.0;
    for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) trace += a[k][i] * b[k][i];
    }
    return std::acos(std::min(1.0, (trace - 1.0) / 2.0));
}

// TEME is SGP4's frame in which the Greenwich meridian is at GMST (IAU 1982)
// from the x axis: r_PEF = Rz(GMST82) r_TEME. The IAU 2006/2000A CIO chain
// gives r_TIRS = Rz(ERA) C2I r_GCRS, and PEF = TIRS (no polar motion in
// either), so r_GCRS = C2I^T Rz(GMST82 - ERA) r_TEME. UT1 = UTC here: both
// angles carry it, and only their difference (precession in RA) remains.
matrix3 independent_teme_to_gcrs(double utc1, double utc2) {
    double tai1, tai2, tt1, tt2;
    eraUtctai(utc1, utc2, &tai1, &tai2);
    eraTaitt(tai1, tai2, &tt1, &tt2);
    double c2i[3][3];
    eraC2i06a(tt1, tt2, c2i);
    double spin[3][3];
    eraIr(spin);
    eraRz(eraGmst82(utc1, utc2) - eraEra00(utc1, utc2), spin);
    double i2c[3][3], m[3][3];
    eraTr(c2i, i2c);
    eraRxr(i2c, spin, m);
    matrix3 out{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out[i][j] = m[i][j];
    }
    return out;
}

}  // namespace

TEST_CASE("teme: UTC -> TT through ERFA's leap seconds", "[teme]") {
    double utc1, utc2, tt1, tt2;
    // 2004-04-06 07:51:28.386009 UTC (Vallado 2013, example 3-15): 32 leap
    // seconds, TT - UTC = 64.184 s.
    REQUIRE(eraDtf2d("UTC", 2004, 4, 6, 7, 51, 28.386009, &utc1, &utc2) == 0);
    REQUIRE(utc_to_tt(utc1, utc2, tt1, tt2));
    CHECK(((tt1 - utc1) + (tt2 - utc2)) * 86400.0 == Approx(64.184).margin(1e-6));
    // 2017 onwards: 37 leap seconds.
    REQUIRE(eraDtf2d("UTC", 2024, 1, 1, 0, 0, 0.0, &utc1, &utc2) == 0);
    REQUIRE(utc_to_tt(utc1, utc2, tt1, tt2));
    CHECK(((tt1 - utc1) + (tt2 - utc2)) * 86400.0 == Approx(69.184).margin(1e-6));
    // Before 1960 UTC did not exist and after the table's last entry (ERFA's
    // build) leap seconds are unknown: converted, but flagged dubious.
    bool dubious = false;
    REQUIRE(utc_to_tt(2400000.5, 0.0, tt1, tt2, &dubious));  // 1858
    CHECK(dubious);
    REQUIRE(utc_to_tt(2460310.5, 0.0, tt1, tt2, &dubious));  // 2024
    CHECK_FALSE(dubious);
    CHECK_FALSE(utc_to_tt(-1.0e9, 0.0, tt1, tt2));  // outside the calendar ERFA converts: refused
}

TEST_CASE("teme: the rotation round trips and is orthonormal", "[teme]") {
    const matrix3 m = teme_to_gcrs_matrix(2451545.0, 1500.25);
    const vector3 r{5094.18016210, 6127.64465950, 6380.34453270};
    const vector3 back = rotate_transposed(m, rotate(m, r));
    for (int i = 0; i < 3; ++i) CHECK(std::abs(back[i] - r[i]) < 1e-10);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            double dot = 0.0;
            for (int k = 0; k < 3; ++k) dot += m[i][k] * m[j][k];
            CHECK(std::abs(dot - (i == j ? 1.0 : 0.0)) < 1e-15);
        }
    }
    const gcrs_state s = teme_to_gcrs(r, {-4.746131487, 0.785818041, 5.531931288}, 2453101.5, 0.32741187);
    REQUIRE(s.ok);
    CHECK(std::hypot(s.r[0], s.r[1], s.r[2]) == Approx(std::hypot(r[0], r[1], r[2])).epsilon(1e-14));
}

TEST_CASE("teme: agrees with the IAU 2006/2000A path to the model difference", "[teme]") {
    // Dates spread over 1990..2040; at each, the equation of the equinoxes is
    // large enough that getting its sign wrong (2 eqeq) or leaving it out
    // would exceed the 0.1" allowed, and precession (50"/yr) is far larger.
    for (const int year : {1990, 2004, 2017, 2026, 2040}) {
        double utc1, utc2, tt1, tt2;
        REQUIRE(eraDtf2d("UTC", year, 4, 6, 7, 51, 28.0, &utc1, &utc2) >= 0);  // 2040: dubious, 1
        REQUIRE(utc_to_tt(utc1, utc2, tt1, tt2));
        const matrix3 ours = teme_to_gcrs_matrix(tt1, tt2);
        const double difference = angle_between(ours, independent_teme_to_gcrs(utc1, utc2));
        INFO(year << ": " << difference / arcsec << " arcsec, eqeq " << eraEqeq94(tt1, tt2) / arcsec << " arcsec");
        CHECK(difference < 0.1 * arcsec);
        CHECK(std::abs(eraEqeq94(tt1, tt2)) > 1.0 * arcsec);
    }
}
