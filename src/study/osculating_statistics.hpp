// Running mean and standard deviation over time, per lane, of the osculating
// semi-major axis, perigee and apogee distance about the Earth: the quantities
// of the technote's Figures 1 and 2, sampled at every step of a run.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "swarmprop/state.hpp"

namespace swarmprop::study {

enum class element : int { sma, perigee, apogee };
inline constexpr int element_count = 3;

// Two-body osculating values of one state (m, m/s), mu = constants::mu_earth:
// a = 1 / (2/r - v^2/mu); eccentricity vector e = ((v^2 - mu/r) r - (r.v) v) / mu
// (no cancellation for near-circular orbits, unlike sqrt(1 - p/a));
// perigee a (1 - |e|), apogee a (1 + |e|). `elliptic` is false for a >= inf,
// a <= 0 or |e| >= 1 (no perigee/apogee then) and for non-finite input.
struct osculating_values {
    std::array<double, element_count> value;  // m, indexed by element
    bool elliptic;
};
osculating_values osculating(double x, double y, double z, double vx, double vy, double vz);

class osculating_statistics {
public:
    explicit osculating_statistics(std::size_t lanes);

    // One sample of every lane of `state` (state.size() must equal lanes()).
    // Welford's update (Knuth, TAOCP vol. 2, 3rd ed., 4.2.2, eq. 15-16) on the
    // difference from the lane's first sample, so that metre-sized variations
    // of a 6.6e6 m value keep their digits over ~1e6 samples.
    void add(const swarm_state& state);

    std::size_t lanes() const noexcept { return m_lanes; }
    std::size_t samples() const noexcept { return m_samples; }
    // Mean and population standard deviation (divided by the sample count), m.
    double mean(element q, std::size_t lane) const noexcept;
    double stddev(element q, std::size_t lane) const noexcept;
    // False once any sample of the lane was not an ellipse.
    bool always_elliptic(std::size_t lane) const noexcept { return m_not_elliptic[lane] == 0.0; }

private:
    std::size_t m_lanes;
    std::size_t m_samples = 0;
    std::array<std::vector<double>, element_count> m_shift, m_mean, m_m2;
    std::vector<double> m_not_elliptic;  // 0 or 1; double, so that the flag vectorises with the values
};

}  // namespace swarmprop::study
