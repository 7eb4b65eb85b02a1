#include "study/osculating_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::study {

namespace {

// Inline for the lane loop of add(), which the compiler vectorises (this file
// is built with -fno-math-errno, see CMakeLists.txt: otherwise every sqrt is a
// branch that sets errno, and no loop with a branch vectorises). Two divisions
// and two square roots per lane; the divisions by mu are multiplications.
// `elliptic` is 1 or 0 (a double: one vector type for the whole loop); the
// comparisons are combined without short-circuit (no branch), and are written
// so that NaN fails them.
inline void elements_of(double x, double y, double z, double vx, double vy, double vz, double& a, double& perigee,
                        double& apogee, double& elliptic) {
    constexpr double mu = constants::mu_earth;
    constexpr double inv_mu = 1.0 / constants::mu_earth;
    const double inv_r = 1.0 / std::sqrt(x * x + y * y + z * z);
    const double v2 = vx * vx + vy * vy + vz * vz;
    const double rv = x * vx + y * vy + z * vz;
    a = 1.0 / (2.0 * inv_r - v2 * inv_mu);
    const double c = (v2 - mu * inv_r) * inv_mu;
    const double ex = c * x - rv * inv_mu * vx;
    const double ey = c * y - rv * inv_mu * vy;
    const double ez = c * z - rv * inv_mu * vz;
    const double e = std::sqrt(ex * ex + ey * ey + ez * ez);
    perigee = a * (1.0 - e);
    apogee = a * (1.0 + e);
    elliptic = (a > 0.0) & (a < HUGE_VAL) & (e < 1.0) ? 1.0 : 0.0;
}

inline void welford(double d, double inv_n, double& mean, double& m2) {
    const double delta = d - mean;
    mean += delta * inv_n;
    m2 += delta * (d - mean);
}

// One sample of every lane. The arrays never overlap; __restrict says so, else
// the vectoriser gives up on the 16 run-time alias checks it would need.
void accumulate(std::size_t lanes, double inv_n, const double* __restrict x, const double* __restrict y,
                const double* __restrict z, const double* __restrict vx, const double* __restrict vy,
                const double* __restrict vz, const double* __restrict s0, const double* __restrict s1,
                const double* __restrict s2, double* __restrict m0, double* __restrict m1, double* __restrict m2,
                double* __restrict q0, double* __restrict q1, double* __restrict q2, double* __restrict bad) {
    for (std::size_t i = 0; i < lanes; ++i) {
        double a, perigee, apogee, elliptic;
        elements_of(x[i], y[i], z[i], vx[i], vy[i], vz[i], a, perigee, apogee, elliptic);
        bad[i] = std::max(bad[i], 1.0 - elliptic);
        welford(a - s0[i], inv_n, m0[i], q0[i]);
        welford(perigee - s1[i], inv_n, m1[i], q1[i]);
        welford(apogee - s2[i], inv_n, m2[i], q2[i]);
    }
}

}  // namespace

osculating_values osculating(double x, double y, double z, double vx, double vy, double vz) {
    osculating_values o{};
    double elliptic = 0.0;
    elements_of(x, y, z, vx, vy, vz, o.value[0], o.value[1], o.value[2], elliptic);
    o.elliptic = elliptic != 0.0;
    return o;
}

osculating_statistics::osculating_statistics(std::size_t lanes) : m_lanes(lanes), m_not_elliptic(lanes, 0.0) {
    for (int q = 0; q < element_count; ++q) {
        m_shift[q].assign(lanes, 0.0);
        m_mean[q].assign(lanes, 0.0);
        m_m2[q].assign(lanes, 0.0);
    }
}

void osculating_statistics::add(const swarm_state& state) {
    if (state.size() != m_lanes)
        throw input_error("osculating_statistics::add: state has " + std::to_string(state.size()) +
                          " lanes, the statistics " + std::to_string(m_lanes));
    const double* x = state.data(component::x);
    const double* y = state.data(component::y);
    const double* z = state.data(component::z);
    const double* vx = state.data(component::vx);
    const double* vy = state.data(component::vy);
    const double* vz = state.data(component::vz);
    if (m_samples == 0) {
        double elliptic = 0.0;
        for (std::size_t i = 0; i < m_lanes; ++i)
            elements_of(x[i], y[i], z[i], vx[i], vy[i], vz[i], m_shift[0][i], m_shift[1][i], m_shift[2][i], elliptic);
    }
    ++m_samples;
    accumulate(m_lanes, 1.0 / double(m_samples), x, y, z, vx, vy, vz, m_shift[0].data(), m_shift[1].data(),
               m_shift[2].data(), m_mean[0].data(), m_mean[1].data(), m_mean[2].data(), m_m2[0].data(),
               m_m2[1].data(), m_m2[2].data(), m_not_elliptic.data());
}

double osculating_statistics::mean(element q, std::size_t lane) const noexcept {
    const int k = static_cast<int>(q);
    return m_shift[k][lane] + m_mean[k][lane];
}

double osculating_statistics::stddev(element q, std::size_t lane) const noexcept {
    if (m_samples == 0) return 0.0;
    return std::sqrt(m_m2[static_cast<int>(q)][lane] / double(m_samples));
}

}  // namespace swarmprop::study
