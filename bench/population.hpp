// The benchmark population: near-circular LEO orbits (a = 6,778 .. 7,774 km,
// e = 0.001, i = 0.9 rad), deterministic, built once per size.
#pragma once

#include <cstddef>

#include "swarmprop/state.hpp"

namespace swarmprop::bench {

swarm_state circular_population(std::size_t n);

// The same population, built once per size and kept for the whole run.
const swarm_state& cached_population(std::size_t n);

}  // namespace swarmprop::bench
