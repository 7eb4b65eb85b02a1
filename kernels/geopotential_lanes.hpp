// The geopotential acceleration of SPEC section 8 per lane: rotate r to the
// Earth-fixed frame (the stage's GCRS -> ITRS matrix), the fully normalised
// V-W recursion of Cunningham (1970) (Montenbruck & Gill 2000, sec. 3.2.4,
// eqs. 3.29-3.33), rotate the acceleration back.
//
// The formulas, factors and operation order of each V, W value are those of
// the scalar reference, src/environment/geopotential.cpp (which derives the
// normalised factors), so V and W are bit for bit the reference's. What
// differs is memory and the order of the final sum: the reference keeps the
// whole triangle of V, W and sums degree-major; here only three columns of
// orders m - 1, m, m + 1 are kept (the acceleration of order m needs no
// others), so a lane needs 6 (N + 2) values, on the stack, instead of
// (N + 2)(N + 3), and the sum is order-major (high degree first within an
// order: small terms before large). The totals then differ from the
// reference's by rounding only (tests/test_geopotential_kernel.cpp).
//
// Only +, -, *, / and sqrt, no fma: every ISA, SSE2 included, gives the
// same bits.
#pragma once

#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// grad U (m/s^2) at r (GCRS, m), in GCRS axes; st.geopotential non-null.
// Not inlined (also not by the kernels' flatten): hundreds of operations
// per call at N >= 2 make the call free, and one copy per TU instead of one
// per stage, force functor and kernel keeps the build time (64 kernel TUs)
// and the flattened kernels' stack frames (the columns) as they were.
template <class V>
[[gnu::noinline]] vec3<V> geopotential_acceleration(const vec3<V>& r_gcrs, const stage_bodies& st) noexcept {
    using L = lane_ops<V>;
    const geopotential_field& f = *st.geopotential;
    const auto& q = st.rotation;
    const vec3<V> r{V(q[0][0]) * r_gcrs.x + V(q[0][1]) * r_gcrs.y + V(q[0][2]) * r_gcrs.z,
                    V(q[1][0]) * r_gcrs.x + V(q[1][1]) * r_gcrs.y + V(q[1][2]) * r_gcrs.z,
                    V(q[2][0]) * r_gcrs.x + V(q[2][1]) * r_gcrs.y + V(q[2][2]) * r_gcrs.z};
    const int degree = f.degree;
    const int top = degree + 1;  // the accelerations read V, W of degree n + 1
    auto index = [](int n, int m) { return std::size_t(n) * std::size_t(n + 1) / 2 + std::size_t(m); };

    // As in geopotential::recurse: x' = x R/r^2, ..., rho = R^2/r^2.
    const V R(f.radius);
    const V r2 = r.x * r.x + r.y * r.y + r.z * r.z;
    const V k = R / r2;
    const V x = r.x * k, y = r.y * k, z = r.z * k, rho = R * k;

    // Columns of orders m - 1, m, m + 1 (rotating), indexed by degree n.
    constexpr int column_size = max_geopotential_degree + 2;
    V cv[3][column_size], cw[3][column_size];
    V sectoral_v = R / L::sqrt(r2), sectoral_w = V(0.0);  // Vbar_00, Wbar_00

    // Fills column `slot` with order m (rows m..top) from the sectoral
    // value of order m - 1 (sectoral_v, _w), which it then advances to m.
    auto fill_column = [&](int slot, int m) {
        V* v = cv[slot];
        V* w = cw[slot];
        if (m > 0) {
            const V d(f.d[m]);
            const V vm = d * (x * sectoral_v - y * sectoral_w);
            const V wm = d * (x * sectoral_w + y * sectoral_v);
            sectoral_v = vm;
            sectoral_w = wm;
        }
        v[m] = sectoral_v;
        w[m] = sectoral_w;
        if (m + 1 > top) return;
        const std::size_t i1 = index(m + 1, m);
        v[m + 1] = V(f.a[i1]) * z * v[m];
        w[m + 1] = V(f.a[i1]) * z * w[m];
        for (int n = m + 2; n <= top; ++n) {
            const std::size_t i = index(n, m);
            const V az = V(f.a[i]) * z, brho = V(f.b[i]) * rho;
            v[n] = az * v[n - 1] - brho * v[n - 2];
            w[n] = az * w[n - 1] - brho * w[n - 2];
        }
    };

    fill_column(0, 0);
    fill_column(1, 1);
    V ax(0.0), ay(0.0), az(0.0);
    for (int m = 0; m <= degree; ++m) {
        // Slots of orders m - 1, m, m + 1; column m + 1 (<= top) is new.
        const int here = m % 3, up = (m + 1) % 3, down = (m + 2) % 3;
        if (m >= 1) fill_column(up, m + 1);
        const V* vh = cv[here];
        const V* wh = cw[here];
        const V* vu = cv[up];
        const V* wu = cw[up];
        const V* vd = cv[down];
        const V* wd = cw[down];
        V sx(0.0), sy(0.0), sz(0.0);
        for (int n = degree; n >= (m < 2 ? 2 : m); --n) {
            const std::size_t i = index(n, m);
            const V c(f.c[i]), s(f.s[i]);
            const V fp(f.f_plus[i]), fz(f.f_z[i]);
            const int n1 = n + 1;
            if (m == 0) {
                sx = sx - c * fp * vu[n1];
                sy = sy - c * fp * wu[n1];
            } else {
                const V fm(f.f_minus[i]);
                sx = sx + V(0.5) * (fp * (-c * vu[n1] - s * wu[n1]) + fm * (c * vd[n1] + s * wd[n1]));
                sy = sy + V(0.5) * (fp * (-c * wu[n1] + s * vu[n1]) + fm * (-c * wd[n1] + s * vd[n1]));
            }
            sz = sz + fz * (-c * vh[n1] - s * wh[n1]);
        }
        ax = ax + sx;
        ay = ay + sy;
        az = az + sz;
    }
    const V scale(f.gm / (f.radius * f.radius));
    const vec3<V> a{scale * ax, scale * ay, scale * az};
    // Back to GCRS with the transpose.
    return {V(q[0][0]) * a.x + V(q[1][0]) * a.y + V(q[2][0]) * a.z,
            V(q[0][1]) * a.x + V(q[1][1]) * a.y + V(q[2][1]) * a.z,
            V(q[0][2]) * a.x + V(q[1][2]) * a.y + V(q[2][2]) * a.z};
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
