#include "body_ephemeris.hpp"

#include <cmath>

#include "swarmprop/constants.hpp"

namespace swarmprop::detail {

const body_ephemeris::node& body_ephemeris::node_at(std::int64_t index) const {
    for (const node& n : m_cache)
        if (n.index == index) return n;
    node& slot = m_cache[m_next_slot];
    m_next_slot = (m_next_slot + 1) % m_cache.size();
    slot.index = index;
    slot.position = geocentric_bodies(m_model, double(index) * node_spacing);
    return slot;
}

namespace {

constexpr int lagrange_points = 6;  // nodes k-2 .. k+3

// Lagrange weights at tau (in [0, 1)) for the nodes at -2, -1, 0, 1, 2, 3.
std::array<double, lagrange_points> lagrange_weights(double tau) {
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

}  // namespace

third_body_positions body_ephemeris::at(double t_seconds) const {
    const double u = t_seconds / node_spacing;
    const double k = std::floor(u);
    const auto w = lagrange_weights(u - k);
    const std::lock_guard<std::mutex> lock(m_mutex);
    third_body_positions out{};
    for (int i = 0; i < lagrange_points; ++i) {
        const node& n = node_at(std::int64_t(k) + i - 2);
        for (int c = 0; c < 3; ++c) {
            out.moon[c] += w[i] * n.position.moon[c];
            out.sun[c] += w[i] * n.position.sun[c];
        }
    }
    return out;
}

kernels::stage_bodies stage_bodies_at(const force_model& forces, const body_ephemeris& ephemeris, double t) {
    kernels::stage_bodies st{};
    if (forces.third_body_count() == 0) return st;
    const auto pos = ephemeris.at(t);
    int b = 0;
    auto add = [&](const std::array<double, 3>& rb, double mu) {
        const double d = std::sqrt(rb[0] * rb[0] + rb[1] * rb[1] + rb[2] * rb[2]);
        const double k = mu / (d * d * d);
        for (int c = 0; c < 3; ++c) {
            st.position[b][c] = rb[c];
            st.indirect[b][c] = k * rb[c];
        }
        st.mu[b] = mu;
        st.distance[b] = d;
        ++b;
    };
    if (forces.moon) add(pos.moon, constants::mu_moon);
    if (forces.sun) add(pos.sun, constants::mu_sun);
    return st;
}

}  // namespace swarmprop::detail
