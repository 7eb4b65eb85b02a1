// Picks the kernel table of an ISA (internal).
#pragma once

#include "kernel_api.hpp"
#include "swarmprop/isa.hpp"

namespace swarmprop::detail {

const kernels::kernel_table& kernels_for(isa which) noexcept;

}  // namespace swarmprop::detail
