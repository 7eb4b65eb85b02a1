// The rotation GCRS -> ITRS at a TT time (SPEC section 8), internal.
//
// SPEC: ERFA's eraC2t06a(tt, ut1, xp = 0, yp = 0) (IAU 2006/2000A, CIO based),
// UT1 = UTC (no Earth-orientation data offline) with UTC from TT through
// eraTttai and eraTaiutc (ERFA's leap-second table), pole p = third row of the
// matrix, Earth rotation rate omega_E about it.
//
// Cost: eraC2t06a evaluates the 1,300-term IAU 2000A nutation series, tens
// of microseconds per call, so, like the Moon and Sun (body_ephemeris.hpp),
// the slowly varying part is computed at nodes of absolute time and
// interpolated; only the fast, cheap Earth rotation angle is evaluated at the
// stage time itself. Once per stage time for all lanes, never per lane.
#pragma once

#include <Eigen/Core>
#include <array>
#include <mutex>

#include "node_interpolation.hpp"

namespace swarmprop::detail {

// omega_E, rad/s (SPEC section 8): the rotation rate of the co-rotating
// atmosphere. (IERS Conventions 2010, Table 1.1's nominal mean angular
// velocity of the Earth, 7.292115e-5 rad/s.)
inline constexpr double earth_rotation_rate = 7.292115e-5;

struct earth_orientation {
    Eigen::Matrix3d gcrs_to_itrs;  // r_itrs = gcrs_to_itrs * r_gcrs
    Eigen::Vector3d pole;          // p: the ITRS z axis in GCRS (third row of the matrix)
};

// UT1 (= UTC, SPEC section 8) as a two-part Julian date from TT (tt1 + tt2).
// ERFA's quasi-JD form of UTC on a leap-second day is passed on unchanged.
std::array<double, 2> ut1_from_tt(double tt1, double tt2) noexcept;

// The exact SPEC section 8 matrix: eraC2t06a at TT = tt1 + tt2 (a two-part
// JD, split as the callers' epochs are) with UT1 = ut1_from_tt(tt1, tt2).
earth_orientation earth_orientation_at(double tt1, double tt2) noexcept;

// The same at t seconds (TT) after an epoch, from nodes every node_spacing s
// of absolute time after the epoch: the celestial-to-intermediate matrix of
// eraC2i06a is interpolated (quintic Lagrange through six nodes, like
// body_ephemeris) and combined, as eraC2t06a combines it, with the Earth
// rotation angle and the TIO locator s' evaluated at t itself. Thread-safe.
class earth_orientation_nodes {
public:
    static constexpr double node_spacing = 1800.0;  // s, the Moon's and Sun's spacing

    earth_orientation_nodes(double epoch_tt1, double epoch_tt2) : m_epoch1(epoch_tt1), m_epoch2(epoch_tt2) {}

    earth_orientation at(double t_seconds) const;

private:
    struct c2i_matrix {
        double m[3][3];
    };

    double m_epoch1, m_epoch2;
    mutable std::mutex m_mutex;
    mutable node_cache<c2i_matrix> m_nodes;  // node index k: t = k * node_spacing
};

}  // namespace swarmprop::detail
