#include "body_ephemeris.hpp"

#include <cmath>

#include "swarmprop/constants.hpp"

namespace swarmprop::detail {

third_body_positions body_ephemeris::at(double t_seconds) const {
    const double u = t_seconds / node_spacing;
    const double k = std::floor(u);
    const auto w = lagrange_weights(u - k);
    const std::lock_guard<std::mutex> lock(m_mutex);
    third_body_positions out{};
    for (int i = 0; i < lagrange_points; ++i) {
        const third_body_positions& n = m_nodes.at(std::int64_t(k) + i - 2, [&](std::int64_t index) {
            return geocentric_bodies(m_model, double(index) * node_spacing);
        });
        for (int c = 0; c < 3; ++c) {
            out.moon[c] += w[i] * n.moon[c];
            out.sun[c] += w[i] * n.sun[c];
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
