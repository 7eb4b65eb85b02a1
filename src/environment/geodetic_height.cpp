#include "environment/geodetic_height.hpp"

#include <cmath>

namespace swarmprop::detail {

double geodetic_height(const Eigen::Vector3d& r) noexcept {
    constexpr double a = wgs84_a;
    constexpr double b = a * (1.0 - wgs84_f);
    constexpr double e2 = wgs84_f * (2.0 - wgs84_f);  // first eccentricity squared
    constexpr double ep2 = e2 / (1.0 - e2);           // second eccentricity squared
    const double p = std::hypot(r.x(), r.y());
    const double z = r.z();
    // Parametric (reduced) latitude beta: tan beta = a z / (b p).
    const double bp = b * p, az = a * z;
    const double s = std::sqrt(bp * bp + az * az);
    if (s == 0.0) return -b;
    const double cb = bp / s, sb = az / s;
    // Bowring: tan phi = (z + e'^2 b sin^3 beta) / (p - e^2 a cos^3 beta).
    const double num = z + ep2 * b * sb * sb * sb;
    const double den = p - e2 * a * cb * cb * cb;
    const double q = std::sqrt(num * num + den * den);
    const double sphi = num / q, cphi = den / q;
    return p * cphi + z * sphi - a * std::sqrt(1.0 - e2 * sphi * sphi);
}

}  // namespace swarmprop::detail
