// Third-body positions at the stage times, interpolated between ERFA nodes
// (internal).
//
// ERFA's series cost ~28 us per call (eraEpv00 + eraMoon98); an RK8 step needs
// 13 stage times, so evaluating them directly costs more than propagating
// thousands of lanes. Instead ERFA is evaluated at nodes every
// `node_spacing` seconds of absolute time (multiples of it after the epoch,
// so the values never depend on where a run starts or how it is split), and
// between nodes k and k+1 the positions follow the quintic Lagrange
// polynomial through nodes k-2 .. k+3. Its error is about
// |w(tau)|max / 6! * spacing^6 * |d^6 r/dt^6| ~ 3.5/720 * 1800^6 * r n^6
// ~ 2e-8 m for the Moon (n = 2.66e-6 rad/s), far below ERFA's own accuracy
// (~km); tests/test_body_ephemeris.cpp measures it. (ERFA's velocities are not
// used: eraMoon98's are not the exact derivative of its positions, and a
// Hermite interpolant built on them was off by 0.5 m.)
#pragma once

#include <array>
#include <cstdint>
#include <mutex>

#include "ephemeris.hpp"
#include "kernel_api.hpp"
#include "node_interpolation.hpp"

namespace swarmprop::detail {

class body_ephemeris {
public:
    static constexpr double node_spacing = 1800.0;  // s

    explicit body_ephemeris(const force_model& model) : m_model(model) {}

    // Geocentric positions (m) at t seconds after the epoch. Thread-safe.
    third_body_positions at(double t_seconds) const;

private:
    force_model m_model;
    mutable std::mutex m_mutex;
    mutable node_cache<third_body_positions> m_nodes;  // node index k: t = k * node_spacing
};

// Everything the kernels need at one evaluation time t (seconds after the
// epoch): the model's third-body positions, their GM and the indirect term
// mu_b r_b/|r_b|^3 (SPEC section 1). All zero for the two-body problem.
kernels::stage_bodies stage_bodies_at(const force_model& forces, const body_ephemeris& ephemeris, double t);

}  // namespace swarmprop::detail
