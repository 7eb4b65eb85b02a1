// Two-body propagation per lane in universal variables (Battin 1999, "An
// Introduction to the Mathematics and Methods of Astrodynamics", sec. 4.5;
// Vallado 2013, alg. 8): one formulation for elliptic, parabolic and
// hyperbolic lanes, no orbital elements (no singularity for circular or
// equatorial orbits). With alpha = 2/r0 - v0^2/mu, sigma0 = r0.v0/sqrt(mu) and
// psi = alpha chi^2, the universal anomaly chi solves
//   F(chi) = r0 chi c1 + sigma0 chi^2 c2 + chi^3 c3 - sqrt(mu) dt = 0,
// F'(chi) = r(chi) > 0, and the state follows from the Lagrange coefficients
//   f = 1 - chi^2 c2 / r0,  g = dt - chi^3 c3 / sqrt(mu),
//   fdot = -sqrt(mu) chi c1 / (r r0),  gdot = 1 - chi^2 c2 / r.
// The root is found with Laguerre's method (Conway 1986, Celest. Mech. 39,
// 199), kept inside a bracket that every evaluation of the monotone F narrows,
// with the safeguard of Press et al.'s rtsafe (Numerical Recipes, 3rd ed.,
// sec. 9.4): a step that leaves the bracket, or is longer than half the step
// before last (the iteration is not converging fast: Laguerre creeping down
// the exponential F of a fast hyperbola from far above, one e-folding per
// step), is replaced by bisection, so it converges from any start. A lane
// that starts from a close guess (the short-arc series of encke.hpp, relative
// error ~(n dt)^4) takes Halley's update first instead: also cubically
// convergent, without Laguerre's square root, whose use is the global
// convergence from poor guesses that such a lane does not need. Each lane
// chooses and stops on its own criteria: its result never depends on the
// other lanes of the batch. noexcept, no library transcendental functions.
#pragma once

#include <limits>

#include "stumpff.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// What a step's start state gives every Kepler solve of that step.
// It refers to the start state (which must outlive it) instead of copying it.
template <class V>
struct kepler_start {
    const vec3<V>* position;
    const vec3<V>* velocity;
    const vec3<V>& r0() const noexcept { return *position; }
    const vec3<V>& v0() const noexcept { return *velocity; }
    V r0_norm;
    V inv_r0;  // 1 / r0
    V sigma0;  // r0.v0 / sqrt(mu)
    V v0_sq;   // |v0|^2
    V alpha;   // 2/r0 - v0^2/mu = 1/a (negative for hyperbolas)
    V one_minus_alpha_r0;
    double sqrt_mu, inv_sqrt_mu;
    double mu_over_4_pi_sq;  // mu / (4 pi^2): (n / (2 pi))^2 = mu alpha^3 / (4 pi^2)
};

// mu and the constants every solve derives from it, formed once per block: a
// scalar root or division per batch and step would take the divider (the
// same unit the lanes' own roots and divisions queue for) for nothing.
struct kepler_mu {
    double mu, sqrt_mu, inv_sqrt_mu, inv_mu;
    explicit kepler_mu(double m) noexcept
        : mu(m), sqrt_mu(std::sqrt(m)), inv_sqrt_mu(1.0 / std::sqrt(m)), inv_mu(1.0 / m) {}
};

// Fills k in place (a tile's array element: no copy of the struct).
template <class V>
inline void set_kepler_start(kepler_start<V>& k, const vec3<V>& r0, const vec3<V>& v0,
                             const kepler_mu& m) noexcept {
    using L = lane_ops<V>;
    k.position = &r0;
    k.velocity = &v0;
    k.sqrt_mu = m.sqrt_mu;
    k.inv_sqrt_mu = m.inv_sqrt_mu;
    k.r0_norm = L::sqrt(norm2(r0));
    k.inv_r0 = V(1.0) / k.r0_norm;
    k.sigma0 = dot(r0, v0) * V(k.inv_sqrt_mu);
    k.v0_sq = norm2(v0);
    k.alpha = L::fma(V(2.0), k.inv_r0, -k.v0_sq * V(m.inv_mu));
    k.one_minus_alpha_r0 = L::fma(-k.alpha, k.r0_norm, V(1.0));
    constexpr double inv_two_pi = 1.0 / (2.0 * 3.14159265358979323846);
    k.mu_over_4_pi_sq = m.mu * inv_two_pi * inv_two_pi;
}

// (n / (2 pi))^2 for elliptic lanes, 0 otherwise: whole revolutions are
// dropped (its root is only taken when some lane has one). Formed where it is
// used: short arcs, the usual steps, never need it (chi_guess).
template <class V>
inline V revolutions_per_second_sq(const kepler_start<V>& k) noexcept {
    using L = lane_ops<V>;
    return L::select(k.alpha > V(0.0), V(k.mu_over_4_pi_sq) * (k.alpha * k.alpha * k.alpha), V(0.0));
}

// Whether dt covers more than half a revolution, |dt| n / (2 pi) > 1/2
// (squared: no root): only such lanes have a whole revolution to drop.
template <class V>
inline typename lane_ops<V>::mask beyond_half_revolution(const kepler_start<V>& k, const V& dt) noexcept {
    return (dt * dt) * revolutions_per_second_sq(k) > V(0.25);
}

// dt with whole revolutions of elliptic lanes dropped (same position, smaller
// chi). Only lanes beyond half a revolution (decided without a root, per
// lane) drop any; the period is only formed when some lane of the batch is
// one, and the others keep dt exactly, so no lane's result depends on whether
// it was formed.
template <class V>
inline V without_revolutions(const kepler_start<V>& k, const V& dt) noexcept {
    using L = lane_ops<V>;
    const auto beyond = beyond_half_revolution(k, dt);
    if (!L::any(beyond)) return dt;
    const V rps = L::sqrt(revolutions_per_second_sq(k));
    const V revolutions = L::select(beyond, L::nearbyint(dt * rps), V(0.0));
    const V period = L::select(revolutions != V(0.0), V(1.0) / rps, V(0.0));
    return L::fma(-revolutions, period, dt);
}

// The universal functions U_k = chi^k c_k(alpha chi^2) at one chi, which obey
// U3' = U2, U2' = U1, U1' = U0, U0' = -alpha U1 (d/dchi), and from which
//   F = r0 U1 + sigma0 U2 + U3 - sqrt(mu) dt,  F' = r = r0 U0 + sigma0 U1 + U2,
//   F'' = sigma0 U0 + (1 - alpha r0) U1.
template <class V>
struct universal_functions {
    V u0, u1, u2, u3;
};

template <class V>
inline universal_functions<V> universal_at(const kepler_start<V>& k, const V& chi,
                                           const typename lane_ops<V>::mask& care) noexcept {
    const V chi2 = chi * chi;
    const stumpff_values<V> c = stumpff(k.alpha * chi2, care);
    return {c.c0, chi * c.c1, chi2 * c.c2, chi2 * chi * c.c3};
}

// The two-body state dt after the start, and its distance |r|.
template <class V>
struct kepler_state {
    vec3<V> r, v;
    V r_norm, inv_r;
    V chi;  // the universal anomaly reached
};

// Enough for the slowest case the safeguard allows (bisection from a bracket
// opened by doubling: ~60 halvings and doublings between 1 and 1e18, with
// a Laguerre step between each); lanes converge in 1-4 updates otherwise.
inline constexpr int kepler_max_iterations = 200;

// A distance no solution reaches (m; F' = r is the distance at chi): the
// model's domain starts within 3e9 m at below 1e5 m/s. Beyond it a chi is
// only a bound on the root (kepler_iterate).
inline constexpr double kepler_far_radius = 1e150;

// The consistency check of a finished solve (kepler_finish): Kepler's
// equation F(chi) = 0 holds to this fraction of the sum of its terms' sizes.
// A converged lane is ~1e-16 from it (rounding alone); a lane beyond it is
// not a solution and fails as non-finite. (The state then follows from chi by
// the Lagrange coefficients, products of finite, bounded factors; an energy
// check on top would cost a norm and four operations per solve, a few per
// cent of a two-body step, and catch nothing this does not.)
inline constexpr double kepler_consistency = 1e-10;

// A lane stops when its update (Laguerre's or Halley's) is at most this
// fraction of chi: both converge cubically, so the updated chi is then exact to rounding,
// and the universal functions are carried to it by their Taylor series
// (second order; the next term is ~psi (1e-7)^3 of them).
inline constexpr double kepler_last_update = 1e-7;

// One lane-vector's root search in progress. Split into begin / iterate /
// finish so that a tile can interleave its batches' iterations (their
// dependency chains are independent, like the stages in tile_runner.hpp).
template <class V>
struct kepler_search {
    V dt;                           // with whole revolutions dropped
    V scaled_dt;                    // sqrt(mu) dt
    V chi, lo, hi;                  // iterate and bracket (set by the first update that needs it)
    V last_step, step_before_last;  // the safeguard's: chi updates taken (set when the bracket is)
    typename lane_ops<V>::mask running;
    typename lane_ops<V>::mask halley;  // lanes whose first update is Halley's (from a close guess)
    universal_functions<V> last;        // at the final chi of each stopped lane (set by the first update)
};

// Starts the search for chi(dt) from the guess chi0; dt has its whole
// revolutions dropped already (without_revolutions; chi_guess does it for the
// lanes it cares for, which include the active ones). Lanes whose mask is
// false are not iterated (their result is garbage, not used); close: the
// lanes whose chi0 is the short-arc series (their first update is Halley's).
template <class V>
inline void kepler_begin(kepler_search<V>& s, const kepler_start<V>& k, const V& dt, const V& chi0,
                         const typename lane_ops<V>::mask& active,
                         const typename lane_ops<V>::mask& close) noexcept {
    using L = lane_ops<V>;
    s.dt = dt;
    s.scaled_dt = V(k.sqrt_mu) * s.dt;
    s.chi = L::select(s.dt == V(0.0), V(0.0), chi0);
    s.running = active;
    s.halley = close;
}

// One evaluation and Laguerre update (Conway 1986, n = 5), or Halley's for
// the lanes marked so (First: the search's first update, the only one that
// may be Halley's). Returns whether any lane is still running. The first
// update also sets what kepler_begin leaves open: the functions of every
// lane (those of a lane that goes on are replaced when it stops, and a lane
// that never stops fails as NaN) and, only when some lane goes on, the bracket.
template <bool First, class V>
inline bool kepler_iterate(const kepler_start<V>& k, kepler_search<V>& s) noexcept {
    using L = lane_ops<V>;
    const V inf(std::numeric_limits<double>::infinity());
    const universal_functions<V> u = universal_at(k, s.chi, s.running);
    const V f = L::fma(k.r0_norm, u.u1, L::fma(k.sigma0, u.u2, u.u3 - s.scaled_dt));
    const V r = L::fma(k.r0_norm, u.u0, L::fma(k.sigma0, u.u1, u.u2));
    const V dr = L::fma(k.sigma0, u.u0, k.one_minus_alpha_r0 * u.u1);
    // Halley: dchi = 2 F F' / (2 F'^2 - F F''). Laguerre:
    // dchi = 5 F / (F' + sign(F') sqrt(|16 F'^2 - 20 F F''|)), F' = r > 0.
    // (Laguerre's is only formed when a running lane takes it.)
    V step;
    const auto laguerre = [&] {
        const V disc = L::abs(L::fma(V(16.0) * r, r, V(-20.0) * f * dr));
        return (V(5.0) * f) / (r + L::sqrt(disc));
    };
    if constexpr (First) {
        // (Halley's in the form F F' / (F'^2 - F F''/2): the same rounded
        // value, the factors 2 being exact, with three operations fewer.)
        step = (f * r) / L::fma(r, r, V(-0.5) * (f * dr));
        if (!L::all(s.halley || !s.running)) step = L::select(s.halley, step, laguerre());
    } else {
        step = laguerre();
    }
    V next = s.chi - step;
    // Far beyond the root (r = F' past kepler_far_radius) Laguerre's r^2 and
    // F F'' overflow, and its update can come out zero (inf in the root):
    // no sign of convergence. Such a chi only bounds the root, like an F that
    // overflowed itself.
    const auto finite_f = L::abs(f) < inf && r < V(kepler_far_radius);
    const auto done = s.running && finite_f && (L::abs(step) <= V(kepler_last_update) * L::abs(s.chi));
    // Carry the functions from chi to next = chi + d, d = -step (Taylor,
    // second order; written with step: the same products, signs folded).
    const V half_d2 = V(0.5) * step * step;
    const V alpha_u1 = k.alpha * u.u1;
    const universal_functions<V> carried{L::fma(alpha_u1, step, L::fnma(k.alpha * u.u0, half_d2, u.u0)),
                                         L::fnma(u.u0, step, L::fnma(alpha_u1, half_d2, u.u1)),
                                         L::fnma(u.u1, step, L::fma(u.u0, half_d2, u.u2)),
                                         L::fnma(u.u2, step, L::fma(u.u1, half_d2, u.u3))};
    if constexpr (First)
        s.last = carried;
    else
        s.last = {L::select(done, carried.u0, s.last.u0), L::select(done, carried.u1, s.last.u1),
                  L::select(done, carried.u2, s.last.u2), L::select(done, carried.u3, s.last.u3)};
    // Every lane still running stops now (the usual case with a good guess):
    // the bracket is not needed again, and a stopping lane takes next anyway.
    if (L::all(done || !s.running)) {
        s.chi = L::select(s.running, next, s.chi);
        s.running = s.running && !done;
        return false;
    }
    if constexpr (First) {
        // F(0) = -sqrt(mu) dt: chi has the sign of dt. Bracket [lo, hi].
        s.lo = L::select(s.dt >= V(0.0), V(0.0), -inf);
        s.hi = L::select(s.dt >= V(0.0), inf, V(0.0));
        s.last_step = inf;
        s.step_before_last = inf;
    }
    // F increases with chi. A non-finite F (the hyperbolic U's overflowing far
    // beyond the root, possibly to inf - inf), or one past kepler_far_radius,
    // means chi went too far out on its own side of zero, the side of dt.
    const auto above = (finite_f && f > V(0.0)) || (!finite_f && s.chi > V(0.0));
    const auto below = (finite_f && f < V(0.0)) || (!finite_f && s.chi < V(0.0));
    s.lo = L::select(s.running && below, L::max(s.lo, s.chi), s.lo);
    s.hi = L::select(s.running && above, L::select(s.hi < s.chi, s.hi, s.chi), s.hi);
    // Outside the bracket (or not finite), or not converging fast: bisect, or
    // expand an open side. (The ends count as inside: a step below half an
    // ulp returns chi itself.)
    const auto inside = (next >= s.lo) && (next <= s.hi);
    const auto fast = L::abs(step) <= V(0.5) * L::abs(s.step_before_last);
    const V bisect = L::select(s.lo == -inf, V(2.0) * s.hi - V(1.0),
                               L::select(s.hi == inf, V(2.0) * s.lo + V(1.0), V(0.5) * (s.lo + s.hi)));
    next = L::select((inside && fast && finite_f) || done, next, bisect);
    s.step_before_last = L::select(s.running, s.last_step, s.step_before_last);
    s.last_step = L::select(s.running, next - s.chi, s.last_step);
    s.chi = L::select(s.running, next, s.chi);
    s.running = s.running && !done;
    return L::any(s.running);
}

// The state at the search's final chi, written to r and v (a tile's arrays:
// no copy), and its distance. Lanes that never stopped within
// kepler_max_iterations, or whose result fails the consistency check
// (kepler_consistency), get a NaN position and fail as non-finite: never a
// state that is not a solution. Their velocity and distance are garbage, unused.
template <class V>
struct kepler_end {
    V r_norm, inv_r;
    V chi;  // the universal anomaly reached
};

template <bool NeedVelocity, class V>
inline kepler_end<V> kepler_finish(const kepler_start<V>& k, const kepler_search<V>& s, vec3<V>& r,
                                   vec3<V>& v) noexcept {
    using L = lane_ops<V>;
    const universal_functions<V>& u = s.last;
    // Kepler's equation at the final chi, against the size of its terms
    // (a lane still running, or any NaN, fails the comparison).
    const V r0_u1 = k.r0_norm * u.u1, sigma0_u2 = k.sigma0 * u.u2;
    const V residual = L::abs((r0_u1 + sigma0_u2) + (u.u3 - s.scaled_dt));
    const V size = (L::abs(r0_u1) + L::abs(sigma0_u2)) + (L::abs(u.u3) + L::abs(s.scaled_dt));
    const auto solved = !s.running && residual <= V(kepler_consistency) * size;
    // f = 1 - U2/r0, g = dt - U3/sqrt(mu), fdot = -sqrt(mu) U1/(r r0), gdot = 1 - U2/r.
    const V f = L::fma(-u.u2, k.inv_r0, V(1.0));
    const V g = L::fma(-u.u3, V(k.inv_sqrt_mu), s.dt);
    kepler_end<V> out;
    out.r_norm = L::fma(k.r0_norm, u.u0, L::fma(k.sigma0, u.u1, u.u2));
    out.inv_r = V(1.0) / out.r_norm;
    out.chi = s.chi;
    if constexpr (NeedVelocity) {
        const V fdot = (V(-k.sqrt_mu) * u.u1) * (k.inv_r0 * out.inv_r);
        const V gdot = L::fma(-u.u2, out.inv_r, V(1.0));
        v = fma3(fdot, k.r0(), gdot * k.v0());
    }
    const V failed = L::select(solved, V(1.0), V(std::numeric_limits<double>::quiet_NaN()));
    r = fma3(f * failed, k.r0(), g * k.v0());
    return out;
}

// The whole solve for one lane vector (Laguerre's updates only: for guesses
// not known to be close).
template <bool NeedVelocity, class V>
inline kepler_state<V> kepler_solve(const kepler_start<V>& k, const V& dt, const V& chi0,
                                    const typename lane_ops<V>::mask& active) noexcept {
    kepler_search<V> s;
    kepler_begin(s, k, without_revolutions(k, dt), chi0, active, typename lane_ops<V>::mask(false));
    if (kepler_iterate<true>(k, s))
        for (int it = 1; it < kepler_max_iterations && kepler_iterate<false>(k, s); ++it) {
        }
    kepler_state<V> out;
    const kepler_end<V> end = kepler_finish<NeedVelocity>(k, s, out.r, out.v);
    out.r_norm = end.r_norm;
    out.inv_r = end.inv_r;
    out.chi = end.chi;
    return out;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
