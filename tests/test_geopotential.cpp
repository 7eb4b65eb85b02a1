// The normalised V-W geopotential (SPEC section 8) against what it must be:
// the gradient of its own potential (central differences with a tolerance
// from their truncation and rounding), the closed-form J2 acceleration, and
// a potential summed from Legendre functions built another way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "environment/geopotential.hpp"
#include "environment/gravity_field.hpp"
#include "swarmprop/errors.hpp"

using namespace swarmprop;
using detail::geopotential;
using detail::gravity_field;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double gm = 3.986004415e14, radius = 6378136.3;

gravity_field empty_field(int degree) {
    gravity_field f;
    f.gm = gm;
    f.radius = radius;
    f.degree = degree;
    f.file_max_degree = degree;
    f.c.assign(gravity_field::index(degree + 1, 0), 0.0);
    f.s = f.c;
    return f;
}

// Every coefficient of degree 2..degree random in [-1e-6, 1e-6]: unlike
// EGM2008 (whose high degrees are ~1e-9) every term then shows in the test.
gravity_field random_field(int degree, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1e-6, 1e-6);
    gravity_field f = empty_field(degree);
    for (int n = 2; n <= degree; ++n)
        for (int m = 0; m <= n; ++m) {
            f.c[gravity_field::index(n, m)] = u(rng);
            f.s[gravity_field::index(n, m)] = m == 0 ? 0.0 : u(rng);
        }
    return f;
}

gravity_field egm2008(int degree) {
    return detail::read_gravity_field(std::filesystem::path(SWARMPROP_SOURCE_DIR) / "data" / "EGM2008_90.gfc",
                                      degree);
}

Eigen::Vector3d at(double r, double lat_deg, double lon_deg) {
    const double la = lat_deg * std::numbers::pi / 180.0, lo = lon_deg * std::numbers::pi / 180.0;
    return r * Eigen::Vector3d(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la));
}

// A bound on the size of the terms of U (|Pbar_nm| <= sqrt(2(2n + 1))): the
// scale of its rounding error.
double term_magnitude(const gravity_field& f, int degree, double r) {
    double sum = 0.0;
    for (int n = 2; n <= degree; ++n) {
        double row = 0.0;
        for (int m = 0; m <= n; ++m) row += std::abs(f.cbar(n, m)) + std::abs(f.sbar(n, m));
        sum += std::pow(radius / r, n) * std::sqrt(2.0 * (2 * n + 1)) * row;
    }
    return gm / r * sum;
}

// Compares acceleration() with the central difference of potential() along
// each axis. The difference D(h) differs from the derivative by h^2/6 U'''
// (+ O(h^4)) and by rounding, at most 2 e_U / (2h) with e_U the rounding of U;
// D(2h) - D(h) = h^2/2 U''' + O(h^4), so |D(2h) - D(h)| / 3 estimates the
// truncation of D(h), taken twice for the O(h^4) rest. e_U and the
// acceleration's own rounding: (degree + 2) rounding errors (the recursion's
// depth) of the size of their terms, 4 units each.
void check_gradient(const geopotential& g, const gravity_field& f, const Eigen::Vector3d& r) {
    const double h = 2.0;  // m
    const double e_u = 4.0 * (g.degree() + 2) * eps * term_magnitude(f, g.degree(), r.norm());
    const Eigen::Vector3d a = g.acceleration(r);
    for (int k = 0; k < 3; ++k) {
        auto diff = [&](double step) {
            Eigen::Vector3d up = r, down = r;
            up[k] += step;
            down[k] -= step;
            return (g.potential(up) - g.potential(down)) / (2.0 * step);
        };
        const double d1 = diff(h), d2 = diff(2.0 * h);
        const double truncation = 2.0 * std::abs(d2 - d1) / 3.0;
        const double rounding = e_u / h + e_u / r.norm();  // FD and the acceleration's own
        INFO("N " << g.degree() << " r " << r.transpose() << " axis " << k << " a " << a[k] << " fd " << d1
                  << " truncation " << truncation << " rounding " << rounding);
        CHECK(std::abs(a[k] - d1) <= truncation + rounding);
    }
}

std::vector<Eigen::Vector3d> test_points(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> lon(-180.0, 180.0), lat(-90.0, 90.0), rad(6.4e6, 4.2e7);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 12; ++i) pts.push_back(at(rad(rng), lat(rng), lon(rng)));
    for (double la : {89.999, -89.999, 89.9999999, 0.0}) pts.push_back(at(6.9e6, la, lon(rng)));
    pts.push_back({0.0, 0.0, 6.9e6});   // exactly at the north pole
    pts.push_back({0.0, 0.0, -7.2e6});  // and the south pole
    return pts;
}

// Pbar_nm(t) from the explicit polynomial P_n (Bonnet's recursion on
// coefficient vectors), differentiated m times, times (1 - t^2)^(m/2) and the
// normalisation with factorials: no recursion in m shared with the code.
double pbar_independent(int n, int m, double t) {
    std::vector<double> p0{1.0}, p1{0.0, 1.0};
    if (n == 0) p1 = p0;
    for (int k = 1; k < n; ++k) {  // (k + 1) P_{k+1} = (2k + 1) t P_k - k P_{k-1}
        std::vector<double> p2(k + 2, 0.0);
        for (int i = 0; i <= k; ++i) p2[i + 1] += (2 * k + 1) * p1[i] / (k + 1);
        for (int i = 0; i < k; ++i) p2[i] -= k * p0[i] / (k + 1);
        p0 = p1;
        p1 = p2;
    }
    for (int d = 0; d < m; ++d) {
        std::vector<double> dp(std::max<std::size_t>(p1.size() - 1, 1), 0.0);
        for (std::size_t i = 1; i < p1.size(); ++i) dp[i - 1] = double(i) * p1[i];
        p1 = dp;
    }
    double value = 0.0;
    for (std::size_t i = p1.size(); i-- > 0;) value = value * t + p1[i];
    double ratio = 1.0;  // (n - m)! / (n + m)!
    for (int k = n - m + 1; k <= n + m; ++k) ratio /= k;
    const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * (2 * n + 1) * ratio);
    return norm * std::pow(1.0 - t * t, 0.5 * m) * value;
}

}  // namespace

TEST_CASE("geopotential: acceleration is the gradient of the potential, poles included", "[geopotential]") {
    std::mt19937_64 rng(20);
    const auto points = test_points(rng);
    for (int degree : {2, 8, 36}) {
        const gravity_field random = random_field(degree, rng);
        const geopotential g(random, degree);
        for (const auto& r : points) check_gradient(g, random, r);
        const gravity_field model = egm2008(degree);
        const geopotential e(model, degree);
        for (const auto& r : points) check_gradient(e, model, r);
    }
}

TEST_CASE("geopotential: each term of degree <= 8 alone is the gradient of its potential", "[geopotential]") {
    const std::vector<Eigen::Vector3d> points{at(6.8e6, 37.0, -120.0), at(7.5e6, -89.99, 10.0),
                                              Eigen::Vector3d(0.0, 0.0, 6.7e6)};
    for (int n = 2; n <= 8; ++n)
        for (int m = 0; m <= n; ++m)
            for (int sine = 0; sine <= (m > 0 ? 1 : 0); ++sine) {
                gravity_field f = empty_field(8);
                (sine ? f.s : f.c)[gravity_field::index(n, m)] = 1e-6;
                const geopotential g(f, 8);
                for (const auto& r : points) check_gradient(g, f, r);
            }
}

TEST_CASE("geopotential: J2 alone gives the closed-form acceleration", "[geopotential]") {
    gravity_field f = empty_field(2);
    const double c20 = -4.84165143790815e-4;
    f.c[gravity_field::index(2, 0)] = c20;
    const double j2 = -std::sqrt(5.0) * c20;  // unnormalised: C20 = N_20 Cbar_20, N_20 = sqrt(5)
    const geopotential g(f, 2);
    std::mt19937_64 rng(2);
    for (const auto& r : test_points(rng)) {
        const double rn = r.norm(), zr2 = r.z() * r.z() / (rn * rn);
        const double k = -1.5 * j2 * gm * radius * radius / std::pow(rn, 5);
        const Eigen::Vector3d expected(k * r.x() * (1 - 5 * zr2), k * r.y() * (1 - 5 * zr2), k * r.z() * (3 - 5 * zr2));
        INFO("r " << r.transpose());
        CHECK((g.acceleration(r) - expected).norm() <= 1e-14 * expected.norm());
        const double u_expected = -j2 * gm / rn * (radius / rn) * (radius / rn) * (1.5 * zr2 - 0.5);
        CHECK(std::abs(g.potential(r) - u_expected) <= 1e-14 * std::abs(gm / rn * j2));
    }
}

TEST_CASE("geopotential: the potential equals SPEC's Legendre sum (EGM2008 to 8)", "[geopotential]") {
    const gravity_field f = egm2008(8);
    const geopotential g(f, 8);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> lon(-180.0, 180.0), lat(-89.0, 89.0), rad(6.4e6, 4.2e7);
    for (int i = 0; i < 20; ++i) {
        const double la = lat(rng), lo = lon(rng), r = rad(rng);
        const double t = std::sin(la * std::numbers::pi / 180.0), l = lo * std::numbers::pi / 180.0;
        double sum = 0.0, scale = 0.0;
        for (int n = 2; n <= 8; ++n)
            for (int m = 0; m <= n; ++m) {
                const double term = std::pow(radius / r, n) * pbar_independent(n, m, t) *
                                    (f.cbar(n, m) * std::cos(m * l) + f.sbar(n, m) * std::sin(m * l));
                sum += term;
                scale += std::abs(term);
            }
        INFO("lat " << la << " lon " << lo << " r " << r);
        CHECK(std::abs(g.potential(at(r, la, lo)) - gm / r * sum) <= 1e-12 * gm / r * scale);
    }
}

TEST_CASE("geopotential: degree 0 and 1 are no force; beyond the field's degree is refused", "[geopotential]") {
    const gravity_field f = egm2008(4);
    CHECK(geopotential(f, 0).acceleration({7e6, 0, 0}).norm() == 0.0);
    CHECK(geopotential(f, 1).potential({7e6, 0, 0}) == 0.0);
    CHECK_THROWS_AS(geopotential(f, 5), input_error);
}
