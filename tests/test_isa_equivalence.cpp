// Every ISA the host supports gives the scalar path's result: bit-identical for
// the FMA ISAs (avx2, avx512), and within rounding for sse2, which has no FMA.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "population.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

swarm_state run(method_id m, isa which, bool third_bodies, std::size_t lanes = 203) {
    swarm_state s = test::mixed_population(lanes);
    propagator_options opt;
    opt.method = m;
    opt.kernel_isa = which;
    opt.forces.moon = opt.forces.sun = third_bodies;
    opt.threads = 1;
    propagator(opt).propagate(s, 100.0, 1234.5, 60.0);
    return s;
}

double max_relative_difference(const swarm_state& a, const swarm_state& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, (a.position(i) - b.position(i)).norm() / a.position(i).norm());
        worst = std::max(worst, (a.velocity(i) - b.velocity(i)).norm() / a.velocity(i).norm());
    }
    return worst;
}

bool bit_identical(const swarm_state& a, const swarm_state& b) {
    for (int c = 0; c < 6; ++c) {
        const auto comp = static_cast<component>(c);
        if (std::memcmp(a.data(comp), b.data(comp), sizeof(double) * a.size()) != 0) return false;
    }
    return std::memcmp(a.status_data(), b.status_data(), a.size()) == 0;
}

}  // namespace

TEST_CASE("all supported ISAs agree with the scalar path", "[isa]") {
    for (const isa which : supported_isas()) {
        if (which == isa::scalar) continue;
        for (const method_info& m : method_registry()) {
            for (const bool bodies : {false, true}) {
                DYNAMIC_SECTION(isa_name(which) << " " << m.name << (bodies ? " earth,moon,sun" : " earth")) {
                    const swarm_state ref = run(m.id, isa::scalar, bodies);
                    const swarm_state got = run(m.id, which, bodies);
                    if (which == isa::sse2) {
                        CHECK(max_relative_difference(ref, got) < 1e-12);
                    } else {
                        CHECK(bit_identical(ref, got));
                    }
                }
            }
        }
    }
}

TEST_CASE("an ISA the CPU lacks, one not built or an unknown name is a clear error", "[isa]") {
    CHECK_FALSE(parse_isa("avx1024").has_value());
    for (int i = 0; i < isa_count; ++i) {
        const isa which = static_cast<isa>(i);
        propagator_options opt;
        opt.kernel_isa = which;
        if (isa_supported(which))
            CHECK_NOTHROW(propagator(opt));
        else if (!isa_built(which))  // a build with SWARMPROP_ISAS set
            CHECK_THROWS_WITH(propagator(opt), Catch::Contains("not built into this library"));
        else
            CHECK_THROWS_WITH(propagator(opt), Catch::Contains("not supported by this CPU"));
    }
}

TEST_CASE("SWARMPROP_FORCE_ISA picks the default ISA and rejects what it cannot run", "[isa]") {
    const char* before = std::getenv("SWARMPROP_FORCE_ISA");
    const std::string saved = before ? before : "";
    ::unsetenv("SWARMPROP_FORCE_ISA");
    CHECK(default_isa() == best_isa());
    for (const isa which : supported_isas()) {
        ::setenv("SWARMPROP_FORCE_ISA", std::string(isa_name(which)).c_str(), 1);
        CHECK(default_isa() == which);
        CHECK(propagator(propagator_options{}).kernel_isa() == which);
    }
    ::setenv("SWARMPROP_FORCE_ISA", "avx9000", 1);
    CHECK_THROWS_WITH(default_isa(), Catch::Contains("SWARMPROP_FORCE_ISA=avx9000") && Catch::Contains("unknown ISA"));
    if (before)
        ::setenv("SWARMPROP_FORCE_ISA", saved.c_str(), 1);
    else
        ::unsetenv("SWARMPROP_FORCE_ISA");
}
