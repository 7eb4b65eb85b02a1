// Instantiates every kernel (and the gravity micro-kernel) for the sse2 ISA (flags: cmake/swarmprop_kernels.cmake).
#define SWARMPROP_KERNEL_NS isa_sse2
#include "block_runner.hpp"
#include "gravity_limit.hpp"

namespace swarmprop::kernels {

const kernel_table& kernel_table_sse2() noexcept {
    static const kernel_table table = isa_sse2::make_kernel_table<xsimd::batch<double, xsimd::sse2>>();
    return table;
}

const gravity_limit_table& gravity_limit_sse2() noexcept {
    static const gravity_limit_table table = isa_sse2::make_gravity_limit_table<xsimd::batch<double, xsimd::sse2>>();
    return table;
}

}  // namespace swarmprop::kernels
