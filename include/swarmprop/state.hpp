// Structure-of-arrays storage of the linear state of N objects ("lanes").
//
// One 64-byte aligned array per component, each padded to a multiple of
// `lane_padding` lanes (the widest SIMD width, AVX-512: 8 doubles). Pad lanes
// hold a harmless circular orbit with status `padding`; kernels compute them
// masked and store them back unchanged, so padding never changes a result.
//
// Units: metres, metres per second, metres per second squared. Frame: centred
// on the central body (Earth), non-rotating, axes of the ICRF/J2000 equator.
//
// Optional rotational state (SPEC section 5): one more array per
// attitude_component, allocated only when some lane has attitude
// (enable_attitude, set_attitude); a state without them costs nothing extra.
// In such a state a lane has attitude when its moments of inertia are
// non-zero; the others hold q = (1,0,0,0) and zeros and are not rotated.
//
// Optional area-to-mass ratios (SPEC section 8): one more array per
// area_mass_component, allocated the same way (enable_area_mass,
// set_area_mass); lanes without a value, and pad lanes, hold 0 (no force).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "swarmprop/export.hpp"
#include "swarmprop/lane_status.hpp"

namespace swarmprop {

// A quaternion is accepted as unit when | |q| - 1 | <= this; it is then
// normalised (set_attitude, the CSV reader). The propagator refuses lanes
// beyond it.
inline constexpr double unit_quaternion_tolerance = 1e-6;

// The rotational state of one lane.
struct rigid_body_state {
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to inertial
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();        // rad/s, body principal axes
    Eigen::Vector3d inertia = Eigen::Vector3d::Zero();                 // principal moments, kg m^2
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();                  // tau0, N m, body axes
    double damping = 0.0;  // gravity-gradient damping d, N m s: torque -d omega
};

class SWARMPROP_API swarm_state {
public:
    static constexpr std::size_t lane_padding = 8;
    static constexpr std::size_t alignment_bytes = 64;

    explicit swarm_state(std::size_t lanes = 0);
    swarm_state(const swarm_state& other);
    swarm_state& operator=(const swarm_state& other);
    swarm_state(swarm_state&&) noexcept;
    swarm_state& operator=(swarm_state&&) noexcept;
    ~swarm_state();

    // Number of objects, and of lanes including padding.
    std::size_t size() const noexcept { return m_size; }
    std::size_t padded_size() const noexcept { return m_padded; }

    // Changes the number of objects, keeping the first min(old, new) lanes.
    // New lanes are at rest at the origin with status `ok`: set them before use.
    void resize(std::size_t lanes);

    // Component arrays: padded_size() elements, 64-byte aligned.
    double* data(component c) noexcept { return m_data + index(c) * m_padded; }
    const double* data(component c) const noexcept { return m_data + index(c) * m_padded; }
    std::span<double> values(component c) noexcept { return {data(c), m_size}; }
    std::span<const double> values(component c) const noexcept { return {data(c), m_size}; }

    lane_status* status_data() noexcept { return m_status; }
    const lane_status* status_data() const noexcept { return m_status; }
    lane_status status(std::size_t lane) const noexcept { return m_status[lane]; }
    void set_status(std::size_t lane, lane_status s) noexcept { m_status[lane] = s; }

    Eigen::Vector3d position(std::size_t lane) const noexcept;
    Eigen::Vector3d velocity(std::size_t lane) const noexcept;
    Eigen::Vector3d extra_acceleration(std::size_t lane) const noexcept;
    void set_position(std::size_t lane, const Eigen::Vector3d& r) noexcept;
    void set_velocity(std::size_t lane, const Eigen::Vector3d& v) noexcept;
    void set_extra_acceleration(std::size_t lane, const Eigen::Vector3d& a0) noexcept;
    // Position and velocity at once; resets the status to `ok`.
    void set_lane(std::size_t lane, const Eigen::Vector3d& r, const Eigen::Vector3d& v) noexcept;

    // Bytes held by all arrays (including padding), for memory budgets.
    std::size_t bytes() const noexcept;

    // --- rotational state ---
    bool has_attitude_arrays() const noexcept { return m_attitude != nullptr; }
    // Allocates the attitude arrays (no lane has attitude yet); no-op if there.
    void enable_attitude();
    // The arrays (padded_size() elements); only when has_attitude_arrays().
    double* data(attitude_component c) noexcept { return m_attitude + attitude_index(c) * m_padded; }
    const double* data(attitude_component c) const noexcept {
        return m_attitude + attitude_index(c) * m_padded;
    }
    std::span<double> values(attitude_component c) noexcept { return {data(c), m_size}; }
    std::span<const double> values(attitude_component c) const noexcept { return {data(c), m_size}; }
    // Whether lane carries attitude (arrays present and a non-zero moment).
    bool has_attitude(std::size_t lane) const noexcept;
    // The lane's rotational state (identity and zeros for a lane without).
    rigid_body_state attitude(std::size_t lane) const noexcept;
    // Gives the lane attitude (allocating the arrays if needed), with the
    // quaternion normalised. Throws input_error naming the lane and the value
    // for a non-finite value, a quaternion more than unit_quaternion_tolerance
    // from unit length, moments that are not positive or violate the triangle
    // inequality, or a negative damping.
    void set_attitude(std::size_t lane, const rigid_body_state& body);
    // Takes the attitude away from a lane (it is then not rotated).
    void clear_attitude(std::size_t lane) noexcept;

    // --- area-to-mass ratios (drag, solar radiation pressure) ---
    bool has_area_mass_arrays() const noexcept { return m_area_mass != nullptr; }
    // Allocates the arrays (every lane 0); no-op if there.
    void enable_area_mass();
    // The arrays (padded_size() elements); only when has_area_mass_arrays().
    double* data(area_mass_component c) noexcept { return m_area_mass + area_mass_index(c) * m_padded; }
    const double* data(area_mass_component c) const noexcept {
        return m_area_mass + area_mass_index(c) * m_padded;
    }
    std::span<double> values(area_mass_component c) noexcept { return {data(c), m_size}; }
    std::span<const double> values(area_mass_component c) const noexcept { return {data(c), m_size}; }
    // Sets the lane's C_D A / m and C_R A / m (m^2/kg), allocating the arrays
    // if needed (not for two zeros when they are absent: nothing to store).
    // Throws input_error naming the lane and the value for a negative or
    // non-finite value, or a lane out of range.
    void set_area_mass(std::size_t lane, double cd_area_mass, double cr_area_mass);

private:
    static constexpr int index(component c) noexcept { return static_cast<int>(c); }
    static constexpr int attitude_index(attitude_component c) noexcept { return static_cast<int>(c); }
    static constexpr int area_mass_index(area_mass_component c) noexcept { return static_cast<int>(c); }
    void allocate(std::size_t lanes);
    void fill_padding() noexcept;
    void fill_no_attitude(std::size_t first, std::size_t last) noexcept;

    std::size_t m_size = 0;
    std::size_t m_padded = 0;
    double* m_data = nullptr;  // component_count * m_padded doubles
    lane_status* m_status = nullptr;
    double* m_attitude = nullptr;  // attitude_component_count * m_padded doubles, or null
    double* m_area_mass = nullptr;  // area_mass_component_count * m_padded doubles, or null
};

}  // namespace swarmprop
