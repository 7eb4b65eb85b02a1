#include "swarmprop/state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>

#include "area_mass_checks.hpp"
#include "attitude_checks.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop {

const char* lane_status_name(lane_status s) noexcept {
    switch (s) {
        case lane_status::ok:
            return "ok";
        case lane_status::nonfinite:
            return "nonfinite";
        case lane_status::impact:
            return "impact";
        case lane_status::decayed:
            return "decayed";
        case lane_status::sgp4_mean_eccentricity:
            return "sgp4_mean_eccentricity";
        case lane_status::sgp4_mean_motion:
            return "sgp4_mean_motion";
        case lane_status::sgp4_perturbed_eccentricity:
            return "sgp4_perturbed_eccentricity";
        case lane_status::sgp4_semi_latus_rectum:
            return "sgp4_semi_latus_rectum";
        case lane_status::sgp4_suborbital:
            return "sgp4_suborbital";
        case lane_status::sgp4_decayed:
            return "sgp4_decayed";
        case lane_status::padding:
            return "padding";
    }
    return "unknown";
}

namespace {

std::size_t round_up(std::size_t n, std::size_t m) {
    return (n + m - 1) / m * m;
}

void* aligned_bytes(std::size_t bytes) {
    if (bytes == 0) return nullptr;
    void* p = std::aligned_alloc(swarm_state::alignment_bytes, round_up(bytes, swarm_state::alignment_bytes));
    if (p == nullptr) throw std::bad_alloc();
    return p;
}

// The orbit given to pad lanes: circular, 7000 km, so that masked arithmetic on
// them stays finite and cheap (no denormals, no division by zero).
constexpr double pad_radius = 7.0e6;
constexpr double pad_speed = 7546.05;

// "No event" compares equal to itself (unlike NaN), so that states compare
// component by component as before.
constexpr double no_event = std::numeric_limits<double>::infinity();

}  // namespace

swarm_state::swarm_state(std::size_t lanes) {
    allocate(lanes);
}

swarm_state::swarm_state(const swarm_state& other) {
    allocate(other.m_size);
    if (m_padded == 0) return;
    std::memcpy(m_data, other.m_data, sizeof(double) * component_count * m_padded);
    std::memcpy(m_status, other.m_status, m_padded);
    if (other.m_attitude != nullptr) {
        enable_attitude();
        std::memcpy(m_attitude, other.m_attitude, sizeof(double) * attitude_component_count * m_padded);
    }
    if (other.m_area_mass != nullptr) {
        enable_area_mass();
        std::memcpy(m_area_mass, other.m_area_mass, sizeof(double) * area_mass_component_count * m_padded);
    }
}

swarm_state& swarm_state::operator=(const swarm_state& other) {
    if (this != &other) {
        swarm_state copy(other);
        *this = std::move(copy);
    }
    return *this;
}

swarm_state::swarm_state(swarm_state&& other) noexcept
    : m_size(other.m_size),
      m_padded(other.m_padded),
      m_data(other.m_data),
      m_status(other.m_status),
      m_attitude(other.m_attitude),
      m_area_mass(other.m_area_mass) {
    other.m_size = other.m_padded = 0;
    other.m_data = nullptr;
    other.m_status = nullptr;
    other.m_attitude = nullptr;
    other.m_area_mass = nullptr;
}

swarm_state& swarm_state::operator=(swarm_state&& other) noexcept {
    std::swap(m_size, other.m_size);
    std::swap(m_padded, other.m_padded);
    std::swap(m_data, other.m_data);
    std::swap(m_status, other.m_status);
    std::swap(m_attitude, other.m_attitude);
    std::swap(m_area_mass, other.m_area_mass);
    return *this;
}

swarm_state::~swarm_state() {
    std::free(m_data);
    std::free(m_status);
    std::free(m_attitude);
    std::free(m_area_mass);
}

void swarm_state::allocate(std::size_t lanes) {
    const std::size_t padded = round_up(lanes, lane_padding);
    auto* data = static_cast<double*>(aligned_bytes(sizeof(double) * component_count * padded));
    lane_status* status = nullptr;
    try {
        status = static_cast<lane_status*>(aligned_bytes(padded));
    } catch (...) {
        std::free(data);
        throw;
    }
    if (padded > 0) {
        std::fill_n(data, component_count * padded, 0.0);
        std::fill_n(data + int(component::event_time) * padded, padded, no_event);
        std::fill_n(status, padded, lane_status::ok);
    }
    std::free(m_data);
    std::free(m_status);
    std::free(m_attitude);
    std::free(m_area_mass);
    m_attitude = nullptr;
    m_area_mass = nullptr;
    m_data = data;
    m_status = status;
    m_size = lanes;
    m_padded = padded;
    fill_padding();
}

void swarm_state::fill_padding() noexcept {
    for (std::size_t i = m_size; i < m_padded; ++i) {
        for (int c = 0; c < component_count; ++c) m_data[c * m_padded + i] = 0.0;
        data(component::event_time)[i] = no_event;
        data(component::x)[i] = pad_radius;
        data(component::vy)[i] = pad_speed;
        m_status[i] = lane_status::padding;
    }
    fill_no_attitude(m_size, m_padded);
    if (m_area_mass != nullptr) {
        for (int c = 0; c < area_mass_component_count; ++c)
            std::fill(m_area_mass + c * m_padded + m_size, m_area_mass + (c + 1) * m_padded, 0.0);
    }
}

// Lanes [first, last) without attitude: q = identity, everything else 0.
void swarm_state::fill_no_attitude(std::size_t first, std::size_t last) noexcept {
    if (m_attitude == nullptr) return;
    for (int c = 0; c < attitude_component_count; ++c) {
        const double value = c == attitude_index(attitude_component::qw) ? 1.0 : 0.0;
        std::fill(m_attitude + c * m_padded + first, m_attitude + c * m_padded + last, value);
    }
}

void swarm_state::enable_attitude() {
    if (m_attitude != nullptr || m_padded == 0) {
        if (m_attitude == nullptr) m_attitude = static_cast<double*>(aligned_bytes(alignment_bytes));
        return;
    }
    m_attitude = static_cast<double*>(aligned_bytes(sizeof(double) * attitude_component_count * m_padded));
    fill_no_attitude(0, m_padded);
}

bool swarm_state::has_attitude(std::size_t i) const noexcept {
    if (m_attitude == nullptr) return false;
    return data(attitude_component::I1)[i] != 0.0 || data(attitude_component::I2)[i] != 0.0 ||
           data(attitude_component::I3)[i] != 0.0;
}

rigid_body_state swarm_state::attitude(std::size_t i) const noexcept {
    rigid_body_state b;
    if (!has_attitude(i)) return b;
    auto at = [&](attitude_component c) { return data(c)[i]; };
    using a = attitude_component;
    b.orientation = Eigen::Quaterniond(at(a::qw), at(a::qx), at(a::qy), at(a::qz));
    b.angular_velocity = {at(a::wx), at(a::wy), at(a::wz)};
    b.inertia = {at(a::I1), at(a::I2), at(a::I3)};
    b.torque = {at(a::tx), at(a::ty), at(a::tz)};
    b.damping = at(a::damping);
    return b;
}

void swarm_state::set_attitude(std::size_t i, const rigid_body_state& b) {
    const Eigen::Quaterniond& q = b.orientation;
    std::array<double, attitude_component_count> v{q.w(),
                                                   q.x(),
                                                   q.y(),
                                                   q.z(),
                                                   b.angular_velocity.x(),
                                                   b.angular_velocity.y(),
                                                   b.angular_velocity.z(),
                                                   b.inertia.x(),
                                                   b.inertia.y(),
                                                   b.inertia.z(),
                                                   b.torque.x(),
                                                   b.torque.y(),
                                                   b.torque.z(),
                                                   b.damping};
    if (i >= m_size)
        throw input_error("set_attitude: lane " + std::to_string(i) + " of " + std::to_string(m_size));
    if (const auto issue = detail::check_attitude(v)) {
        throw input_error("set_attitude(lane " + std::to_string(i) + "): " + issue->column + ": " +
                          issue->message);
    }
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    for (int c = 0; c < 4; ++c) v[c] /= norm;
    enable_attitude();
    for (int c = 0; c < attitude_component_count; ++c) m_attitude[c * m_padded + i] = v[c];
}

void swarm_state::clear_attitude(std::size_t i) noexcept {
    fill_no_attitude(i, i + 1);
}

void swarm_state::enable_area_mass() {
    if (m_area_mass != nullptr) return;
    if (m_padded == 0) {  // a non-null marker, as for attitude: "the arrays exist"
        m_area_mass = static_cast<double*>(aligned_bytes(alignment_bytes));
        return;
    }
    m_area_mass = static_cast<double*>(aligned_bytes(sizeof(double) * area_mass_component_count * m_padded));
    std::fill_n(m_area_mass, area_mass_component_count * m_padded, 0.0);
}

void swarm_state::set_area_mass(std::size_t i, double cd_area_mass, double cr_area_mass) {
    if (i >= m_size)
        throw input_error("set_area_mass: lane " + std::to_string(i) + " of " + std::to_string(m_size));
    const double values[area_mass_component_count] = {cd_area_mass, cr_area_mass};
    for (int c = 0; c < area_mass_component_count; ++c) {
        if (const auto issue = detail::check_area_mass(values[c])) {
            throw input_error("set_area_mass(lane " + std::to_string(i) + "): " +
                              std::string(detail::area_mass_column_names[c]) + ": " + *issue);
        }
    }
    if (m_area_mass == nullptr && cd_area_mass == 0.0 && cr_area_mass == 0.0) return;
    enable_area_mass();
    data(area_mass_component::cd_area_mass)[i] = cd_area_mass;
    data(area_mass_component::cr_area_mass)[i] = cr_area_mass;
}

void swarm_state::resize(std::size_t lanes) {
    swarm_state next(lanes);
    const std::size_t keep = std::min(lanes, m_size);
    for (int c = 0; c < component_count; ++c)
        std::copy_n(data(static_cast<component>(c)), keep, next.data(static_cast<component>(c)));
    std::copy_n(m_status, keep, next.m_status);
    if (m_attitude != nullptr) {
        next.enable_attitude();
        for (int c = 0; c < attitude_component_count; ++c)
            std::copy_n(m_attitude + c * m_padded, keep, next.m_attitude + c * next.m_padded);
    }
    if (m_area_mass != nullptr) {
        next.enable_area_mass();
        if (next.m_padded > 0 && m_padded > 0) {
            for (int c = 0; c < area_mass_component_count; ++c)
                std::copy_n(m_area_mass + c * m_padded, keep, next.m_area_mass + c * next.m_padded);
        }
    }
    *this = std::move(next);
}

Eigen::Vector3d swarm_state::position(std::size_t i) const noexcept {
    return {data(component::x)[i], data(component::y)[i], data(component::z)[i]};
}
Eigen::Vector3d swarm_state::velocity(std::size_t i) const noexcept {
    return {data(component::vx)[i], data(component::vy)[i], data(component::vz)[i]};
}
Eigen::Vector3d swarm_state::extra_acceleration(std::size_t i) const noexcept {
    return {data(component::ax0)[i], data(component::ay0)[i], data(component::az0)[i]};
}
void swarm_state::set_position(std::size_t i, const Eigen::Vector3d& r) noexcept {
    data(component::x)[i] = r.x();
    data(component::y)[i] = r.y();
    data(component::z)[i] = r.z();
}
void swarm_state::set_velocity(std::size_t i, const Eigen::Vector3d& v) noexcept {
    data(component::vx)[i] = v.x();
    data(component::vy)[i] = v.y();
    data(component::vz)[i] = v.z();
}
void swarm_state::set_extra_acceleration(std::size_t i, const Eigen::Vector3d& a0) noexcept {
    data(component::ax0)[i] = a0.x();
    data(component::ay0)[i] = a0.y();
    data(component::az0)[i] = a0.z();
}
void swarm_state::set_lane(std::size_t i, const Eigen::Vector3d& r, const Eigen::Vector3d& v) noexcept {
    set_position(i, r);
    set_velocity(i, v);
    m_status[i] = lane_status::ok;
    data(component::event_time)[i] = no_event;
}

std::size_t swarm_state::bytes() const noexcept {
    const std::size_t attitude = m_attitude != nullptr ? sizeof(double) * attitude_component_count : 0;
    const std::size_t area_mass = m_area_mass != nullptr ? sizeof(double) * area_mass_component_count : 0;
    return m_padded * (sizeof(double) * component_count + sizeof(lane_status) + attitude + area_mass);
}

}  // namespace swarmprop
