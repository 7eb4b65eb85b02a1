// Picks the gravity micro-kernel of an ISA among those this build compiled
// (SWARMPROP_BUILT_ISA_<name>, from cmake/swarmprop_kernels.cmake).
#include "gravity_limit_api.hpp"

namespace swarmprop::kernels {
const gravity_limit_table& gravity_limit_scalar() noexcept;
const gravity_limit_table& gravity_limit_sse2() noexcept;
const gravity_limit_table& gravity_limit_avx2() noexcept;
const gravity_limit_table& gravity_limit_avx512() noexcept;
}  // namespace swarmprop::kernels

namespace swarmprop::bench {

const kernels::gravity_limit_table& gravity_limit_for(isa which) noexcept {
    switch (which) {
#ifdef SWARMPROP_BUILT_ISA_sse2
        case isa::sse2:
            return kernels::gravity_limit_sse2();
#endif
#ifdef SWARMPROP_BUILT_ISA_avx2
        case isa::avx2:
            return kernels::gravity_limit_avx2();
#endif
#ifdef SWARMPROP_BUILT_ISA_avx512
        case isa::avx512:
            return kernels::gravity_limit_avx512();
#endif
        default:
            break;
    }
    return kernels::gravity_limit_scalar();
}

}  // namespace swarmprop::bench
