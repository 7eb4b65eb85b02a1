// convert_from_gcrs: GCRS states into the frames a trajectory may be written in.
#include <cmath>
#include <string>

#include "elsets/teme.hpp"
#include "environment/earth_orientation.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/frames.hpp"

namespace swarmprop {

namespace {

// d(ERA)/dt: ERA = 2 pi (0.7790572732640 + 1.00273781191135448 Tu), Tu in
// UT1 days (IERS Conventions 2010, eq. 5.15), in rad/s. The rotation of the
// ITRS relative to the GCRS to within the neglected precession-nutation rate.
constexpr double era_rate = 2.0 * 3.14159265358979323846 * 1.00273781191135448 / 86400.0;

}  // namespace

std::optional<output_frame> parse_output_frame(std::string_view name) noexcept {
    if (name == "gcrs") return output_frame::gcrs;
    if (name == "teme") return output_frame::teme;
    if (name == "itrs") return output_frame::itrs;
    return std::nullopt;
}

const char* output_frame_name(output_frame frame) noexcept {
    switch (frame) {
        case output_frame::gcrs:
            return "gcrs";
        case output_frame::teme:
            return "teme";
        case output_frame::itrs:
            return "itrs";
    }
    return "?";
}

void convert_from_gcrs(output_frame frame, double epoch_tt1, double epoch_tt2, double t, std::span<double> x,
                       std::span<double> y, std::span<double> z, std::span<double> vx, std::span<double> vy,
                       std::span<double> vz) {
    const std::size_t n = x.size();
    if (y.size() != n || z.size() != n || vx.size() != n || vy.size() != n || vz.size() != n)
        throw input_error("convert_from_gcrs: the six spans differ in length");
    if (frame == output_frame::gcrs) return;
    // The epoch's second part carries the run time: the first part stays the
    // large one, as ERFA's two-part dates want for precision.
    const double tt1 = epoch_tt1;
    const double tt2 = epoch_tt2 + t / 86400.0;
    double m[3][3];
    if (frame == output_frame::teme) {
        // r_teme = M^T r_gcrs.
        const detail::matrix3 to_gcrs = detail::teme_to_gcrs_matrix(tt1, tt2);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = to_gcrs[j][i];
    } else {
        const detail::earth_orientation eo = detail::earth_orientation_at(tt1, tt2);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = eo.gcrs_to_itrs(i, j);
    }
    for (std::size_t k = 0; k < n; ++k) {
        const double r[3] = {x[k], y[k], z[k]};
        const double v[3] = {vx[k], vy[k], vz[k]};
        double rr[3], vv[3];
        for (int i = 0; i < 3; ++i) {
            rr[i] = m[i][0] * r[0] + m[i][1] * r[1] + m[i][2] * r[2];
            vv[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
        }
        if (frame == output_frame::itrs) {
            // Transport theorem: v_itrs = R v_gcrs - omega x r_itrs, omega = (0, 0, era_rate).
            vv[0] += era_rate * rr[1];
            vv[1] -= era_rate * rr[0];
        }
        x[k] = rr[0];
        y[k] = rr[1];
        z[k] = rr[2];
        vx[k] = vv[0];
        vy[k] = vv[1];
        vz[k] = vv[2];
    }
}

}  // namespace swarmprop
