#include "environment/earth_orientation.hpp"

#include <erfa.h>

#include <cmath>

#include "node_interpolation.hpp"
#include "swarmprop/constants.hpp"

namespace swarmprop::detail {

namespace {

earth_orientation from_erfa(const double m[3][3]) {
    earth_orientation out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.gcrs_to_itrs(i, j) = m[i][j];
    out.pole = out.gcrs_to_itrs.row(2).transpose();
    return out;
}

}  // namespace

std::array<double, 2> ut1_from_tt(double tt1, double tt2) noexcept {
    double tai1 = 0.0, tai2 = 0.0, utc1 = 0.0, utc2 = 0.0;
    (void)eraTttai(tt1, tt2, &tai1, &tai2);  // always succeeds
    // Status 1 ("dubious year": beyond ERFA's leap-second table, which is
    // then extrapolated with its last value) is not an error here: the
    // ephemeris span check of the propagator already bounds the dates.
    (void)eraTaiutc(tai1, tai2, &utc1, &utc2);
    return {utc1, utc2};
}

earth_orientation earth_orientation_at(double tt1, double tt2) noexcept {
    const auto ut1 = ut1_from_tt(tt1, tt2);
    double m[3][3];
    eraC2t06a(tt1, tt2, ut1[0], ut1[1], 0.0, 0.0, m);
    return from_erfa(m);
}

earth_orientation earth_orientation_nodes::at(double t_seconds) const {
    // The same date split as detail::geocentric_bodies (ephemeris.cpp).
    const double tt1 = m_epoch1;
    const double tt2 = m_epoch2 + t_seconds / constants::seconds_per_day;
    const double u = t_seconds / node_spacing;
    const double k = std::floor(u);
    const auto w = lagrange_weights(u - k);
    double c2i[3][3] = {};
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        for (int p = 0; p < lagrange_points; ++p) {
            const c2i_matrix& n = m_nodes.at(std::int64_t(k) + p - 2, [&](std::int64_t index) {
                c2i_matrix out;
                eraC2i06a(m_epoch1, m_epoch2 + double(index) * node_spacing / constants::seconds_per_day, out.m);
                return out;
            });
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) c2i[i][j] += w[p] * n.m[i][j];
        }
    }
    // What eraC2t06a does after eraC2i06a, at t itself.
    const auto ut1 = ut1_from_tt(tt1, tt2);
    const double era = eraEra00(ut1[0], ut1[1]);
    double pom[3][3], m[3][3];
    eraPom00(0.0, 0.0, eraSp00(tt1, tt2), pom);
    eraC2tcio(c2i, era, pom, m);
    return from_erfa(m);
}

}  // namespace swarmprop::detail
