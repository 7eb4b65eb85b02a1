// The contract of the gravity micro-kernel (bench/gravity_limit.hpp): the
// throughput limit that IEEE sqrt and div put on any point-mass propagator
// here. Plain data and function pointers, like kernel_api.hpp.
#pragma once

#include <cstddef>

#include "kernel_api.hpp"
#include "swarmprop/isa.hpp"

namespace swarmprop::kernels {

// Structure-of-arrays positions in, accelerations out; `lanes` is a multiple
// of the batch width, all arrays 64-byte aligned.
struct gravity_limit_arrays {
    const double* x;
    const double* y;
    const double* z;
    double* ax;
    double* ay;
    double* az;
    std::size_t lanes;
};

// Adds the point-mass acceleration (central body plus NB third bodies with
// their indirect terms) at every lane to a, `repeats` times over the arrays.
// Per lane and repeat: one evaluation = 1 + NB square roots and divisions.
using gravity_limit_kernel = void (*)(const gravity_limit_arrays& arrays, const stage_bodies& bodies,
                                      double mu_central, std::size_t repeats) noexcept;

struct gravity_limit_table {
    std::size_t batch_lanes;
    gravity_limit_kernel run[max_third_bodies + 1];  // [third-body count]
};

}  // namespace swarmprop::kernels

namespace swarmprop::bench {

// The micro-kernel of an ISA that this build has kernels for
// (bench/gravity_limit_isa.cpp.in, one TU per ISA).
const kernels::gravity_limit_table& gravity_limit_for(isa which) noexcept;

}  // namespace swarmprop::bench
