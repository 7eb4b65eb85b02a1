// The CLI against an independent implementation of the same formulas
// (tests/reference_integrators.hpp): for every method of the registry, a dozen
// two-body objects (LEO, SSO, Molniya, GPS, GEO, GTO, random) are propagated
// for one day by `swarmprop propagate --bodies earth` and by the reference,
// and the two final states must agree object by object to well below a
// millimetre (issue: "two-body results after one day agree to well below a
// millimetre").
//
// What is compared is implementation against implementation for the same
// scheme and step, not either against the exact orbit: Euler at 2 s ends
// thousands of kilometres from the true sun-synchronous orbit, RK4 at 60 s
// kilometres from the true 400 km orbit, but both implementations make the
// same truncation error. What remains is rounding: the kernels fuse
// multiply-adds (AVX2/AVX-512/scalar) or not (SSE2), use the simplified form
// of the polynomial methods, merge adjacent leapfrog drifts and sum in another
// order. One ulp of |r| (~1e-9 m in LEO) per step is then amplified by the
// orbit itself - a change of the energy becomes an along-track drift growing
// with the number of revolutions, so the LEO objects dominate.
//
// Measured (x86-64 with AVX-512, one day, the population and steps below):
//  - CLI vs reference, every ISA (scalar/avx2/avx512 agree bitwise; sse2 is
//    unfused): worst 2.3e-5 m / 2.5e-8 m/s over all methods (euler, sy4, sy6
//    worst); high-order RK and Q ~4e-6..8e-6 m.
//  - The reference against itself compiled with -march=native
//    -ffp-contract=fast (fusion is the only change): up to 3.2e-5 m /
//    2.4e-8 m/s (sy8), i.e. the CLI-vs-reference differences are exactly the
//    size of "fused vs unfused" alone.
//  - The reference with x(0) moved by one ulp (~1e-9 m): 4e-6..2.5e-5 m after
//    one day, an amplification of ~1e4 of an initial rounding error. Euler is
//    not special here: at h = 2 s its unstable error growth, ~exp(T h n^2 / 2),
//    is a factor ~1.1 over the day.
// So the bounds (1e-4 m, 1e-7 m/s) sit a factor ~3-4 above the rounding floor
// and a factor 10 below the "well below a millimetre". They are not
// generous towards real errors: changing one coefficient of the RK5 tableau
// by a relative 1e-9 moves the result by 15 m.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "population.hpp"
#include "reference_integrators.hpp"
#include "scratch_files.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/methods.hpp"

extern char** environ;

using namespace swarmprop;

namespace {

namespace fs = std::filesystem;

struct named_object {
    std::string id;
    test::reference::object_state state;
};

constexpr double deg = std::numbers::pi / 180.0;

named_object from_elements(std::string id, const kepler_elements& el,
                           const Eigen::Vector3d& a0 = Eigen::Vector3d::Zero()) {
    const cartesian_state c = to_cartesian(el, constants::mu_earth);
    named_object o;
    o.id = std::move(id);
    o.state.r = c.r;
    o.state.v = c.v;
    o.state.a0 = a0;
    return o;
}

// The test population: the classic orbit types plus a few random ones, two of
// them with a constant extra acceleration.
std::vector<named_object> test_objects() {
    const double R = constants::earth_mean_radius;
    std::vector<named_object> objects;
    objects.push_back(from_elements("leo-400-circular", {R + 400e3, 0.0, 0.0, 0.0, 0.0, 0.3}));
    objects.push_back(
        from_elements("leo-550-inclined", {R + 550e3, 0.001, 53.0 * deg, 40.0 * deg, 90.0 * deg, 1.0}));
    objects.push_back(
        from_elements("sso-800", {R + 800e3, 0.0011, 98.6 * deg, 200.0 * deg, 60.0 * deg, 2.5}));
    {
        const double rp = R + 500e3;
        const double e = 0.74;
        objects.push_back(
            from_elements("molniya", {rp / (1.0 - e), e, 63.4 * deg, 120.0 * deg, 270.0 * deg, 3.0}));
    }
    objects.push_back(from_elements("gps", {26559.7e3, 0.01, 55.0 * deg, 10.0 * deg, 30.0 * deg, 4.0}));
    objects.push_back(from_elements("geo", {42164.17e3, 0.0002, 0.05 * deg, 80.0 * deg, 10.0 * deg, 1.7}));
    {
        const double rp = R + 250e3;
        const double ra = 42164.17e3;
        objects.push_back(from_elements(
            "gto", {(rp + ra) / 2.0, (ra - rp) / (ra + rp), 27.0 * deg, 300.0 * deg, 178.0 * deg, 0.2}));
    }
    test::splitmix64 rng{20240607};
    for (int k = 0; k < 5; ++k) {
        const double rp = R + rng.uniform(300e3, 3000e3);
        const double e = rng.uniform(0.0, 0.6);
        const kepler_elements el{rp / (1.0 - e),          e,
                                 rng.uniform(0.0, std::numbers::pi), rng.uniform(0.0, 2.0 * std::numbers::pi),
                                 rng.uniform(0.0, 2.0 * std::numbers::pi),
                                 rng.uniform(0.0, 2.0 * std::numbers::pi)};
        Eigen::Vector3d a0 = Eigen::Vector3d::Zero();
        if (k == 1) a0 = Eigen::Vector3d(2e-6, -1e-6, 5e-7);
        if (k == 3) a0 = Eigen::Vector3d(-3e-5, 1e-5, 2e-5);
        objects.push_back(from_elements("random-" + std::to_string(k), el, a0));
    }
    return objects;
}

std::string number(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17).ptr;
    return std::string(text, end);
}

// 17 significant digits: the CLI reads back exactly the doubles the reference uses.
std::string objects_csv(const std::vector<named_object>& objects) {
    std::string text = "id,x,y,z,vx,vy,vz,ax0,ay0,az0\n";
    for (const named_object& o : objects) {
        text += o.id;
        for (const Eigen::Vector3d* v : {&o.state.r, &o.state.v, &o.state.a0})
            for (int c = 0; c < 3; ++c) {
                text += ',';
                text += number((*v)[c]);
            }
        text += "\n";
    }
    return text;
}

struct output_row {
    std::string id;
    Eigen::Vector3d r, v;
    std::string status;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return fields;
}

double parse_double(const std::string& text) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(ec == std::errc());
    REQUIRE(end == text.data() + text.size());
    return value;
}

// The CLI's output, read with a parser of our own (it keeps the status column).
std::vector<output_row> read_output(const fs::path& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::string line;
    REQUIRE(std::getline(in, line));
    const std::vector<std::string> header = split(line);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
    for (const char* name : {"id", "x", "y", "z", "vx", "vy", "vz", "status"}) REQUIRE(col.count(name) == 1);
    std::vector<output_row> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const std::vector<std::string> f = split(line);
        REQUIRE(f.size() == header.size());
        output_row row;
        row.id = f[col["id"]];
        row.r = {parse_double(f[col["x"]]), parse_double(f[col["y"]]), parse_double(f[col["z"]])};
        row.v = {parse_double(f[col["vx"]]), parse_double(f[col["vy"]]), parse_double(f[col["vz"]])};
        row.status = f[col["status"]];
        rows.push_back(row);
    }
    return rows;
}

// Runs the CLI (no shell); returns the exit status, stdout/stderr in `dir`.
int run_cli(const fs::path& dir, const std::vector<std::string>& args) {
    std::vector<std::string> storage = {SWARMPROP_CLI_PATH};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    const std::string out_file = (dir / "cli.stdout").string();
    const std::string err_file = (dir / "cli.stderr").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(spawned == 0);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& path) {
    return test::file_bytes(path);
}

// A step suited to the method's order (the 1-day duration is a multiple of each).
double step_for(const method_info& m) {
    if (m.order >= 4) return 60.0;
    if (m.order == 3) return 20.0;
    if (m.order == 2) return 10.0;
    return 2.0;
}

constexpr double duration = 86400.0;
constexpr double position_tolerance = 1e-4;  // m
constexpr double velocity_tolerance = 1e-7;  // m/s

std::string sci(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", x);
    return text;
}

}  // namespace

TEST_CASE("the CLI agrees with an independent reference implementation for every method (two-body, 1 day)",
          "[cli][reference][slow]") {
    const fs::path dir = test::fresh_scratch_dir("test_independent_reference_tmp", "cli");

    const std::vector<named_object> objects = test_objects();
    REQUIRE(objects.size() == 12);
    const fs::path input = dir / "objects.csv";
    {
        std::ofstream out(input, std::ios::binary);
        out << objects_csv(objects);
        REQUIRE(out);
    }

    std::string summary =
        "worst |CLI - reference| after 1 day, two-body, over all objects and ISAs\n"
        "  method  step    |dr| m    |dv| m/s  (object, isa of the worst |dr|)\n";
    for (const method_info& m : method_registry()) {
        const double h = step_for(m);
        const auto n_steps = static_cast<std::size_t>(duration / h);
        REQUIRE(double(n_steps) * h == duration);
        const std::string name(m.name);

        std::vector<test::reference::object_state> reference(objects.size());
        for (std::size_t i = 0; i < objects.size(); ++i) {
            reference[i] = objects[i].state;
            test::reference::propagate(m.id, reference[i], h, n_steps);
        }

        double worst_dr = 0.0, worst_dv = 0.0;
        std::string worst_where;
        // Every kernel this machine can run: the fused ones (scalar, AVX2,
        // AVX-512 give identical bits) and the unfused SSE2 one.
        for (const isa which : supported_isas()) {
            const std::string isa_text(isa_name(which));
            const fs::path output = dir / ("out-" + name + "-" + isa_text + ".csv");
            const int code = run_cli(dir, {"propagate", "--input", input.string(), "--output", output.string(),
                                           "--method", name, "--step", number(h), "--duration", number(duration),
                                           "--bodies", "earth", "--isa", isa_text, "--stabilise", "off"});
            INFO("method " << name << ", step " << h << " s, isa " << isa_text
                           << "; CLI stderr: " << read_text(dir / "cli.stderr"));
            REQUIRE(code == 0);
            const std::vector<output_row> rows = read_output(output);
            REQUIRE(rows.size() == objects.size());
            for (std::size_t i = 0; i < objects.size(); ++i) {
                const test::reference::object_state& ref = reference[i];
                const output_row& row = rows[i];
                const double dr = (row.r - ref.r).norm();
                const double dv = (row.v - ref.v).norm();
                INFO("object " << objects[i].id << ": |dr| = " << sci(dr) << " m, |dv| = " << sci(dv)
                               << " m/s, |r| = " << ref.r.norm() << " m, CLI status " << row.status);
                CHECK(row.id == objects[i].id);
                CHECK(row.status == (ref.ok ? "ok" : "impact"));
                CHECK(dr < position_tolerance);
                CHECK(dv < velocity_tolerance);
                if (dr > worst_dr) {
                    worst_dr = dr;
                    worst_where = objects[i].id + ", " + isa_text;
                }
                worst_dv = std::max(worst_dv, dv);
            }
            fs::remove(output);
        }
        char line[160];
        std::snprintf(line, sizeof line, "  %-6s  %4.0f s  %.2e  %.2e  (%s)\n", name.c_str(), h, worst_dr, worst_dv,
                      worst_where.c_str());
        summary += line;
    }
    WARN(summary);
    fs::remove_all(dir);
}
