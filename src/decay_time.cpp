// kernels::decay_crossing_time (kernels/kernel_api.hpp): when inside a step a
// decaying lane's geodetic height reached the decay altitude. The step's two
// end states define the cubic Hermite interpolant of the position (the
// trajectory to O(h^4)); its height is sampled to find the first sub-interval
// that ends below the altitude, then bisected. Scalar code for the handful of
// lanes that decay, with the same arguments on every ISA.
#include <Eigen/Geometry>  // cross(): declared by Eigen/Core, defined here
#include <cmath>

#include "environment/geodetic_height.hpp"
#include "kernel_api.hpp"

namespace swarmprop::kernels {

namespace {

// The height about the pole p: the distance from the axis and along it in
// place of the ITRS coordinates (the ellipsoid is a body of revolution).
double height_about(const Eigen::Vector3d& r, const Eigen::Vector3d& p) noexcept {
    const double z = p.dot(r);
    const double rho = p.cross(r).norm();
    return detail::geodetic_height(Eigen::Vector3d(rho, 0.0, z));
}

}  // namespace

double decay_crossing_time(const double (&r0)[3], const double (&v0)[3], const double (&r1)[3],
                           const double (&v1)[3], const double (&pole)[3], double altitude, double h) noexcept {
    const Eigen::Vector3d a(r0[0], r0[1], r0[2]), va(v0[0], v0[1], v0[2]);
    const Eigen::Vector3d b(r1[0], r1[1], r1[2]), vb(v1[0], v1[1], v1[2]);
    const Eigen::Vector3d p(pole[0], pole[1], pole[2]);
    auto height_at = [&](double s) {
        const double s2 = s * s, s3 = s2 * s;
        const Eigen::Vector3d r = (2.0 * s3 - 3.0 * s2 + 1.0) * a + (s3 - 2.0 * s2 + s) * h * va +
                                  (-2.0 * s3 + 3.0 * s2) * b + (s3 - s2) * h * vb;
        return height_about(r, p) - altitude;
    };
    if (height_at(0.0) < 0.0) return 0.0;
    constexpr int samples = 32;
    double lo = 0.0;
    for (int k = 1; k <= samples; ++k) {
        const double s = double(k) / samples;
        if (height_at(s) < 0.0) {
            double hi = s;
            for (int i = 0; i < 60 && hi - lo > 1e-15; ++i) {
                const double mid = 0.5 * (lo + hi);
                (height_at(mid) < 0.0 ? hi : lo) = mid;
            }
            return hi * h;
        }
        lo = s;
    }
    return h;
}

}  // namespace swarmprop::kernels
