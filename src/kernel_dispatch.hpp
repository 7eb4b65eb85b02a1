// Picks the kernel table of an ISA (internal).
#pragma once

#include "gravity_limit_api.hpp"
#include "kernel_api.hpp"
#include "swarmprop/isa.hpp"

namespace swarmprop::detail {

const kernels::kernel_table& kernels_for(isa which) noexcept;

// The gravity micro-kernel of an ISA (bench/: the hardware limit).
const kernels::gravity_limit_table& gravity_limit_for(isa which) noexcept;

}  // namespace swarmprop::detail
