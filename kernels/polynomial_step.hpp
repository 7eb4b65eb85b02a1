// The technote's predictor-corrector methods (SPEC section 2). Each fits a
// polynomial a(t) through force evaluations and integrates it exactly; the
// updates below are the technote's formulas with the h-powers multiplied out
// (no division by h, so no rounding from h * (x / h)). Written as stages (see
// tile_runner.hpp).
#pragma once

#include "force_call.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// L/s and L/d. Passes = 1: L/s (2 evaluations); passes = 2: L/d (3).
//   r* = r_n + h v_n + h^2 a_n / 2,  a* = A(t_n+1, r*)
//   dv = h (a_n + a*)/2,  dr = h v_n + h dv/2  (technote eq. 2)
// L/d repeats the update with a** = A(t_n+1, r_n + dr).
template <int Passes>
struct linear_step {
    static constexpr std::size_t evaluations = 1 + Passes;

    template <class V>
    struct scratch {
        vec3<V> an, dr, dv;
    };

    template <std::size_t J, class V, class Force>
    static void stage(const vec3<V>& r, const vec3<V>& v, const V& h, Force& force,
                      scratch<V>& s) noexcept {
        const V half_h = V(0.5) * h;
        if constexpr (J == 0) {
            s.an = force_at(force, stage_index<J>{}, r, [&] { return v; });
            // h v_n + (h^2/2) a_n, formed before it is added to r_n.
            s.dr = h * fma3(half_h, s.an, v);
        } else {
            // (Drag's velocity at the predicted end: v_n + h a_n, then v_n + dv.)
            const vec3<V> a_end = force_at(force, stage_index<J>{}, r + s.dr, [&] {
                if constexpr (J == 1)
                    return fma3(h, s.an, v);
                else
                    return v + s.dv;
            });
            s.dv = half_h * (s.an + a_end);
            s.dr = h * fma3(V(0.5), s.dv, v);
        }
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V&, const scratch<V>& s) noexcept {
        r = r + s.dr;
        v = v + s.dv;
    }
};

// Q (3 evaluations): a_h = A(t_n + h/2, r_n + (h/2) v_n + (h/2)^2 a_n / 2),
// a* = A(t_n+1, r_n + h v_n + h^2 a_h / 2) (the technote's "v_k" is v_n), and the
// quadratic through a_n, a_h, a* integrated (technote section 2.3). With
// c1 = (-3 a_n - a* + 4 a_h)/h and c2 = 2 (a_n + a* - 2 a_h)/h^2:
//   dv = h a_n + h^2 c1/2 + h^3 c2/3            = h (a_n + 4 a_h + a*)/6
//   dr = h v_n + h^2 a_n/2 + h^3 c1/6 + h^4 c2/12 = h v_n + h^2 (a_n + 2 a_h)/6
struct quadratic_step {
    static constexpr std::size_t evaluations = 3;

    template <class V>
    struct scratch {
        vec3<V> an, ah, a_end;
    };

    template <std::size_t J, class V, class Force>
    static void stage(const vec3<V>& r, const vec3<V>& v, const V& h, Force& force,
                      scratch<V>& s) noexcept {
        const V half_h = V(0.5) * h;
        // (Drag's velocity at each predicted point: v_n + (t - t_n) a of the
        // evaluation before.)
        if constexpr (J == 0) {
            s.an = force_at(force, stage_index<J>{}, r, [&] { return v; });
        } else if constexpr (J == 1) {
            const vec3<V> r_half = r + half_h * fma3(V(0.5) * half_h, s.an, v);
            s.ah = force_at(force, stage_index<J>{}, r_half, [&] { return fma3(half_h, s.an, v); });
        } else {
            const vec3<V> r_end = r + h * fma3(half_h, s.ah, v);
            s.a_end = force_at(force, stage_index<J>{}, r_end, [&] { return fma3(h, s.ah, v); });
        }
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V& h, const scratch<V>& s) noexcept {
        const V sixth_h = h * V(1.0 / 6.0);
        const vec3<V> dv = sixth_h * fma3(V(4.0), s.ah, s.an + s.a_end);
        const vec3<V> dr = h * fma3(sixth_h, fma3(V(2.0), s.ah, s.an), v);
        r = r + dr;
        v = v + dv;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
