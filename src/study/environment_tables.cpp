#include "study/environment_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "swarmprop/atmosphere.hpp"
#include "swarmprop/environment.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::study {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Shortest text that reads back as the same double; empty for nan.
std::string csv_number(double x) {
    if (std::isnan(x)) return "";
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x) break;
    }
    return text;
}

std::string metres(double x) {
    if (std::isnan(x)) return "-";
    if (x == 0.0) return "0";
    char text[32];
    if (x >= 1e4) std::snprintf(text, sizeof text, "%.1f km", x / 1000.0);
    else if (x >= 10.0) std::snprintf(text, sizeof text, "%.0f m", x);
    else if (x >= 0.01) std::snprintf(text, sizeof text, "%.2f m", x);
    else std::snprintf(text, sizeof text, "%.1e m", x);
    return text;
}

// "geopotential 8x8 (EGM2008_90.gfc)": the file's name only, so that the
// summary does not carry the directory of the build it came from.
std::string gravity_text(const environment_options& e) {
    const std::string path = e.gravity_model_path.empty() ? default_gravity_model_path() : e.gravity_model_path;
    return "geopotential " + std::to_string(e.geopotential_degree) + "x" + std::to_string(e.geopotential_degree) +
           " (" + std::filesystem::path(path).filename().string() + ")";
}

}  // namespace

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return nan;
    std::sort(values.begin(), values.end());
    const double h = q * double(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - double(lo)) * (values[hi] - values[lo]);
}

std::vector<difference_row> difference_rows(const environment_runs& runs, const environment_population& population) {
    std::vector<difference_row> rows;
    const environment_run& full = runs.runs.at(0);
    const std::size_t n = population.kind_of_lane.size();
    for (std::size_t r = 1; r < runs.runs.size(); ++r) {
        const environment_run& run = runs.runs[r];
        for (std::size_t kind = 0; kind < population.kinds.size(); ++kind) {
            for (std::size_t s = 0; s < run.times.size(); ++s) {
                difference_row row;
                row.force = environment_variant_name(run.variant);
                row.kind = population.kinds[kind];
                row.t = run.times[s];
                std::vector<double> d;
                for (std::size_t i = 0; i < n; ++i) {
                    if (population.kind_of_lane[i] != kind) continue;
                    if (run.lost[s][i] || full.lost[s][i]) {
                        ++row.excluded;
                        continue;
                    }
                    d.push_back(std::hypot(run.x[s][i] - full.x[s][i], run.y[s][i] - full.y[s][i],
                                           run.z[s][i] - full.z[s][i]));
                }
                row.objects = d.size();
                row.median = quantile(d, 0.5);
                row.p90 = quantile(d, 0.9);
                row.max = d.empty() ? nan : *std::max_element(d.begin(), d.end());
                rows.push_back(std::move(row));
            }
        }
    }
    return rows;
}

std::string difference_csv(const std::vector<difference_row>& rows) {
    std::string csv = "force,kind,t_s,objects,excluded,median_m,p90_m,max_m\n";
    for (const difference_row& r : rows)
        csv += r.force + "," + r.kind + "," + csv_number(r.t) + "," + std::to_string(r.objects) + "," +
               std::to_string(r.excluded) + "," + csv_number(r.median) + "," + csv_number(r.p90) + "," +
               csv_number(r.max) + "\n";
    return csv;
}

std::string environment_summary(const environment_settings& settings, const environment_population& population,
                                const environment_runs& runs, const std::vector<difference_row>& rows) {
    const propagator_options& o = settings.full;
    std::string md = "# Environment study: what each force does in one day\n\n";
    char line[512];
    std::snprintf(line, sizeof line,
                  "Method %s, step %g s (integrator row: %g s), %g days, sampled every %g s.\n"
                  "Full model: %s, atmosphere %s, solar radiation pressure, %s%s%s.\n\n",
                  std::string(method(o.method).name).c_str(), settings.step, 0.5 * settings.step,
                  settings.duration / 86400.0, settings.sample_every, gravity_text(o.environment).c_str(),
                  atmosphere_name(o.environment).c_str(), o.forces.moon ? "Moon" : "",
                  o.forces.moon && o.forces.sun ? " and " : "", o.forces.sun ? "Sun" : "");
    md += line;
    md += "| kind | objects |\n|---|---|\n";
    for (std::size_t k = 0; k < population.kinds.size(); ++k) {
        const auto count = std::count(population.kind_of_lane.begin(), population.kind_of_lane.end(), k);
        md += "| " + population.kinds[k] + " | " + std::to_string(count) + " |\n";
    }
    md += "\nPosition difference to the full model after the last step, the force removed (integrator: the\n"
          "full model at half the step, the floor under every other row):\n\n"
          "| force removed | kind | objects | excluded | median | 90th percentile | max |\n"
          "|---|---|---|---|---|---|---|\n";
    const double t_end = runs.runs.at(0).times.back();
    for (const difference_row& r : rows) {
        if (r.t != t_end) continue;
        md += "| " + r.force + " | " + r.kind + " | " + std::to_string(r.objects) + " | " + std::to_string(r.excluded) +
              " | " + metres(r.median) + " | " + metres(r.p90) + " | " + metres(r.max) + " |\n";
    }
    md += "\nWall time per run:";
    for (const environment_run& r : runs.runs) {
        std::snprintf(line, sizeof line, " %s %.1f s;", environment_variant_name(r.variant), r.seconds);
        md += line;
    }
    md.back() = '.';
    md += "\n";
    return md;
}

}  // namespace swarmprop::study
