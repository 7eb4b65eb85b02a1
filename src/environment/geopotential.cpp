// Normalised V-W recursion (Cunningham 1970; Montenbruck & Gill 2000, sec.
// 3.2.4, whose unnormalised equations are the starting point here).
//
// With the geodesists' normalisation N_nm = sqrt((2 - delta_m0)(2n + 1)
// (n - m)!/(n + m)!) (SPEC section 8), write Vbar_nm = N_nm V_nm, Wbar_nm =
// N_nm W_nm, so that C_nm V_nm = Cbar_nm Vbar_nm. Then
//   Vbar_nm = (R/r)^(n+1) Pbar_nm(sin phi) cos(m lambda),  Wbar_nm the same with sin,
//   U = (GM/R) sum Cbar_nm Vbar_nm + Sbar_nm Wbar_nm,
// and dividing M&G's recursions (3.30)-(3.31) by the ratios of N:
//   Vbar_00 = R/r,
//   Vbar_mm = d_m [x' Vbar - y' Wbar]_{m-1,m-1},  Wbar_mm = d_m [x' Wbar + y' Vbar]_{m-1,m-1},
//      d_1 = sqrt(3), d_m = sqrt((2m + 1)/(2m)) for m >= 2,
//   Vbar_nm = a_nm z' Vbar_{n-1,m} - b_nm rho Vbar_{n-2,m}   (W alike),
//      a_nm = sqrt((2n + 1)(2n - 1)/((n - m)(n + m))),
//      b_nm = sqrt((2n + 1)(n + m - 1)(n - m - 1)/((2n - 3)(n - m)(n + m))),
// with x' = x R/r^2 (y', z' alike), rho = R^2/r^2. The accelerations (3.33)
// need V, W of degree n + 1 and orders m - 1, m, m + 1; N_nm / N_{n+1,k}
// times M&G's integer factors gives (GM/R^2 times)
//   m = 0:  ax = -Cbar f+ Vbar_{n+1,1},  ay = -Cbar f+ Wbar_{n+1,1},
//           f+ = sqrt((2n + 1)(n + 1)(n + 2)/(2(2n + 3)));
//   m > 0:  ax = (1/2)[f+ (-Cbar Vbar - Sbar Wbar)_{n+1,m+1} + f- (Cbar Vbar + Sbar Wbar)_{n+1,m-1}],
//           ay = (1/2)[f+ (-Cbar Wbar + Sbar Vbar)_{n+1,m+1} + f- (-Cbar Wbar + Sbar Vbar)_{n+1,m-1}],
//           f+ = sqrt((2n + 1)(n + m + 1)(n + m + 2)/(2n + 3)),
//           f- = sqrt(k (2n + 1)(n - m + 2)(n - m + 1)/(2n + 3)), k = 2 for m = 1 (N_{n+1,0}
//                lacks the factor 2 of the other orders), else 1;
//   every m: az = fz (-Cbar Vbar - Sbar Wbar)_{n+1,m},  fz = sqrt((2n + 1)(n - m + 1)(n + m + 1)/(2n + 3)).
// tests/test_geopotential.cpp checks all of it against a finite-difference
// gradient of U and U against an independent Legendre-function sum.
#include "environment/geopotential.hpp"

#include <cmath>
#include <string>

#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

namespace {

using idx = gravity_field;

// The thread's scratch for V, W: a reference evaluation must not allocate per
// call (it is timed, and called from the stage loop's neighbourhood).
struct vw_scratch {
    std::vector<double> v, w;
    void fit(std::size_t size) {
        if (v.size() < size) {
            v.resize(size);
            w.resize(size);
        }
    }
};
thread_local vw_scratch scratch;

}  // namespace

geopotential::geopotential(const gravity_field& field, int degree)
    : m_gm(field.gm), m_radius(field.radius), m_degree(degree < 2 ? 0 : degree) {
    if (degree > field.degree) {
        throw input_error("geopotential degree " + std::to_string(degree) + " exceeds the " +
                          std::to_string(field.degree) + " of the coefficients read");
    }
    if (m_degree == 0) return;
    m_c.assign(field.c.begin(), field.c.begin() + std::ptrdiff_t(idx::index(m_degree + 1, 0)));
    m_s.assign(field.s.begin(), field.s.begin() + std::ptrdiff_t(idx::index(m_degree + 1, 0)));
    const int top = m_degree + 1;
    const std::size_t size = idx::index(top + 1, 0);
    m_a.assign(size, 0.0);
    m_b.assign(size, 0.0);
    m_d.assign(std::size_t(top) + 1, 0.0);
    for (int m = 1; m <= top; ++m) m_d[m] = m == 1 ? std::sqrt(3.0) : std::sqrt((2.0 * m + 1.0) / (2.0 * m));
    for (int m = 0; m <= top; ++m) {
        for (int n = m + 1; n <= top; ++n) {
            const double nn = n, mm = m;
            m_a[idx::index(n, m)] = std::sqrt((2 * nn + 1) * (2 * nn - 1) / ((nn - mm) * (nn + mm)));
            if (n >= m + 2) {
                m_b[idx::index(n, m)] = std::sqrt((2 * nn + 1) * (nn + mm - 1) * (nn - mm - 1) /
                                                  ((2 * nn - 3) * (nn - mm) * (nn + mm)));
            }
        }
    }
    const std::size_t terms = idx::index(m_degree + 1, 0);
    m_f_minus.assign(terms, 0.0);
    m_f_plus.assign(terms, 0.0);
    m_f_z.assign(terms, 0.0);
    for (int n = 2; n <= m_degree; ++n) {
        for (int m = 0; m <= n; ++m) {
            const double nn = n, mm = m, q = (2 * nn + 1) / (2 * nn + 3);
            const std::size_t i = idx::index(n, m);
            if (m == 0) {
                m_f_plus[i] = std::sqrt(q * (nn + 1) * (nn + 2) / 2);
            } else {
                m_f_plus[i] = std::sqrt(q * (nn + mm + 1) * (nn + mm + 2));
                m_f_minus[i] = std::sqrt((m == 1 ? 2.0 : 1.0) * q * (nn - mm + 2) * (nn - mm + 1));
            }
            m_f_z[i] = std::sqrt(q * (nn - mm + 1) * (nn + mm + 1));
        }
    }
}

void geopotential::recurse(const Eigen::Vector3d& r, int top) const {
    scratch.fit(idx::index(top + 1, 0));
    double* const v = scratch.v.data();
    double* const w = scratch.w.data();
    const double r2 = r.squaredNorm();
    const double k = m_radius / r2;
    const double x = r.x() * k, y = r.y() * k, z = r.z() * k, rho = m_radius * k;
    v[0] = m_radius / std::sqrt(r2);
    w[0] = 0.0;
    for (int m = 0; m <= top; ++m) {
        const std::size_t mm = idx::index(m, m);
        if (m > 0) {
            const std::size_t prev = idx::index(m - 1, m - 1);
            v[mm] = m_d[m] * (x * v[prev] - y * w[prev]);
            w[mm] = m_d[m] * (x * w[prev] + y * v[prev]);
        }
        if (m + 1 > top) break;
        // n = m + 1: the V_{n-2,m} term is zero (degree below order).
        std::size_t i1 = idx::index(m + 1, m);
        v[i1] = m_a[i1] * z * v[mm];
        w[i1] = m_a[i1] * z * w[mm];
        std::size_t i2 = mm;
        for (int n = m + 2; n <= top; ++n) {
            const std::size_t i = idx::index(n, m);
            v[i] = m_a[i] * z * v[i1] - m_b[i] * rho * v[i2];
            w[i] = m_a[i] * z * w[i1] - m_b[i] * rho * w[i2];
            i2 = i1;
            i1 = i;
        }
    }
}

Eigen::Vector3d geopotential::acceleration(const Eigen::Vector3d& r_itrs) const {
    if (m_degree == 0) return Eigen::Vector3d::Zero();
    recurse(r_itrs, m_degree + 1);
    const double* const v = scratch.v.data();
    const double* const w = scratch.w.data();
    double ax = 0.0, ay = 0.0, az = 0.0;
    // Highest degree first: the small terms are summed before the large ones.
    for (int n = m_degree; n >= 2; --n) {
        const std::size_t up = idx::index(n + 1, 0);  // row n + 1 of V, W
        for (int m = 0; m <= n; ++m) {
            const std::size_t i = idx::index(n, m);
            const double c = m_c[i], s = m_s[i];
            if (m == 0) {
                ax -= c * m_f_plus[i] * v[up + 1];
                ay -= c * m_f_plus[i] * w[up + 1];
            } else {
                const std::size_t hi = up + std::size_t(m) + 1, lo = up + std::size_t(m) - 1;
                ax += 0.5 * (m_f_plus[i] * (-c * v[hi] - s * w[hi]) + m_f_minus[i] * (c * v[lo] + s * w[lo]));
                ay += 0.5 * (m_f_plus[i] * (-c * w[hi] + s * v[hi]) + m_f_minus[i] * (-c * w[lo] + s * v[lo]));
            }
            const std::size_t at = up + std::size_t(m);
            az += m_f_z[i] * (-c * v[at] - s * w[at]);
        }
    }
    const double scale = m_gm / (m_radius * m_radius);
    return {scale * ax, scale * ay, scale * az};
}

double geopotential::potential(const Eigen::Vector3d& r_itrs) const {
    if (m_degree == 0) return 0.0;
    recurse(r_itrs, m_degree);
    const double* const v = scratch.v.data();
    const double* const w = scratch.w.data();
    double sum = 0.0;
    for (int n = m_degree; n >= 2; --n) {
        for (int m = 0; m <= n; ++m) {
            const std::size_t i = idx::index(n, m);
            sum += m_c[i] * v[i] + m_s[i] * w[i];
        }
    }
    return m_gm / m_radius * sum;
}

}  // namespace swarmprop::detail
