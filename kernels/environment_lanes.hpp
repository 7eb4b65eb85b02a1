// The non-gravitational forces of SPEC section 8 per lane: atmospheric drag
// (with the height above the WGS84 ellipsoid and the run's atmosphere) and
// solar radiation pressure with the Earth's conical shadow. The formulas are
// those of the scalar reference in src/environment/ (geodetic_height.cpp,
// exponential_atmosphere.cpp, harris_priester.cpp, drag.hpp,
// solar_radiation.cpp), restated over lane_ops<V>; the exponentials are
// lane_exp's, so the scalar path, AVX2 and AVX-512 give the same bits.
#pragma once

#include "lane_exp.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// A lane's area-to-mass coefficients (m^2/kg): cd = C_D A/m, cr = C_R A/m.
template <class V>
struct area_mass {
    V cd, cr;
};

// WGS84 (NIMA TR8350.2, 3rd ed., Table 3.1), as src/environment/geodetic_height.hpp.
inline constexpr double wgs84_a = 6378137.0;
inline constexpr double wgs84_f = 1.0 / 298.257223563;
// SPEC section 8's Earth rotation rate and radiation-pressure constants.
inline constexpr double earth_rotation_rate = 7.292115e-5;  // rad/s
inline constexpr double solar_pressure_1au = 4.56e-6;      // N/m^2
inline constexpr double astronomical_unit = 149597870700.0;  // m
inline constexpr double sun_radius = 6.96e8;               // m
inline constexpr double shadow_earth_radius = 6378137.0;   // m

// Geodetic height of r (GCRS) about the pole p (the third row of the stage's
// GCRS -> ITRS rotation): the ellipsoid is a body of revolution, so the height
// needs only the distance from the axis and along it, not the Earth's
// rotation angle. Bowring's single step from the parametric latitude, then
// the height in the form insensitive to the latitude's error (as
// src/environment/geodetic_height.cpp; within 1 m of eraGc2gd from 0 to
// 40,000 km, tests/test_geodetic_height.cpp).
template <class V>
inline V geodetic_height(const vec3<V>& r, const double (&p)[3]) noexcept {
    using L = lane_ops<V>;
    constexpr double a = wgs84_a;
    constexpr double b = a * (1.0 - wgs84_f);
    constexpr double e2 = wgs84_f * (2.0 - wgs84_f);
    constexpr double ep2 = e2 / (1.0 - e2);
    const V px(p[0]), py(p[1]), pz(p[2]);
    const V z = px * r.x + py * r.y + pz * r.z;
    // Distance from the axis, |p x r|.
    const vec3<V> axial{py * r.z - pz * r.y, pz * r.x - px * r.z, px * r.y - py * r.x};
    const V rho = L::sqrt(norm2(axial));
    const V bp = V(b) * rho, az = V(a) * z;
    const V s = L::sqrt(bp * bp + az * az);
    const V cb = bp / s, sb = az / s;
    const V num = z + V(ep2 * b) * (sb * sb * sb);
    const V den = rho - V(e2 * a) * (cb * cb * cb);
    const V q = L::sqrt(num * num + den * den);
    const V sphi = num / q, cphi = den / q;
    const V h = rho * cphi + z * sphi - V(a) * L::sqrt(V(1.0) - V(e2) * (sphi * sphi));
    return L::select(s == V(0.0), V(-b), h);
}

// rho0 exp(-(h - h0) k) of the layer holding h in one profile.
template <class V>
inline V layered_density(const V& h, const atmosphere_field& f, const double* density,
                         const double* inverse_scale) noexcept {
    using L = lane_ops<V>;
    V h0(f.base_height[0]), rho0(density[0]), k(inverse_scale[0]);
    for (std::size_t i = 1; i < f.layers; ++i) {
        const auto above = h >= V(f.base_height[i]);
        h0 = L::select(above, V(f.base_height[i]), h0);
        rho0 = L::select(above, V(density[i]), rho0);
        k = L::select(above, V(inverse_scale[i]), k);
    }
    return rho0 * lane_exp(-(h - h0) * k);
}

// The density at height h (m) of a lane at r (GCRS): the run's layers, and
// for Harris-Priester the bulge, rho_min + (rho_max - rho_min) cos^n(psi/2),
// psi the angle between r and the apex (M&G 2000, eqs. 3.104-3.106).
template <class V>
inline V air_density(const V& h, const vec3<V>& r, const stage_bodies& st) noexcept {
    using L = lane_ops<V>;
    const atmosphere_field& f = *st.atmosphere;
    V rho = layered_density(h, f, f.base_density, f.inverse_scale);
    if (f.bulge_power > 0) {
        const V rho_max = layered_density(h, f, f.base_density_max, f.inverse_scale_max);
        const V cos_psi = (V(st.apex[0]) * r.x + V(st.apex[1]) * r.y + V(st.apex[2]) * r.z) / L::sqrt(norm2(r));
        const V half = L::min(L::max(V(0.5) + V(0.5) * cos_psi, V(0.0)), V(1.0));
        V bulge = half;
        for (int i = 1; i < f.bulge_power; ++i) bulge = bulge * half;
        rho = rho + (rho_max - rho) * bulge;
    }
    const auto inside = h > V(f.floor) && h < V(f.ceiling);
    return L::select(inside, rho, V(0.0));
}

// a = -(1/2) rho B |v_rel| v_rel, v_rel = v - omega_E p x r (SPEC section 8).
// Not inlined (also not by the kernels' flatten), like the geopotential: a
// hundred operations and more per call make the call free, and one copy per
// TU instead of one per stage keeps the kernels' build time.
template <class V>
[[gnu::noinline]] vec3<V> drag_acceleration(const vec3<V>& r, const vec3<V>& v, const V& cd_area_mass,
                                 const stage_bodies& st) noexcept {
    using L = lane_ops<V>;
    const double(&p)[3] = st.rotation[2];
    const V w(earth_rotation_rate);
    const V px(p[0]), py(p[1]), pz(p[2]);
    const vec3<V> v_rel{v.x - w * (py * r.z - pz * r.y), v.y - w * (pz * r.x - px * r.z),
                        v.z - w * (px * r.y - py * r.x)};
    const V h = geodetic_height(r, p);
    const V rho = air_density(h, r, st);
    const V k = V(-0.5) * rho * cd_area_mass * L::sqrt(norm2(v_rel));
    return {k * v_rel.x, k * v_rel.y, k * v_rel.z};
}

// SPEC section 8's shadow factor nu. Full sunlight (c >= a_s + b) and the
// umbra (c <= b - a_s) are told apart from the rest by comparing cosines
// (all three angles lie in [0, pi], where cos decreases), so that only the
// lanes between - penumbra, annular eclipse - need the arc functions, which
// partial_shadow_factor evaluates per lane with libm.
template <class V>
inline V shadow_factor(const vec3<V>& r, const vec3<V>& to_sun, const V& d, const double (&sun)[3]) noexcept {
    using L = lane_ops<V>;
    const V rn = L::sqrt(norm2(r));
    const V sin_as = V(sun_radius) / d;
    const V sin_b = L::min(V(shadow_earth_radius) / rn, V(1.0));
    const V cos_as = L::sqrt(V(1.0) - sin_as * sin_as);
    const V cos_b = L::sqrt(V(1.0) - sin_b * sin_b);
    const V cos_c = -dot(r, to_sun) / (rn * d);
    const auto lit = cos_c <= cos_as * cos_b - sin_as * sin_b;
    const auto umbra = sin_b > sin_as && cos_c >= cos_as * cos_b + sin_as * sin_b;
    V nu = L::select(umbra, V(0.0), V(1.0));
    const auto partial = !lit && !umbra;
    if (L::any(partial)) {
        constexpr std::size_t W = L::width;
        alignas(64) double flag[W], x[W], y[W], z[W], out[W];
        L::store(flag, L::select(partial, V(1.0), V(0.0)));
        L::store(x, r.x);
        L::store(y, r.y);
        L::store(z, r.z);
        L::store(out, nu);
        for (std::size_t l = 0; l < W; ++l)
            if (flag[l] != 0.0) out[l] = partial_shadow_factor({x[l], y[l], z[l]}, sun);
        nu = L::load(out);
    }
    return nu;
}

// a = nu P (AU/d)^2 C (r - r_sun)/d (SPEC section 8). Not inlined, as drag.
template <class V>
[[gnu::noinline]] vec3<V> radiation_pressure_acceleration(const vec3<V>& r, const V& cr_area_mass,
                                               const stage_bodies& st) noexcept {
    using L = lane_ops<V>;
    const vec3<V> to_sun{V(st.sun[0]) - r.x, V(st.sun[1]) - r.y, V(st.sun[2]) - r.z};
    const V d2 = norm2(to_sun);
    const V d = L::sqrt(d2);
    const V nu = shadow_factor(r, to_sun, d, st.sun);
    const V k = -(nu * V(solar_pressure_1au * astronomical_unit * astronomical_unit) * cr_area_mass) / (d2 * d);
    return {k * to_sun.x, k * to_sun.y, k * to_sun.z};
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
