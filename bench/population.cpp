#include "population.hpp"

#include <map>
#include <mutex>

#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"

namespace swarmprop::bench {

swarm_state circular_population(std::size_t n) {
    swarm_state s(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 6778e3 + 1000.0 * double(i % 997);
        const double phase = 0.001 * double(i);
        const kepler_elements el{a, 0.001, 0.9, 0.1 * double(i % 13), 0.0, phase};
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        s.set_lane(i, c.r, c.v);
    }
    return s;
}

const swarm_state& cached_population(std::size_t n) {
    static std::mutex mutex;
    static std::map<std::size_t, swarm_state> cache;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, circular_population(n)).first;
    return it->second;
}

}  // namespace swarmprop::bench
