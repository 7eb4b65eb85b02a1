// Instruction-set selection for the SIMD kernels.
//
// Every kernel is compiled once per ISA (cmake/swarmprop_kernels.cmake) and the propagator
// picks one at run time: the best the CPU supports, or the one named by the
// environment variable SWARMPROP_FORCE_ISA, or the one asked for explicitly.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "swarmprop/export.hpp"

namespace swarmprop {

enum class isa : int { scalar = 0, sse2 = 1, avx2 = 2, avx512 = 3 };

inline constexpr int isa_count = 4;

// "scalar", "sse2", "avx2" (AVX2 with FMA) or "avx512" (AVX-512 F, DQ, CD, BW, VL).
SWARMPROP_API std::string_view isa_name(isa which) noexcept;

// Inverse of isa_name; nullopt for an unknown name.
SWARMPROP_API std::optional<isa> parse_isa(std::string_view name) noexcept;

// Whether this build of the library has kernels for `which` (the CMake option
// SWARMPROP_ISAS; scalar always).
SWARMPROP_API bool isa_built(isa which) noexcept;

// Whether the kernels for `which` are built and this CPU (and OS) can run them.
SWARMPROP_API bool isa_supported(isa which) noexcept;

// All ISAs this CPU can run, scalar first.
SWARMPROP_API std::vector<isa> supported_isas();

// The widest supported ISA.
SWARMPROP_API isa best_isa() noexcept;

// best_isa(), unless SWARMPROP_FORCE_ISA names another; throws input_error when
// the variable names an unknown ISA or one this CPU lacks.
SWARMPROP_API isa default_isa();

// Throws input_error naming `which` and `origin` when the CPU lacks it or the
// build has no kernels for it.
SWARMPROP_API void require_isa(isa which, std::string_view origin);

}  // namespace swarmprop
