// The rotational part of the SY family (symplectic_step.hpp is the
// translational part): a splitting of the rigid body in the gravity-gradient
// potential into exactly solvable flows, composed like the orbit.
//
// Hamiltonian of the rotation, in body angular momentum L = I omega and q:
//   H = T1 + T2 + T3 + V,  T_i = L_i^2 / (2 I_i),
//   V(r, q) = (mu / 2|r|^3) (3 s.(I s) - tr I)   (MacCullagh), s = r_b/|r|,
// whose torque is (3 mu/|r|^3) s x (I s). Each piece has an exact flow:
//   T_i: rotation about body axis i by phi = omega_i dt: q <- q exp(phi e_i),
//        L <- Rot(e_i, -phi) L  (L_i and |L| unchanged);
//   V:   q fixed, L <- L + dt tau(r, q)   (the kick, at the kick's position r).
// The base step of length tau is the nested Strang splitting
//   T1(tau/2) T2(tau/2) T3(tau/2) V(tau) T3(tau/2) T2(tau/2) T1(tau/2),
// the "1-2-3-2-1" free-body splitting of Dullweber, Leimkuhler & McLachlan
// (J. Chem. Phys. 107 (1997) 5840) and Touma & Wisdom (AJ 107 (1994) 1189)
// with the kick in its middle, where the translational leapfrog kicks (its
// drift commutes with every T_i). It is symmetric and second order, so
// Yoshida's compositions of it keep their orders 4, 6, 8 (Yoshida 1990), and
// T1 halves of neighbouring substeps merge exactly. Every flow is a
// symplectic map of (q, L), so is the composition: for fixed orbit data the
// rotational step is symplectic and conserves |L| exactly (torque-free).
//
// Not Hamiltonian, hence not symplectic: tau0 (a constant body-frame torque is
// no potential's gradient) and the damping -d omega. Both go into the kick,
// L_i <- (L_i (1 - k dt/2) + dt c_i) / (1 + k dt/2), k = d/I_i, c = tau_gg + tau0
// (the implicit midpoint rule of L' = c - k L: symmetric, so the compositions
// keep their order). The flows are applied to omega = L/I (for T_i:
// omega_a <- c omega_a + s (I_b/I_a) omega_b, omega_b <- c omega_b - s (I_a/I_b) omega_a),
// the same maps in other coordinates. Also not part of the symplectic structure: the orbit does
// not feel -dV/dr (the torque's back-reaction, ~|I|/(m r^2) ~ 1e-12 of gravity).
#pragma once

#include "attitude_lanes.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// Component `Axis` (0, 1, 2 = x, y, z) of a vec3, chosen at compile time.
template <int Axis, class V>
inline V& axis_component(vec3<V>& v) noexcept {
    if constexpr (Axis == 0) return v.x;
    else if constexpr (Axis == 1) return v.y;
    else return v.z;
}
template <int Axis, class V>
inline const V& axis_component(const vec3<V>& v) noexcept {
    if constexpr (Axis == 0) return v.x;
    else if constexpr (Axis == 1) return v.y;
    else return v.z;
}

template <const auto& C>
struct attitude_composition {
    template <class V>
    struct scratch {
        quat<V> q;
        vec3<V> omega;  // between the flows
    };

    // T_axis(dt): the exact flow of L_axis^2/(2 I_axis).
    template <int Axis, class V>
    static void rotate_about_axis(const attitude_batch<V>& a, const V& dt, scratch<V>& s) noexcept {
        using L = lane_ops<V>;
        const V phi = axis_component<Axis>(s.omega) * dt;
        const sin_cos<V> half = lane_sincos(V(0.5) * phi);
        // q exp(phi e_axis), exp(phi e_axis) = (cos(phi/2), sin(phi/2) e_axis)
        const quat<V> e{half.c, Axis == 0 ? half.s : V(0.0), Axis == 1 ? half.s : V(0.0),
                        Axis == 2 ? half.s : V(0.0)};
        s.q = s.q * e;
        // Rot(e_axis, -phi) on L's other two components (a, b) = (axis+1, axis+2),
        // written for omega and as increments, with cos phi - 1 = -2 sin^2(phi/2):
        // a rounded cos phi (~1 - phi^2/2) would scale omega by a biased factor
        // at every rotation.
        const V sn = V(2.0) * half.s * half.c;     // sin phi
        const V cm1 = V(-2.0) * half.s * half.s;  // cos phi - 1
        V& wa = axis_component<(Axis + 1) % 3>(s.omega);
        V& wb = axis_component<(Axis + 2) % 3>(s.omega);
        const V na = wa + L::fma(cm1, wa, sn * axis_component<Axis>(a.body.cyclic_ratio) * wb);
        const V nb = wb + L::fms(cm1, wb, sn * axis_component<Axis>(a.body.cyclic_ratio_inv) * wa);
        wa = na;
        wb = nb;
    }

    // V(dt) with tau0 and the damping: q fixed, L kicked by the torque at r
    // (omega by the torque over I).
    template <class V>
    static void kick(const vec3<V>& r, const V& r5, const attitude_batch<V>& a, const V& dt,
                     const torque_model& m, scratch<V>& s) noexcept {
        if (!m.gravity_gradient) {
            s.omega = fma3(dt, hadamard(a.body.inv_inertia, a.body.torque), s.omega);
            return;
        }
        const vec3<V> rb = to_body(s.q, r);
        const V k = V(3.0 * m.mu) / r5;
        const vec3<V> c = fma3(k, cross(rb, hadamard(a.body.inertia, rb)), a.body.torque);
        // The implicit midpoint step as an increment: omega' = omega + (dt c/I - 2x omega)/(1 + x),
        // x = k dt/2. (Dividing omega (1 - x) + dt c/I by the rounded 1 + x
        // would damp by a slightly wrong factor, the same at every kick.)
        const vec3<V> x = (V(0.5) * dt * a.body.damping) * a.body.inv_inertia;
        const vec3<V> num = fma3(dt, hadamard(a.body.inv_inertia, c), hadamard(V(-2.0) * x, s.omega));
        s.omega = s.omega + vec3<V>{num.x / (V(1.0) + x.x), num.y / (V(1.0) + x.y), num.z / (V(1.0) + x.z)};
    }

    // Stage K: the rest of substep K-1 (T3, T2 halves), T1 (merged halves of
    // substeps K-1 and K), the start of substep K (T2, T3 halves), kick K.
    template <std::size_t K, class V>
    static void stage(const vec3<V>& r_stage, const V& r5, const attitude_batch<V>& a, const V& h,
                      const torque_model& m, scratch<V>& s) noexcept {
        constexpr double w = C.w[K];
        if constexpr (K == 0) {
            s.q = a.q;
            s.omega = a.omega;
            rotate_about_axis<0>(a, V(0.5 * w) * h, s);
        } else {
            constexpr double w_prev = C.w[K - 1];
            rotate_about_axis<2>(a, V(0.5 * w_prev) * h, s);
            rotate_about_axis<1>(a, V(0.5 * w_prev) * h, s);
            rotate_about_axis<0>(a, V(0.5 * (w_prev + w)) * h, s);
        }
        rotate_about_axis<1>(a, V(0.5 * w) * h, s);
        rotate_about_axis<2>(a, V(0.5 * w) * h, s);
        kick(r_stage, r5, a, V(w) * h, m, s);
    }

    // The end of the last substep (T3, T2, T1 halves).
    template <class V>
    static void finish(const attitude_batch<V>& a, const V& h, scratch<V>& s, quat<V>& q1,
                       vec3<V>& omega1) noexcept {
        const V half = V(0.5 * C.w[C.substeps - 1]) * h;
        rotate_about_axis<2>(a, half, s);
        rotate_about_axis<1>(a, half, s);
        rotate_about_axis<0>(a, half, s);
        q1 = normalised(s.q);
        omega1 = s.omega;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
