// The kernels' per-lane geopotential (kernels/geopotential_lanes.hpp) against
// the scalar reference (src/environment/geopotential.cpp) on every ISA this
// host has and built, at random points from LEO to beyond GEO, with EGM2008
// to degrees 2, 8 and 36 and with a random rotation GCRS -> ITRS.
//
// Tolerance: the kernel computes every V, W value with the reference's
// operations in the reference's order (bit-identical), only the final sum
// is ordered by order instead of by degree: the difference is rounding of a
// sum of ~N^2 terms, bounded by ~N^2 eps |a| in the worst case and far
// below it in practice (measured: see the WARN lines of a verbose run).
// 1e-13 relative to |a| holds with margin up to N = 36.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <random>
#include <string>

#include "environment/earth_orientation.hpp"
#include "environment/geopotential.hpp"
#include "environment/gravity_field.hpp"
#include "kernel_dispatch.hpp"
#include "swarmprop/isa.hpp"

using namespace swarmprop;

namespace {

constexpr std::size_t lanes = 256;

struct lane_block {
    alignas(64) double x[lanes], y[lanes], z[lanes];
    alignas(64) double ax[lanes], ay[lanes], az[lanes];
};

// Random positions, |r| in [6.5e6, 5e7] m, uniform in direction.
void random_points(lane_block& b, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> radius(6.5e6, 5e7);
    for (std::size_t i = 0; i < lanes; ++i) {
        Eigen::Vector3d u(g(rng), g(rng), g(rng));
        u = u.normalized() * radius(rng);
        b.x[i] = u.x();
        b.y[i] = u.y();
        b.z[i] = u.z();
    }
}

kernels::stage_bodies stage_with(const kernels::geopotential_field& field, const Eigen::Matrix3d& m) {
    kernels::stage_bodies st{};
    st.geopotential = &field;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) st.rotation[i][j] = m(i, j);
    return st;
}

}  // namespace

TEST_CASE("kernel geopotential equals the scalar reference on every ISA", "[geopotential][isa]") {
    const detail::gravity_field field =
        detail::read_gravity_field(std::string(SWARMPROP_SOURCE_DIR) + "/data/EGM2008_90.gfc", 36);
    // A real GCRS -> ITRS matrix (2024-03-01) and the identity.
    const Eigen::Matrix3d rotations[] = {Eigen::Matrix3d::Identity(),
                                         detail::earth_orientation_at(2460370.5, 0.25).gcrs_to_itrs};
    for (const int degree : {2, 8, 36}) {
        const detail::geopotential reference(field, degree);
        const kernels::geopotential_field view = reference.kernel_view();
        for (const Eigen::Matrix3d& m : rotations) {
            const kernels::stage_bodies st = stage_with(view, m);
            lane_block scalar_result{};
            random_points(scalar_result, 1000 + std::uint64_t(degree));
            detail::kernels_for(isa::scalar)
                .geopotential_acceleration(st, scalar_result.x, scalar_result.y, scalar_result.z, scalar_result.ax,
                                           scalar_result.ay, scalar_result.az, lanes);
            double worst = 0.0;
            for (std::size_t i = 0; i < lanes; ++i) {
                const Eigen::Vector3d r(scalar_result.x[i], scalar_result.y[i], scalar_result.z[i]);
                const Eigen::Vector3d want = m.transpose() * reference.acceleration(m * r);
                const Eigen::Vector3d got(scalar_result.ax[i], scalar_result.ay[i], scalar_result.az[i]);
                worst = std::max(worst, (got - want).norm() / want.norm());
            }
            WARN("degree " << degree << ": scalar kernel vs reference, worst relative difference " << worst);
            CHECK(worst <= 1e-13);
            // Every other ISA: the same bits (only +, -, *, /, sqrt).
            for (const isa which : supported_isas()) {
                if (which == isa::scalar) continue;
                lane_block other{};
                random_points(other, 1000 + std::uint64_t(degree));
                detail::kernels_for(which).geopotential_acceleration(st, other.x, other.y, other.z, other.ax,
                                                                     other.ay, other.az, lanes);
                INFO("isa " << isa_name(which) << ", degree " << degree);
                CHECK(std::memcmp(other.ax, scalar_result.ax, sizeof other.ax) == 0);
                CHECK(std::memcmp(other.ay, scalar_result.ay, sizeof other.ay) == 0);
                CHECK(std::memcmp(other.az, scalar_result.az, sizeof other.az) == 0);
            }
        }
    }
}
