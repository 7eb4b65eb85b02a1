// The non-central geopotential, degrees 2..N (SPEC section 8), evaluated in
// the Earth-fixed frame by the V-W recursion of Cunningham (1970) in its
// fully normalised form; internal, scalar: the exact reference that the
// per-lane kernels must reproduce.
//
// Why this recursion: it works with Cartesian x, y, z / r^2 alone (no
// latitude, no 1/cos(latitude)), so it is regular at and near the poles,
// and it needs no trigonometric call (cos m lambda, sin m lambda are built
// by the sectoral step). The unnormalised form is Montenbruck & Gill (2000),
// "Satellite Orbits", sec. 3.2.4, eqs. (3.29)-(3.33); geopotential.cpp states
// the normalised factors and how they follow from it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "environment/gravity_field.hpp"
#include "kernel_api.hpp"

namespace swarmprop::detail {

class geopotential {
public:
    // Degrees 2..degree of `field` (0 or 1: no term, the functions return
    // zero; above field.degree: input_error). Precomputes the recursion's square roots so
    // that an evaluation takes none.
    geopotential(const gravity_field& field, int degree);

    int degree() const noexcept { return m_degree; }

    // grad U at r_itrs (m, Earth-fixed), m/s^2, Earth-fixed axes; r != 0.
    Eigen::Vector3d acceleration(const Eigen::Vector3d& r_itrs) const;

    // U itself (m^2/s^2), the sum of SPEC section 8 over n = 2..degree.
    double potential(const Eigen::Vector3d& r_itrs) const;

    // The field and the precomputed factors as the kernels read them
    // (kernels::geopotential_field; degree() >= 2): pointers into this
    // object, valid while it lives.
    kernels::geopotential_field kernel_view() const noexcept {
        return {m_degree,      m_gm,           m_radius,         m_c.data(),      m_s.data(), m_a.data(),
                m_b.data(),    m_d.data(),     m_f_minus.data(), m_f_plus.data(), m_f_z.data()};
    }

private:
    // V_nm, W_nm (normalised) for n <= top, every m <= n, into the
    // thread's scratch arrays.
    void recurse(const Eigen::Vector3d& r, int top) const;

    double m_gm;
    double m_radius;
    int m_degree;
    std::vector<double> m_c, m_s;  // Cbar, Sbar, triangular (gravity_field::index)
    // Recursion factors for n <= degree + 1 (triangular): V_nm = a z' V_{n-1,m} - b rho V_{n-2,m};
    // sectoral V_mm = d_m (x' V - y' W)_{m-1,m-1}.
    std::vector<double> m_a, m_b, m_d;
    // Acceleration factors for n <= degree (triangular), see geopotential.cpp.
    std::vector<double> m_f_minus, m_f_plus, m_f_z;
};

}  // namespace swarmprop::detail
