// Rigid-body rotation of a lane (SPEC section 5): quaternions, the exponential
// map of rotation vectors with the inverse of its derivative, and Euler's
// equations with the gravity-gradient torque. Shared by the attitude step
// types of every family (attitude_rk.hpp, attitude_polynomial.hpp,
// attitude_symplectic.hpp).
//
// Conventions: q = (w, x, y, z), scalar first, unit, rotates body vectors
// into the inertial frame (v_inertial = q v_body q*). omega is the angular
// velocity in the body's principal axes, so the orientation obeys
//   q' = q (0, omega) / 2,  i.e.  R' = R [omega]x.
// Rotation vector theta: exp(theta) = (cos(phi/2), sin(phi/2) theta/phi), phi = |theta|.
#pragma once

#include "lane_math.hpp"
#include "lane_trig.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <class V>
struct quat {
    V w, x, y, z;
};

template <class V>
inline vec3<V> cross(const vec3<V>& a, const vec3<V>& b) noexcept {
    using L = lane_ops<V>;
    return {L::fma(a.y, b.z, -(a.z * b.y)), L::fma(a.z, b.x, -(a.x * b.z)), L::fma(a.x, b.y, -(a.y * b.x))};
}

template <class V>
inline vec3<V> hadamard(const vec3<V>& a, const vec3<V>& b) noexcept {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// Hamilton product a b.
template <class V>
inline quat<V> operator*(const quat<V>& a, const quat<V>& b) noexcept {
    using L = lane_ops<V>;
    return {L::fma(a.w, b.w, -L::fma(a.x, b.x, L::fma(a.y, b.y, a.z * b.z))),
            L::fma(a.w, b.x, L::fma(a.x, b.w, L::fma(a.y, b.z, -(a.z * b.y)))),
            L::fma(a.w, b.y, L::fma(a.y, b.w, L::fma(a.z, b.x, -(a.x * b.z)))),
            L::fma(a.w, b.z, L::fma(a.z, b.w, L::fma(a.x, b.y, -(a.y * b.x))))};
}

// q / |q|: the renormalisation after every step (rounding makes |q| drift).
// (One Newton step for 1/sqrt(|q|^2) from 1 would save the square root and
// the division, but rounds 1.5 - |q|^2/2 with a bias at 1 - 1 ulp, measured as
// a slow drift of SY6's Jacobi integral in tests/test_attitude_gravity_gradient.cpp.)
template <class V>
inline quat<V> normalised(const quat<V>& q) noexcept {
    using L = lane_ops<V>;
    const V n2 = L::fma(q.w, q.w, L::fma(q.x, q.x, L::fma(q.y, q.y, q.z * q.z)));
    const V inv = V(1.0) / L::sqrt(n2);
    return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}

// R(q)^T v: an inertial vector in body axes. With u the vector part of q and
// t = 2 u x v:  R^T v = v - w t + u x t  (R v = v + w t + u x t).
template <class V>
inline vec3<V> to_body(const quat<V>& q, const vec3<V>& v) noexcept {
    using L = lane_ops<V>;
    const vec3<V> u{q.x, q.y, q.z};
    const vec3<V> t = V(2.0) * cross(u, v);
    const vec3<V> ut = cross(u, t);
    return {L::fma(-q.w, t.x, v.x + ut.x), L::fma(-q.w, t.y, v.y + ut.y), L::fma(-q.w, t.z, v.z + ut.z)};
}

// exp(theta) and the coefficient c(phi) of dexp^-1 (below), from one sincos.
//   exp(theta) = (cos(phi/2), [sin(phi/2)/phi] theta)
//   c(phi)     = (1 - (phi/2) cot(phi/2)) / phi^2
// Both via inv = 1/(phi^2 sin(phi/2)): sin(phi/2)/phi = sin^2(phi/2) phi inv,
// c = (sin(phi/2) - (phi/2) cos(phi/2)) inv. For phi < 1e-2 the closed forms
// lose digits (c) or divide 0 by 0 (phi = 0), so the Taylor series take over:
//   sin(phi/2)/phi = 1/2 - phi^2/48 + phi^4/3840,
//   c = 1/12 + phi^2/720 + phi^4/30240   (x cot x = 1 - x^2/3 - x^4/45 - 2x^6/945),
// truncated below 1e-17 relative there. c is singular at phi = 2 pi, where
// the rotation-vector coordinates themselves are (a step that turns a body by
// a full revolution per stage is far outside any method's accuracy anyway).
template <class V>
struct rotation_exp {
    quat<V> e;
    V dexp_c;
};

template <class V>
inline rotation_exp<V> exp_map(const vec3<V>& theta) noexcept {
    using L = lane_ops<V>;
    const V phi2 = norm2(theta);
    const V phi = L::sqrt(phi2);
    const sin_cos<V> half = lane_sincos(V(0.5) * phi);
    const V inv = V(1.0) / (phi2 * half.s);
    const auto small = phi2 < V(1e-4);
    const V sinc_series = L::fma(phi2, L::fma(phi2, V(1.0 / 3840.0), V(-1.0 / 48.0)), V(0.5));
    const V c_series = L::fma(phi2, L::fma(phi2, V(1.0 / 30240.0), V(1.0 / 720.0)), V(1.0 / 12.0));
    const V sinc = L::select(small, sinc_series, half.s * half.s * phi * inv);
    const V c = L::select(small, c_series, L::fma(V(-0.5) * phi, half.c, half.s) * inv);
    return {{half.c, sinc * theta.x, sinc * theta.y, sinc * theta.z}, c};
}

// The rotation-vector velocity theta' of q(t) = q_n exp(theta(t)) when the
// body turns with omega (Munthe-Kaas 1998, BIT 38, 92, eq. for dexp^-1; here
// for the right-trivialised q' = q omega/2, hence the + sign):
//   theta' = dexp^-1_{-theta}(omega) = omega + theta x omega / 2 + c(phi) theta x (theta x omega).
template <class V>
inline vec3<V> dexp_inverse(const vec3<V>& theta, const vec3<V>& omega, const V& c) noexcept {
    const vec3<V> t_w = cross(theta, omega);
    return fma3(c, cross(theta, t_w), fma3(V(0.5), t_w, omega));
}

// The rigid-body data of a batch, constant during a block.
template <class V>
struct rigid_body {
    vec3<V> inertia;      // principal moments I1, I2, I3 (kg m^2)
    vec3<V> inv_inertia;  // 1/I
    vec3<V> torque;       // tau0, body axes (N m)
    V damping;            // gravity-gradient damping d (N m s): tau_d = -d omega
    // I_{i+2}/I_{i+1} and its inverse for i = 1, 2, 3 (cyclic): the splitting
    // of attitude_symplectic.hpp rotates omega, not L = I omega, so that no
    // I (1/I) round trip per step biases omega.
    vec3<V> cyclic_ratio, cyclic_ratio_inv;
};

// What the torque depends on besides the lane: the central body's GM and
// whether the gravity-gradient torque (with its damping) is on.
struct torque_model {
    double mu;
    bool gravity_gradient;
};

// The torque in body axes other than the gyroscopic term:
//   tau = tau0 + [ (3 mu / |r|^5) r_b x (I r_b) - d omega ]   (bracket only with gravity gradient)
// r_b = R^T r is the lane's position in body axes; with s = -r_b/|r| the unit
// vector to the central body this is the (3 mu/r^3) s x (I s). The
// damping belongs to the gravity-gradient torque (technote section 5: "the
// omega dependency arises from the inclusion of a damping term").
template <class V>
inline vec3<V> body_torque(const vec3<V>& r, const quat<V>& q, const vec3<V>& omega, const rigid_body<V>& b,
                           const torque_model& m) noexcept {
    using L = lane_ops<V>;
    if (!m.gravity_gradient) return b.torque;
    const vec3<V> rb = to_body(q, r);
    const V r2 = norm2(r);
    const V k = V(3.0 * m.mu) / (r2 * r2 * L::sqrt(r2));
    const vec3<V> gg = cross(rb, hadamard(b.inertia, rb));
    return fma3(k, gg, fma3(-b.damping, omega, b.torque));
}

// Euler's equations in principal axes (technote eq. 8):
//   I omega' = tau - omega x (I omega) = tau + (I omega) x omega.
template <class V>
inline vec3<V> euler_rates(const vec3<V>& omega, const vec3<V>& tau, const rigid_body<V>& b) noexcept {
    return hadamard(b.inv_inertia, tau + cross(hadamard(b.inertia, omega), omega));
}

// omega' of the coupled system (technote eq. 10, f4).
template <class V>
inline vec3<V> angular_acceleration(const vec3<V>& r, const quat<V>& q, const vec3<V>& omega,
                                    const rigid_body<V>& b, const torque_model& m) noexcept {
    return euler_rates(omega, body_torque(r, q, omega, b, m), b);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
