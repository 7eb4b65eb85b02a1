// When a two-body conic first comes down to a sphere: the impact event inside
// a step (kernels/kernel_api.hpp, surface_crossing_time). The kernels detect
// that a lane's step crosses the surface (its stage samples, or its conic's
// periapsis); this gives the time. Scalar and libm: it runs for a handful of
// lanes, and each lane's arguments are the same on every ISA.
//
// Classical anomalies, with r0 > R > q (q the periapsis radius) and
// sigma = r0.v0 / sqrt(mu |a|):
//   ellipse (alpha = 1/a > 0):  e cos E = 1 - r alpha, e sin E = sigma, M = E - e sin E,
//   hyperbola (alpha < 0):     e cosh H = 1 - r alpha, e sinh H = sigma, M = e sinh H - H,
// (Battin 1999, secs. 4.2-4.4), which hold for the rectilinear orbits too
// (e = 1, no angular momentum: an object released at rest). The inbound
// crossing is at E = -E_R (H = -H_R) with e cos E_R = 1 - R alpha, and the
// time to it follows from the difference of mean anomalies, written with the
// sines directly so that nothing cancels. Near-parabolic conics take
// Barker's equation (Battin 1999, sec. 4.3) with the parabola's periapsis.
#include <cmath>
#include <limits>
#include <numbers>

#include "kernel_api.hpp"

namespace swarmprop::kernels {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// |alpha| r0 below this: a parabola (the time's relative error is of this
// order, the elliptic and hyperbolic forms lose more to cancellation there).
constexpr double parabolic_limit = 1e-9;

// Forward in time (h > 0), r0 > radius.
double forward_crossing(const double (&r)[3], const double (&v)[3], double mu, double radius, double h) {
    const double r0 = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const double rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
    const double hx = r[1] * v[2] - r[2] * v[1], hy = r[2] * v[0] - r[0] * v[2],
                 hz = r[0] * v[1] - r[1] * v[0];
    const double p = (hx * hx + hy * hy + hz * hz) / mu;  // semi-latus rectum
    const double alpha = 2.0 / r0 - v2 / mu;
    const double e2 = std::fmax(0.0, 1.0 - p * alpha);
    const double e = std::sqrt(e2);
    const double q = p / (1.0 + e);
    if (q >= radius) return nan;
    const double one_minus_alpha_r = 1.0 - radius * alpha;  // e cos E_R, e cosh H_R
    double dt = nan;
    if (std::fabs(alpha) * r0 < parabolic_limit) {
        if (rv >= 0.0) return nan;  // outbound on an open orbit: never back
        if (p == 0.0) {
            // Radial fall at escape speed: r^(3/2) = r0^(3/2) - (3/2) sqrt(2 mu) t.
            dt = (r0 * std::sqrt(r0) - radius * std::sqrt(radius)) / (1.5 * std::sqrt(2.0 * mu));
        } else {
            // t - T = sqrt(p^3 / mu) (D + D^3 / 3) / 2, D = tan(nu / 2), r = q (1 + D^2).
            const double d0 = -std::sqrt(r0 / q - 1.0), d1 = -std::sqrt(radius / q - 1.0);
            dt = 0.5 * std::sqrt(p * p * p / mu) * ((d1 - d0) + (d1 * d1 * d1 - d0 * d0 * d0) / 3.0);
        }
    } else if (alpha > 0.0) {
        const double sqrt_mu_a = std::sqrt(mu / alpha);
        const double e_sin0 = rv / sqrt_mu_a;
        const double e_cos0 = 1.0 - r0 * alpha;
        const double e0 = std::atan2(e_sin0, e_cos0);                         // (-pi, pi]
        const double e_r = std::acos(std::fmin(1.0, one_minus_alpha_r / e));  // [0, pi]
        // Next E = -E_R (mod 2 pi) ahead of E0; r0 > R puts E0 outside [-E_R, E_R].
        double d_e = -e_r - e0;
        if (d_e < 0.0) d_e += 2.0 * std::numbers::pi;
        const double e_sin1 = -std::sqrt(std::fmax(0.0, e2 - one_minus_alpha_r * one_minus_alpha_r));
        const double d_m = d_e - (e_sin1 - e_sin0);
        dt = d_m / std::sqrt(mu * alpha * alpha * alpha);
    } else {
        if (rv >= 0.0) return nan;
        const double sqrt_mu_a = std::sqrt(-mu / alpha);
        const double e_sinh0 = rv / sqrt_mu_a;  // < 0
        const double h0 = std::asinh(e_sinh0 / e);
        const double h_r = std::acosh(std::fmax(1.0, one_minus_alpha_r / e));
        const double e_sinh1 = -std::sqrt(std::fmax(0.0, one_minus_alpha_r * one_minus_alpha_r - e2));
        const double d_h = -h_r - h0;
        if (d_h < 0.0) return nan;  // (rounding: past the crossing already)
        const double d_m = (e_sinh1 - e_sinh0) - d_h;
        dt = d_m / std::sqrt(-mu * alpha * alpha * alpha);
    }
    if (!(dt >= 0.0)) dt = 0.0;  // rounding at a state on the surface
    return dt <= h ? dt : nan;
}

}  // namespace

double surface_crossing_time(const double (&r)[3], const double (&v)[3], double mu, double radius,
                             double h) noexcept {
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (!(r2 > radius * radius)) return r2 == r2 ? 0.0 : nan;
    if (!(h != 0.0) || !std::isfinite(h)) return nan;
    if (h > 0.0) return forward_crossing(r, v, mu, radius, h);
    // Backwards: the forward crossing of the time-reversed motion.
    const double back[3] = {-v[0], -v[1], -v[2]};
    return -forward_crossing(r, back, mu, radius, -h);
}

}  // namespace swarmprop::kernels
