// Run-time ISA detection. GCC's __builtin_cpu_supports checks both the CPU's
// feature bits and that the OS saves the wide registers (XGETBV), which
// xsimd 8.1's available_architectures() does not do for AVX-512.
#include "swarmprop/isa.hpp"

#include <array>
#include <cstdlib>
#include <string>

#include "swarmprop/errors.hpp"

namespace swarmprop {

namespace {
constexpr std::array<std::string_view, isa_count> isa_names = {"scalar", "sse2", "avx2", "avx512"};
}

std::string_view isa_name(isa which) noexcept { return isa_names[static_cast<int>(which)]; }

std::optional<isa> parse_isa(std::string_view name) noexcept {
    for (int i = 0; i < isa_count; ++i)
        if (isa_names[i] == name) return static_cast<isa>(i);
    return std::nullopt;
}

bool isa_built(isa which) noexcept {
    switch (which) {
        case isa::scalar:
            return true;
#ifdef SWARMPROP_BUILT_ISA_sse2
        case isa::sse2:
            return true;
#endif
#ifdef SWARMPROP_BUILT_ISA_avx2
        case isa::avx2:
            return true;
#endif
#ifdef SWARMPROP_BUILT_ISA_avx512
        case isa::avx512:
            return true;
#endif
        default:
            return false;
    }
}

namespace {

bool cpu_runs(isa which) noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    switch (which) {
        case isa::scalar: return true;
        case isa::sse2: return __builtin_cpu_supports("sse2");
        case isa::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        // The avx512 kernels are built with -mavx512f/dq/cd/bw/vl (GCC uses DQ's
        // mask instructions for them), so all five must be there.
        case isa::avx512:
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512vl");
    }
    return false;
#else
    return which == isa::scalar;
#endif
}

}  // namespace

bool isa_supported(isa which) noexcept {
    return isa_built(which) && cpu_runs(which);
}

std::vector<isa> supported_isas() {
    std::vector<isa> out;
    for (int i = 0; i < isa_count; ++i)
        if (isa_supported(static_cast<isa>(i))) out.push_back(static_cast<isa>(i));
    return out;
}

isa best_isa() noexcept {
    for (int i = isa_count - 1; i > 0; --i)
        if (isa_supported(static_cast<isa>(i))) return static_cast<isa>(i);
    return isa::scalar;
}

void require_isa(isa which, std::string_view origin) {
    if (!isa_built(which))
        throw input_error(std::string(origin) + ": ISA '" + std::string(isa_name(which)) +
                          "' is not built into this library (CMake option SWARMPROP_ISAS)");
    if (!isa_supported(which))
        throw input_error(std::string(origin) + ": ISA '" + std::string(isa_name(which)) +
                          "' is not supported by this CPU");
}

isa default_isa() {
    const char* forced = std::getenv("SWARMPROP_FORCE_ISA");
    if (forced == nullptr || *forced == '\0') return best_isa();
    const auto which = parse_isa(forced);
    if (!which)
        throw input_error(std::string("SWARMPROP_FORCE_ISA=") + forced +
                          ": unknown ISA (expected scalar, sse2, avx2 or avx512)");
    require_isa(*which, std::string("SWARMPROP_FORCE_ISA=") + forced);
    return *which;
}

}  // namespace swarmprop
