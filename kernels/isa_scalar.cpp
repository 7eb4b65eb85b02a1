// Instantiates every kernel (and the gravity micro-kernel) for the scalar ISA (flags: cmake/swarmprop_kernels.cmake).
#define SWARMPROP_KERNEL_NS isa_scalar
#include "block_runner.hpp"
#include "gravity_limit.hpp"

namespace swarmprop::kernels {

const kernel_table& kernel_table_scalar() noexcept {
    static const kernel_table table = isa_scalar::make_kernel_table<double>();
    return table;
}

const gravity_limit_table& gravity_limit_scalar() noexcept {
    static const gravity_limit_table table = isa_scalar::make_gravity_limit_table<double>();
    return table;
}

}  // namespace swarmprop::kernels
