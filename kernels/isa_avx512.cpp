// Instantiates every kernel (and the gravity micro-kernel) for the avx512 ISA (flags: cmake/swarmprop_kernels.cmake).
#define SWARMPROP_KERNEL_NS isa_avx512
#include "block_runner.hpp"
#include "gravity_limit.hpp"

namespace swarmprop::kernels {

const kernel_table& kernel_table_avx512() noexcept {
    static const kernel_table table = isa_avx512::make_kernel_table<xsimd::batch<double, xsimd::avx512f>>();
    return table;
}

const gravity_limit_table& gravity_limit_avx512() noexcept {
    static const gravity_limit_table table = isa_avx512::make_gravity_limit_table<xsimd::batch<double, xsimd::avx512f>>();
    return table;
}

}  // namespace swarmprop::kernels
