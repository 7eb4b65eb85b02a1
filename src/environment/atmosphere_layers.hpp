// The run's atmosphere in the form the kernels read (kernels/kernel_api.hpp,
// atmosphere_field), built once per propagator from environment_options:
// the exponential model of Vallado (2013) or a user's table as they are,
// Harris-Priester's two profiles as exponential layers between the rows of
// its table (M&G 2000, eq. 3.104: between rows i and i+1 each profile is
// rho_i exp(-(h - h_i)/H_i), H_i = (h_{i+1} - h_i) / ln(rho_i / rho_{i+1})).
// Internal.
#pragma once

#include <string>
#include <vector>

#include "kernel_api.hpp"
#include "swarmprop/environment.hpp"

namespace swarmprop::detail {

class atmosphere_layers {
public:
    // Throws input_error for an unreadable or malformed table file (naming
    // it and the line) or a Harris-Priester exponent that is not an even
    // whole number from 2 to 12 (`origin` names the option).
    atmosphere_layers(const environment_options& environment, const std::string& origin);

    const kernels::atmosphere_field& field() const noexcept { return m_field; }
    // "exponential (Vallado 2013, Table 8-4)" etc., for summaries.
    const std::string& name() const noexcept { return m_name; }

private:
    std::vector<double> m_height, m_density, m_inverse_scale, m_density_max, m_inverse_scale_max;
    kernels::atmosphere_field m_field{};
    std::string m_name;
};

}  // namespace swarmprop::detail
