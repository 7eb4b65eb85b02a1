// The kernels' drag and radiation pressure (kernels/environment_lanes.hpp)
// against the scalar reference of SPEC section 8 (src/environment/), on every
// ISA this host has and built: random low-orbit states under each
// atmosphere, and positions in sunlight, umbra, penumbra and annular eclipse.
//
// Tolerances: the kernels restate the reference's formulas; what differs is
// exp (lane_exp against libm's, ~1 ulp each), Harris-Priester's profiles as
// exp(-(h - h_i)/H_i) against pow(rho_{i+1}/rho_i, u) (exponents up to ~10:
// ~1e-15 relative), and the height taken about the pole instead of from ITRS
// coordinates. The density's relative error is the height's absolute error
// over the scale height: a few ulps of |r| (~1e-9 m each at 6,400 km) over
// H >= ~5 km near 100 km is up to ~1e-12, so 1e-12 against the reference.
// SSE2 rounds every fused multiply-add twice (the norms in the height among
// them): the same bound applies between it and the FMA ISAs, 1e-12 rather
// than the ~1e-15 of the arithmetic alone (seen: 1.4e-13 at 103 km).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include "environment/atmosphere_layers.hpp"
#include "environment/drag.hpp"
#include "environment/earth_orientation.hpp"
#include "environment/exponential_atmosphere.hpp"
#include "environment/geodetic_height.hpp"
#include "environment/harris_priester.hpp"
#include "environment/solar_radiation.hpp"
#include "kernel_dispatch.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/isa.hpp"

using namespace swarmprop;

namespace {

constexpr std::size_t lanes = 256;

struct lane_block {
    alignas(64) double s[6][lanes];
    alignas(64) double cd[lanes], cr[lanes];
    alignas(64) double ax[lanes], ay[lanes], az[lanes];
    Eigen::Vector3d r(std::size_t i) const { return {s[0][i], s[1][i], s[2][i]}; }
    Eigen::Vector3d v(std::size_t i) const { return {s[3][i], s[4][i], s[5][i]}; }
    Eigen::Vector3d a(std::size_t i) const { return {ax[i], ay[i], az[i]}; }
};

// Heights 80 km to 1500 km above a sphere of 6378 km, speeds near circular in
// random directions, cd in [0, 0.1] m^2/kg.
void random_low_states(lane_block& b, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> height(8e4, 1.5e6), unit(0.0, 1.0);
    for (std::size_t i = 0; i < lanes; ++i) {
        const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const double r = 6.378e6 + height(rng);
        const Eigen::Vector3d w = u.cross(Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
        const Eigen::Vector3d v = std::sqrt(constants::mu_earth / r) * (0.9 + 0.2 * unit(rng)) * w;
        for (int c = 0; c < 3; ++c) {
            b.s[c][i] = r * u[c];
            b.s[3 + c][i] = v[c];
        }
        b.cd[i] = 0.1 * unit(rng);
        b.cr[i] = 0.0;
    }
}

kernels::stage_bodies stage_with(const Eigen::Matrix3d& m) {
    kernels::stage_bodies st{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) st.rotation[i][j] = m(i, j);
    return st;
}

void run(isa which, const kernels::stage_bodies& st, lane_block& b) {
    const double* const state[6] = {b.s[0], b.s[1], b.s[2], b.s[3], b.s[4], b.s[5]};
    detail::kernels_for(which).environment_acceleration(st, state, b.cd, b.cr, b.ax, b.ay, b.az, lanes);
}

// Every other ISA the host has: the same bits as `scalar` where it has fused
// multiply-adds, within `sse2_tolerance` (relative) on SSE2, which rounds them twice.
void check_isas(const kernels::stage_bodies& st, const lane_block& scalar_result, double sse2_tolerance) {
    for (const isa which : supported_isas()) {
        if (which == isa::scalar || !isa_built(which)) continue;
        lane_block other = scalar_result;
        run(which, st, other);
        INFO("isa " << isa_name(which));
        if (which == isa::sse2) {
            for (std::size_t i = 0; i < lanes; ++i) {
                const double scale = std::max(scalar_result.a(i).norm(), 1e-300);
                CHECK((other.a(i) - scalar_result.a(i)).norm() <= sse2_tolerance * scale);
            }
        } else {
            CHECK(std::memcmp(other.ax, scalar_result.ax, sizeof other.ax) == 0);
            CHECK(std::memcmp(other.ay, scalar_result.ay, sizeof other.ay) == 0);
            CHECK(std::memcmp(other.az, scalar_result.az, sizeof other.az) == 0);
        }
    }
}

}  // namespace

TEST_CASE("kernel drag equals the scalar reference under every atmosphere, every ISA", "[environment][isa]") {
    const Eigen::Matrix3d m = detail::earth_orientation_at(2460370.5, 0.25).gcrs_to_itrs;
    const Eigen::Vector3d pole = m.row(2).transpose();
    const Eigen::Vector3d sun_gcrs(1.2e11, -7.5e10, -3.2e10);
    environment_options exponential;
    exponential.atmosphere = atmosphere_model::exponential;
    environment_options hp6, hp2;
    hp6.atmosphere = hp2.atmosphere = atmosphere_model::harris_priester;
    hp6.harris_priester_exponent = 6.0;
    hp2.harris_priester_exponent = 2.0;
    for (const environment_options* env : {&exponential, &hp6, &hp2}) {
        const detail::atmosphere_layers layers(*env, "test");
        kernels::stage_bodies st = stage_with(m);
        st.atmosphere = &layers.field();
        // The apex as the propagator forms it (src/propagator.cpp).
        const Eigen::Vector3d s_itrs = (m * sun_gcrs).normalized();
        const double lag = detail::harris_priester_lag_deg * std::numbers::pi / 180.0;
        const Eigen::Vector3d apex_itrs(std::cos(lag) * s_itrs.x() - std::sin(lag) * s_itrs.y(),
                                        std::sin(lag) * s_itrs.x() + std::cos(lag) * s_itrs.y(), s_itrs.z());
        const Eigen::Vector3d apex = m.transpose() * apex_itrs;
        for (int c = 0; c < 3; ++c) st.apex[c] = apex[c];
        lane_block b{};
        random_low_states(b, 77 + std::uint64_t(env->harris_priester_exponent));
        run(isa::scalar, st, b);
        double worst = 0.0;
        std::size_t with_drag = 0;
        for (std::size_t i = 0; i < lanes; ++i) {
            const Eigen::Vector3d r_itrs = m * b.r(i);
            const double h = detail::geodetic_height(r_itrs);
            const double rho = env->atmosphere == atmosphere_model::exponential
                                   ? detail::vallado_atmosphere().density(h)
                                   : detail::harris_priester_density(h, r_itrs, m * sun_gcrs,
                                                                     env->harris_priester_exponent);
            const Eigen::Vector3d want = detail::drag_acceleration(rho, b.cd[i], b.r(i), b.v(i), pole);
            if (want.norm() == 0.0) {
                CHECK(b.a(i).norm() == 0.0);
                continue;
            }
            ++with_drag;
            worst = std::max(worst, (b.a(i) - want).norm() / want.norm());
        }
        INFO(layers.name());
        WARN(layers.name() << ": " << with_drag << " lanes with drag, worst relative difference " << worst);
        CHECK(with_drag > lanes / 2);
        CHECK(worst <= 1e-12);
        check_isas(st, b, 1e-12);
    }
}

TEST_CASE("kernel radiation pressure: sunlight, umbra, penumbra and annulus as the reference", "[environment][srp]") {
    kernels::stage_bodies st = stage_with(Eigen::Matrix3d::Identity());
    st.radiation_pressure = true;
    const Eigen::Vector3d sun(1.47e11, 2.0e10, -1.1e10);
    for (int c = 0; c < 3; ++c) st.sun[c] = sun[c];
    const Eigen::Vector3d anti = -sun.normalized();
    const Eigen::Vector3d side = anti.cross(Eigen::Vector3d::UnitZ()).normalized();
    lane_block b{};
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // Lanes behind the Earth at distances 7,000 km to 1.6e9 m (beyond the
    // umbra's apex, ~1.38e9 m), offset from the shadow axis across the
    // penumbra's edges, and lanes in random directions.
    for (std::size_t i = 0; i < lanes; ++i) {
        Eigen::Vector3d r;
        if (i % 2 == 0) {
            const double along = 7e6 * std::pow(230.0, unit(rng));
            // The umbra's and penumbra's radii at that distance, roughly R_E
            // minus or plus along * (R_sun -+ R_E)/AU.
            const double spread = along * 7.0e8 / 1.496e11;
            const double offset = 6.378e6 + spread * (4.0 * unit(rng) - 2.0);
            r = along * anti + std::max(offset, 0.0) * side;
        } else {
            std::normal_distribution<double> g;
            r = (7e6 + 4e7 * unit(rng)) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        }
        for (int c = 0; c < 3; ++c) b.s[c][i] = r[c];
        b.cd[i] = 0.0;
        b.cr[i] = 0.02 + unit(rng);
    }
    run(isa::scalar, st, b);
    std::size_t lit = 0, dark = 0, partial = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < lanes; ++i) {
        const double nu = detail::shadow_factor(b.r(i), sun);
        const Eigen::Vector3d want = detail::srp_acceleration(b.r(i), sun, b.cr[i]);
        if (nu == 0.0) {
            ++dark;
            CHECK(b.a(i).norm() == 0.0);
            continue;
        }
        (nu == 1.0 ? lit : partial) += 1;
        worst = std::max(worst, (b.a(i) - want).norm() / want.norm());
    }
    WARN("SRP: " << lit << " lit, " << dark << " in the umbra, " << partial << " partial; worst relative "
                 << worst);
    CHECK(lit > 0);
    CHECK(dark > 0);
    CHECK(partial > 10);
    CHECK(worst <= 1e-13);
    check_isas(st, b, 1e-13);
}
