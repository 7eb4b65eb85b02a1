#include "kernel_dispatch.hpp"

namespace swarmprop::detail {

// Only the tables this build compiled exist (SWARMPROP_BUILT_ISA_<name>, from
// cmake/swarmprop_kernels.cmake); isa_supported() reports the others as
// unavailable, so no caller asks for them.
const kernels::kernel_table& kernels_for(isa which) noexcept {
    switch (which) {
#ifdef SWARMPROP_BUILT_ISA_sse2
        case isa::sse2: return kernels::kernel_table_sse2();
#endif
#ifdef SWARMPROP_BUILT_ISA_avx2
        case isa::avx2: return kernels::kernel_table_avx2();
#endif
#ifdef SWARMPROP_BUILT_ISA_avx512
        case isa::avx512: return kernels::kernel_table_avx512();
#endif
        default:
            break;
    }
    return kernels::kernel_table_scalar();
}

}  // namespace swarmprop::detail
