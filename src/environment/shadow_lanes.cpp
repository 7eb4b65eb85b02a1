// kernels::partial_shadow_factor (kernels/kernel_api.hpp): SPEC section 8's
// shadow factor for the lanes in the penumbra or an annular eclipse, which
// the kernels hand over one at a time. Baseline code with libm: the same value
// for the same lane on every ISA.
#include <Eigen/Core>

#include "environment/solar_radiation.hpp"
#include "kernel_api.hpp"

namespace swarmprop::kernels {

double partial_shadow_factor(const double (&r)[3], const double (&sun)[3]) noexcept {
    return detail::shadow_factor(Eigen::Vector3d(r[0], r[1], r[2]), Eigen::Vector3d(sun[0], sun[1], sun[2]));
}

}  // namespace swarmprop::kernels
