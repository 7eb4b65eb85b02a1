// An independent, deliberately plain implementation of every method of the
// registry (SPEC.md sections 2-4), for the two-body problem plus a constant
// extra acceleration a0:
//   A(r) = -mu_earth r / |r|^3 + a0.
//
// It shares no code with kernels/: one object at a time (array of structures),
// Eigen::Vector3d, and the formulas written the way the specification writes
// them, with plain `a * b + c` arithmetic. The tests are compiled with
// -ffp-contract=off and without -mfma, so nothing here is fused into a
// multiply-add (the library's AVX2/AVX-512 kernels fuse explicitly), and
// Eigen's fixed-size 3-vector expressions are evaluated coefficient by
// coefficient. Only the coefficient *data* is reused: the Butcher tableaux of
// kernels/schemes/rk_tableaux.hpp and the Yoshida weights of kernels/schemes/yoshida.hpp
// (the mapping from method to data is written out again below, so a wrong
// entry in kernels/schemes/method_schemes.hpp would show up as a mismatch).
//
// Differences from the kernels, on purpose:
//  - RK: the textbook loop Y_j = y + sum_{i<j} a_ji k_i over all i < j (zero
//    coefficients included), k_j = h f(Y_j), y_{n+1} = y_n + sum_j b_j k_j.
//  - L/s, L/d, Q: the technote's formulas literally; Q forms c1 and c2 with
//    their divisions by h and h^2 and integrates the polynomial term by term
//    (the kernel uses the simplified Simpson-like form with no division).
//  - SY-n: every substep is drift (w h / 2) - kick (w h) - drift (w h / 2);
//    adjacent drifts are not merged, so the reference makes the same number of
//    force evaluations as the kernel but one more position update per substep.
//  - Impact: like the library, an object whose new position lies inside the
//    Earth (|r| < earth_mean_radius) or is not finite keeps its last good
//    state and is not advanced any more.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "schemes/rk_tableaux.hpp"
#include "schemes/yoshida.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::test::reference {

struct object_state {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();   // m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();   // m/s
    Eigen::Vector3d a0 = Eigen::Vector3d::Zero();  // m/s^2, constant
    bool ok = true;  // false: stopped (impact or non-finite), state frozen
};

// A(r) = -mu r / |r|^3 + a0.
inline Eigen::Vector3d acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& a0) {
    const double mu = constants::mu_earth;
    const double r2 = r.x() * r.x() + r.y() * r.y() + r.z() * r.z();
    const double rn = std::sqrt(r2);
    const double r3 = rn * rn * rn;
    return (-mu / r3) * r + a0;
}

// ---------------------------------------------------------------------------
// Explicit Runge-Kutta, any tableau (SPEC section 3): y = (r, v), f = (v, A(r)).

template <class Tableau>
inline void rk_step(const Tableau& T, object_state& s, double h) {
    constexpr std::size_t S = Tableau::stages;
    Eigen::Vector3d kr[S];
    Eigen::Vector3d kv[S];
    for (std::size_t j = 0; j < S; ++j) {
        // Y_j = y + sum_{i<j} a_ji k_i
        Eigen::Vector3d sum_r = Eigen::Vector3d::Zero();
        Eigen::Vector3d sum_v = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < j; ++i) {
            sum_r = sum_r + T.a[j][i] * kr[i];
            sum_v = sum_v + T.a[j][i] * kv[i];
        }
        const Eigen::Vector3d Yr = s.r + sum_r;
        const Eigen::Vector3d Yv = s.v + sum_v;
        // k_j = h f(t + c_j h, Y_j); two-body: f does not depend on t.
        kr[j] = h * Yv;
        kv[j] = h * acceleration(Yr, s.a0);
    }
    // y_{n+1} = y_n + sum_j b_j k_j
    Eigen::Vector3d dr = Eigen::Vector3d::Zero();
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < S; ++j) {
        dr = dr + T.b[j] * kr[j];
        dv = dv + T.b[j] * kv[j];
    }
    s.r = s.r + dr;
    s.v = s.v + dv;
}

// ---------------------------------------------------------------------------
// Polynomial methods (SPEC section 2), written exactly as the technote does.

// L/s (passes = 1) and L/d (passes = 2).
inline void linear_step(object_state& s, double h, int passes) {
    const Eigen::Vector3d rn = s.r;
    const Eigen::Vector3d vn = s.v;
    const Eigen::Vector3d an = acceleration(rn, s.a0);
    // r* = r_n + h v_n + h^2 a_n / 2
    const Eigen::Vector3d r_star = rn + h * vn + (h * h) * an / 2.0;
    Eigen::Vector3d a_end = acceleration(r_star, s.a0);  // a* = A(t_n+1, r*)
    Eigen::Vector3d dv, dr;
    for (int pass = 1;; ++pass) {
        // a linear between a_n and a_end:
        dv = h * (an + a_end) / 2.0;  // dv = h (a_n + a*)/2
        dr = h * vn + h * dv / 2.0;   // dr = h v_n + h dv/2
        if (pass == passes) break;
        a_end = acceleration(rn + dr, s.a0);  // L/d: a** = A(t_n+1, r_n + dr)
    }
    s.r = rn + dr;
    s.v = vn + dv;
}

// Q.
inline void quadratic_step(object_state& s, double h) {
    const Eigen::Vector3d rn = s.r;
    const Eigen::Vector3d vn = s.v;
    const Eigen::Vector3d an = acceleration(rn, s.a0);
    // r_h = r_n + (h/2) v_n + (h/2)^2 a_n / 2,  a_h = A(t_n + h/2, r_h)
    const double hh = h / 2.0;
    const Eigen::Vector3d r_half = rn + hh * vn + (hh * hh) * an / 2.0;
    const Eigen::Vector3d ah = acceleration(r_half, s.a0);
    // r* = r_n + h v_n + h^2 a_h / 2,  a* = A(t_n+1, r*)
    const Eigen::Vector3d r_star = rn + h * vn + (h * h) * ah / 2.0;
    const Eigen::Vector3d a_star = acceleration(r_star, s.a0);
    // a(t) = a_n + c1 (t - t_n) + c2 (t - t_n)^2 through a_n, a_h, a*:
    const Eigen::Vector3d c1 = (-3.0 * an - a_star + 4.0 * ah) / h;
    const Eigen::Vector3d c2 = 2.0 * (an + a_star - 2.0 * ah) / (h * h);
    // dv = h a_n + h^2 c1/2 + h^3 c2/3
    const Eigen::Vector3d dv = h * an + (h * h) * c1 / 2.0 + (h * h * h) * c2 / 3.0;
    // dr = h v_n + h^2 a_n/2 + h^3 c1/6 + h^4 c2/12
    const Eigen::Vector3d dr =
        h * vn + (h * h) * an / 2.0 + (h * h * h) * c1 / 6.0 + (h * h * h * h) * c2 / 12.0;
    s.r = rn + dr;
    s.v = vn + dv;
}

// ---------------------------------------------------------------------------
// Symplectic compositions (SPEC section 4): substep k of length w_k h is the
// drift-kick-drift leapfrog
//   r += (w_k h / 2) v;  v += w_k h A(r);  r += (w_k h / 2) v,
// done one substep after the other (drifts not merged).

template <class Composition>
inline void composition_step(const Composition& C, object_state& s, double h) {
    for (std::size_t k = 0; k < Composition::substeps; ++k) {
        const double tau = C.w[k] * h;
        s.r = s.r + (tau / 2.0) * s.v;
        s.v = s.v + tau * acceleration(s.r, s.a0);
        s.r = s.r + (tau / 2.0) * s.v;
    }
}

// ---------------------------------------------------------------------------

// One step of `m` (the reference's own mapping from method to coefficients).
inline void step(method_id m, object_state& s, double h) {
    namespace sc = swarmprop::schemes;
    switch (m) {
        case method_id::euler: return rk_step(sc::euler_tableau, s, h);
        case method_id::rk2a: return rk_step(sc::rk2a_tableau, s, h);
        case method_id::rk2b: return rk_step(sc::rk2b_tableau, s, h);
        case method_id::rk3: return rk_step(sc::rk3_tableau, s, h);
        case method_id::rk4: return rk_step(sc::rk4_tableau, s, h);
        case method_id::rk5: return rk_step(sc::rk5_tableau, s, h);
        case method_id::rk6: return rk_step(sc::rk6_tableau, s, h);
        case method_id::rk7: return rk_step(sc::rk7_tableau, s, h);
        case method_id::rk8: return rk_step(sc::rk8_tableau, s, h);
        case method_id::ls: return linear_step(s, h, 1);
        case method_id::ld: return linear_step(s, h, 2);
        case method_id::q: return quadratic_step(s, h);
        case method_id::sy2: return composition_step(sc::sy2_composition, s, h);
        case method_id::sy4: return composition_step(sc::sy4_composition, s, h);
        case method_id::sy6: return composition_step(sc::sy6_composition, s, h);
        case method_id::sy8: return composition_step(sc::sy8_composition, s, h);
    }
    throw std::logic_error("reference::step: method " + std::to_string(int(m)) + " not implemented");
}

// `n_steps` constant steps of h. Stops (and freezes the state) like the
// library when a step ends inside the Earth or produces a non-finite value.
inline void propagate(method_id m, object_state& s, double h, std::size_t n_steps) {
    const double impact_radius = constants::earth_mean_radius;
    for (std::size_t n = 0; n < n_steps && s.ok; ++n) {
        object_state next = s;
        step(m, next, h);
        const bool finite = next.r.allFinite() && next.v.allFinite();
        if (!finite || next.r.norm() < impact_radius) {
            s.ok = false;
            return;
        }
        s = next;
    }
}

}  // namespace swarmprop::test::reference
