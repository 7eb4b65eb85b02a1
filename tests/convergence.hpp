// Measured order of convergence from errors at a sequence of step counts
// (shared by the orbit and the attitude convergence tests).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmprop::test {

struct error_point {
    double h;
    double error;
};

// Least-squares slope of log(error) against log(h).
inline double log_log_slope(const std::vector<error_point>& pts) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& p : pts) {
        const double x = std::log(p.h), y = std::log(p.error);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const double k = double(pts.size());
    return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// error_of(n): the error with n steps. Steps n = n0 2^(k/2), k = 0, 1, ...,
// until the error falls below floor_of(n) (rounding) or n exceeds max_n; the
// order is the slope over the last three points above the floor, which must
// be in the asymptotic range (error < 1e-3).
template <class ErrorOf, class FloorOf>
double measured_order(ErrorOf error_of, FloorOf floor_of, int n0 = 8, int max_n = 1 << 20) {
    std::vector<error_point> pts;
    for (int k = 0; k <= 60; ++k) {
        const int n = int(std::lround(n0 * std::pow(2.0, k / 2.0)));
        if (n > max_n) break;
        const double err = error_of(n);
        if (err < floor_of(n)) break;
        pts.push_back({1.0 / n, err});
    }
    INFO("points above the rounding floor: " << pts.size());
    REQUIRE(pts.size() >= 3);
    pts.erase(pts.begin(), pts.end() - 3);
    INFO("smallest error used: " << pts.back().error);
    CHECK(pts.back().error < 1e-3);
    return log_log_slope(pts);
}

}  // namespace swarmprop::test
