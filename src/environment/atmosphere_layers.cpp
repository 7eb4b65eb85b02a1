#include "environment/atmosphere_layers.hpp"

#include <cmath>
#include <limits>

#include "environment/exponential_atmosphere.hpp"
#include "environment/harris_priester.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

namespace {

std::string number_text(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

}  // namespace

atmosphere_layers::atmosphere_layers(const environment_options& environment, const std::string& origin) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    m_field.floor = -inf;
    m_field.ceiling = inf;
    auto take = [&](const exponential_atmosphere& model) {
        for (const exponential_layer& l : model.layers()) {
            m_height.push_back(l.base_height);
            m_density.push_back(l.base_density);
            m_inverse_scale.push_back(1.0 / l.scale_height);
        }
    };
    switch (environment.atmosphere) {
        case atmosphere_model::off:
            throw input_error(origin + ": no atmosphere (off) has no layers");
        case atmosphere_model::exponential:
            take(vallado_atmosphere());
            m_name = "exponential (Vallado 2013, Table 8-4)";
            break;
        case atmosphere_model::table:
            take(read_atmosphere_table(environment.atmosphere_table_path));
            m_name = "table " + environment.atmosphere_table_path;
            break;
        case atmosphere_model::harris_priester: {
            const double n = environment.harris_priester_exponent;
            if (!(n >= 2.0 && n <= 12.0) || std::floor(n / 2.0) != n / 2.0)
                throw input_error(origin + ": Harris-Priester exponent " + number_text(n) +
                                  ": must be an even whole number from 2 to 12 (cos^n(psi/2))");
            const auto rows = harris_priester_table();
            constexpr double g_per_km3 = 1e-12;  // kg/m^3
            for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
                const double dh = (rows[i + 1].h_km - rows[i].h_km) * 1e3;
                m_height.push_back(rows[i].h_km * 1e3);
                m_density.push_back(g_per_km3 * rows[i].rho_min);
                m_inverse_scale.push_back(std::log(rows[i].rho_min / rows[i + 1].rho_min) / dh);
                m_density_max.push_back(g_per_km3 * rows[i].rho_max);
                m_inverse_scale_max.push_back(std::log(rows[i].rho_max / rows[i + 1].rho_max) / dh);
            }
            m_field.floor = rows.front().h_km * 1e3;
            m_field.ceiling = rows.back().h_km * 1e3;
            m_field.bulge_power = int(n / 2.0);
            m_name = "harris-priester (Montenbruck & Gill 2000, Table 3.8, n = " + number_text(n) + ")";
            break;
        }
    }
    m_field.layers = m_height.size();
    m_field.base_height = m_height.data();
    m_field.base_density = m_density.data();
    m_field.inverse_scale = m_inverse_scale.data();
    m_field.base_density_max = m_density_max.empty() ? nullptr : m_density_max.data();
    m_field.inverse_scale_max = m_inverse_scale_max.empty() ? nullptr : m_inverse_scale_max.data();
}

}  // namespace swarmprop::detail
