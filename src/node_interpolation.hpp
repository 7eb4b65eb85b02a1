// Quantities computed at nodes of absolute time and interpolated between them
// (internal): the Moon and Sun (body_ephemeris.cpp) and the precession-
// nutation matrix (environment/earth_orientation.cpp). Both keep the values
// of recently used nodes and interpolate with the quintic Lagrange
// polynomial through six equally spaced nodes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace swarmprop::detail {

inline constexpr int lagrange_points = 6;  // nodes k-2 .. k+3

// Lagrange weights at tau (in [0, 1)) for the nodes at -2, -1, 0, 1, 2, 3.
inline std::array<double, lagrange_points> lagrange_weights(double tau) {
    std::array<double, lagrange_points> w{};
    for (int i = 0; i < lagrange_points; ++i) {
        double num = 1.0, den = 1.0;
        for (int j = 0; j < lagrange_points; ++j) {
            if (j == i) continue;
            num *= tau - double(j - 2);
            den *= double(i - j);
        }
        w[i] = num / den;
    }
    return w;
}

// The values of the 8 most recently computed nodes (a run walks forwards, so
// six are in use and two are the next ones); `compute(index)` makes a missing
// one. Not thread-safe: the owner holds its lock around at().
template <class Value>
class node_cache {
public:
    template <class Compute>
    const Value& at(std::int64_t index, Compute&& compute) {
        for (const slot& s : m_slots)
            if (s.index == index) return s.value;
        slot& s = m_slots[m_next];
        m_next = (m_next + 1) % m_slots.size();
        s.index = index;
        s.value = compute(index);
        return s.value;
    }

private:
    struct slot {
        std::int64_t index = INT64_MIN;
        Value value{};
    };
    std::array<slot, 8> m_slots{};
    std::size_t m_next = 0;
};

}  // namespace swarmprop::detail
