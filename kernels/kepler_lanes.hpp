// Two-body propagation per lane in universal variables (Battin 1999, "An
// Introduction to the Mathematics and Methods of Astrodynamics", sec. 4.5;
// Vallado 2013, alg. 8): one formulation for elliptic, parabolic and
// hyperbolic lanes, no orbital elements (no singularity for circular or
// equatorial orbits). With alpha = 2/r0 - v0^2/mu, sigma0 = r0.v0/sqrt(mu) and
// psi = alpha chi^2, the universal anomaly chi solves
//   F(chi) = sigma0 chi^2 c2 + (1 - alpha r0) chi^3 c3 + r0 chi - sqrt(mu) dt = 0,
// F'(chi) = r(chi) > 0, and the state follows from the Lagrange coefficients
//   f = 1 - chi^2 c2 / r0,  g = dt - chi^3 c3 / sqrt(mu),
//   fdot = sqrt(mu) chi (psi c3 - 1) / (r r0),  gdot = 1 - chi^2 c2 / r.
// The root is found with Laguerre's method (Conway 1986, Celest. Mech. 39,
// 199), kept inside a bracket that every evaluation of the monotone F narrows
// (bisection when a step leaves it), so it converges from any start. Each lane
// stops iterating on its own criterion: its result never depends on the
// other lanes of the batch. noexcept, no library transcendental functions.
#pragma once

#include "stumpff.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// What a step's start state gives every Kepler solve of that step.
template <class V>
struct kepler_start {
    vec3<V> r0, v0;
    V r0_norm;
    V sigma0;       // r0.v0 / sqrt(mu)
    V alpha;        // 2/r0 - v0^2/mu = 1/a (negative for hyperbolas)
    V one_minus_alpha_r0;
    V period;       // 2 pi / n for elliptic lanes, 0 otherwise
    double sqrt_mu;
};

template <class V>
inline kepler_start<V> make_kepler_start(const vec3<V>& r0, const vec3<V>& v0, double mu) noexcept {
    using L = lane_ops<V>;
    kepler_start<V> k;
    k.r0 = r0;
    k.v0 = v0;
    k.sqrt_mu = std::sqrt(mu);
    k.r0_norm = L::sqrt(norm2(r0));
    k.sigma0 = dot(r0, v0) / V(k.sqrt_mu);
    k.alpha = V(2.0) / k.r0_norm - norm2(v0) / V(mu);
    k.one_minus_alpha_r0 = L::fma(-k.alpha, k.r0_norm, V(1.0));
    // n = sqrt(mu alpha^3); the period 2 pi / n is used to drop whole revolutions.
    const V n = V(k.sqrt_mu) * (k.alpha * L::sqrt(L::abs(k.alpha)));
    k.period = L::select(k.alpha > V(0.0), V(2.0 * 3.14159265358979323846) / n, V(0.0));
    return k;
}

// F(chi) and its first two derivatives, from the Stumpff values at psi.
template <class V>
struct kepler_residual {
    V f, r, dr;  // F - sqrt(mu) dt, F' = r, F''
    stumpff_values<V> c;
};

template <class V>
inline kepler_residual<V> kepler_equation(const kepler_start<V>& k, const V& chi, const V& scaled_dt) noexcept {
    using L = lane_ops<V>;
    const V chi2 = chi * chi;
    const V psi = k.alpha * chi2;
    kepler_residual<V> e;
    e.c = stumpff(psi);
    const V chi2_c2 = chi2 * e.c.c2;
    const V chi3_c3 = chi2 * chi * e.c.c3;
    e.f = L::fma(k.sigma0, chi2_c2, L::fma(k.one_minus_alpha_r0, chi3_c3, L::fma(k.r0_norm, chi, -scaled_dt)));
    // r = chi^2 c2 + sigma0 chi (1 - psi c3) + r0 (1 - psi c2)
    e.r = L::fma(k.one_minus_alpha_r0, chi2_c2, L::fma(k.sigma0 * chi, e.c.c1, k.r0_norm));
    // F'' = sigma0 (1 - psi c2) + (1 - alpha r0) chi (1 - psi c3)
    e.dr = L::fma(k.sigma0, e.c.c0, k.one_minus_alpha_r0 * chi * e.c.c1);
    return e;
}

// The two-body state dt after the start, and its distance |r|.
template <class V>
struct kepler_state {
    vec3<V> r, v;
    V r_norm;
    V chi;  // the universal anomaly reached (for guesses at nearby times)
};

inline constexpr int kepler_max_iterations = 60;

// Solves for chi from the initial guess chi0 (any finite value). Lanes whose
// mask is false are not iterated (their result is garbage, not used).
// need_velocity: also form fdot, gdot.
template <bool NeedVelocity, class V>
inline kepler_state<V> kepler_solve(const kepler_start<V>& k, const V& dt_in, const V& chi0,
                                    const typename lane_ops<V>::mask& active) noexcept {
    using L = lane_ops<V>;
    // Whole revolutions of elliptic lanes are dropped: same position, smaller chi.
    const V revolutions = L::select(k.period > V(0.0), L::nearbyint(dt_in / k.period), V(0.0));
    const V dt = L::fma(-revolutions, k.period, dt_in);
    const V scaled_dt = V(k.sqrt_mu) * dt;
    // F(0) = -sqrt(mu) dt: chi has the sign of dt. Bracket [lo, hi].
    const V inf(1.0 / 0.0);
    V lo = L::select(dt >= V(0.0), V(0.0), -inf);
    V hi = L::select(dt >= V(0.0), inf, V(0.0));
    V chi = chi0;
    auto running = active && (dt != V(0.0));
    chi = L::select(dt == V(0.0), V(0.0), chi);
    for (int it = 0; it < kepler_max_iterations && L::any(running); ++it) {
        const kepler_residual<V> e = kepler_equation(k, chi, scaled_dt);
        lo = L::select(running && e.f < V(0.0), L::max(lo, chi), lo);
        hi = L::select(running && e.f > V(0.0), L::select(hi < chi, hi, chi), hi);
        // Laguerre with n = 5: dchi = 5 F / (F' + sign(F') sqrt(|16 F'^2 - 20 F F''|)), F' = r > 0.
        const V disc = L::abs(L::fma(V(16.0) * e.r, e.r, V(-20.0) * e.f * e.dr));
        const V step = (V(5.0) * e.f) / (e.r + L::sqrt(disc));
        V next = chi - step;
        // Outside the bracket (or not finite): bisect, or expand an open side.
        const auto inside = (next > lo) && (next < hi);
        const V bisect = L::select(lo == -inf, V(2.0) * hi - V(1.0),
                                   L::select(hi == inf, V(2.0) * lo + V(1.0), V(0.5) * (lo + hi)));
        next = L::select(inside, next, bisect);
        const V change = L::abs(next - chi);
        chi = L::select(running, next, chi);
        // Converged when the update is below 1e-13 of chi (the next would be
        // below rounding: Laguerre converges cubically) or the bracket closed.
        running = running && (change > V(1e-13) * L::abs(chi)) && (hi - lo > V(4e-16) * L::abs(chi));
    }
    const kepler_residual<V> e = kepler_equation(k, chi, scaled_dt);
    const V chi2_c2 = chi * chi * e.c.c2;
    const V chi3_c3 = chi * chi * chi * e.c.c3;
    const V f = V(1.0) - chi2_c2 / k.r0_norm;
    const V g = dt - chi3_c3 / V(k.sqrt_mu);
    kepler_state<V> s;
    s.r = fma3(f, k.r0, g * k.v0);
    s.r_norm = e.r;
    s.chi = chi;
    if constexpr (NeedVelocity) {
        const V psi = k.alpha * (chi * chi);
        const V fdot = V(k.sqrt_mu) * chi * L::fma(psi, e.c.c3, V(-1.0)) / (e.r * k.r0_norm);
        const V gdot = V(1.0) - chi2_c2 / e.r;
        s.v = fma3(fdot, k.r0, gdot * k.v0);
    }
    return s;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
