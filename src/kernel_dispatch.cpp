#include "kernel_dispatch.hpp"

namespace swarmprop::detail {

const kernels::kernel_table& kernels_for(isa which) noexcept {
    switch (which) {
        case isa::sse2: return kernels::kernel_table_sse2();
        case isa::avx2: return kernels::kernel_table_avx2();
        case isa::avx512: return kernels::kernel_table_avx512();
        case isa::scalar: break;
    }
    return kernels::kernel_table_scalar();
}

const kernels::gravity_limit_table& gravity_limit_for(isa which) noexcept {
    switch (which) {
        case isa::sse2: return kernels::gravity_limit_sse2();
        case isa::avx2: return kernels::gravity_limit_avx2();
        case isa::avx512: return kernels::gravity_limit_avx512();
        case isa::scalar: break;
    }
    return kernels::gravity_limit_scalar();
}

}  // namespace swarmprop::detail
