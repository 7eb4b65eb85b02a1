#include "attitude_checks.hpp"

#include <cmath>
#include <cstdio>

#include "swarmprop/state.hpp"

namespace swarmprop::detail {

namespace {

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

double at(const std::array<double, attitude_component_count>& v, attitude_component c) {
    return v[static_cast<int>(c)];
}

}  // namespace

std::optional<attitude_issue> check_attitude(const std::array<double, attitude_component_count>& v) {
    for (int c = 0; c < attitude_component_count; ++c) {
        if (!std::isfinite(v[c])) return attitude_issue{std::string(attitude_column_names[c]), number(v[c]) + " is not finite"};
    }
    const double norm = std::sqrt(at(v, attitude_component::qw) * at(v, attitude_component::qw) +
                                  at(v, attitude_component::qx) * at(v, attitude_component::qx) +
                                  at(v, attitude_component::qy) * at(v, attitude_component::qy) +
                                  at(v, attitude_component::qz) * at(v, attitude_component::qz));
    if (!(std::abs(norm - 1.0) <= unit_quaternion_tolerance)) {
        return attitude_issue{"qw,qx,qy,qz", "the quaternion (" + number(v[0]) + ", " + number(v[1]) + ", " +
                                                 number(v[2]) + ", " + number(v[3]) + ") has norm " + number(norm) +
                                                 ", more than 1e-6 from 1 (within 1e-6 it is normalised)"};
    }
    const int first_moment = static_cast<int>(attitude_component::I1);
    for (int i = 0; i < 3; ++i) {
        const double m = v[first_moment + i];
        if (!(m > 0.0)) {
            return attitude_issue{std::string(attitude_column_names[first_moment + i]),
                                  "moment of inertia " + number(m) + " kg m^2 is not positive"};
        }
    }
    for (int i = 0; i < 3; ++i) {
        const double m = v[first_moment + i];
        const double others = v[first_moment + (i + 1) % 3] + v[first_moment + (i + 2) % 3];
        if (m > others) {
            return attitude_issue{std::string(attitude_column_names[first_moment + i]),
                                  "moment of inertia " + number(m) + " kg m^2 exceeds the sum " + number(others) +
                                      " of the other two: no rigid body has these principal moments "
                                      "(triangle inequality)"};
        }
    }
    const double damping = at(v, attitude_component::damping);
    if (damping < 0.0) {
        return attitude_issue{"damping", "damping " + number(damping) + " N m s is negative (it would pump energy in)"};
    }
    return std::nullopt;
}

}  // namespace swarmprop::detail
