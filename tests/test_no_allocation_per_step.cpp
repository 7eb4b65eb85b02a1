// propagate() allocates nothing per step: once a call of a size has run, the
// same call makes no operator-new allocation on one thread, and on two threads
// a 20x longer call makes no more than a short one. Counted by replacing the
// global operator new of this test binary (malloc underneath, so the count is
// the only change for every other test).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "population.hpp"
#include "swarmprop/propagator.hpp"

namespace {
std::atomic<std::size_t> new_calls{0};
}  // namespace

// Every replaceable form, so that each allocation is counted and all of them
// pair malloc with free: replacing only some lets a library's nothrow or
// array new come from the runtime's allocator and reach our free (which
// AddressSanitizer reports as an alloc-dealloc mismatch).
namespace {
void* counted_malloc(std::size_t n) noexcept {
    new_calls.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned(std::size_t n, std::align_val_t alignment) noexcept {
    new_calls.fetch_add(1, std::memory_order_relaxed);
    const std::size_t a = static_cast<std::size_t>(alignment);
    // aligned_alloc wants a size that is a multiple of the alignment.
    return std::aligned_alloc(a, (n == 0 ? a : (n + a - 1) / a * a));
}
}  // namespace

void* operator new(std::size_t n) {
    if (void* p = counted_malloc(n)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    if (void* p = counted_malloc(n)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return counted_malloc(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return counted_malloc(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    if (void* p = counted_aligned(n, a)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
    if (void* p = counted_aligned(n, a)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return counted_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return counted_aligned(n, a);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}

using namespace swarmprop;

namespace {

// operator-new calls made by one propagate() of `steps` steps of 30 s.
std::size_t allocations_of(const propagator& prop, swarm_state& s, double t0, std::size_t steps) {
    const std::size_t before = new_calls.load();
    prop.propagate(s, t0, 30.0 * double(steps), 30.0);
    return new_calls.load() - before;
}

}  // namespace

TEST_CASE("propagate allocates nothing per step", "[memory][slow]") {
    for (const bool third_bodies : {false, true}) {
        for (const method_id m : {method_id::rk4, method_id::rk8, method_id::sy8}) {
            INFO("method " << method(m).name << ", third bodies " << third_bodies);
            propagator_options opt;
            opt.method = m;
            opt.forces.moon = opt.forces.sun = third_bodies;
            swarm_state s = test::mixed_population(3000);

            opt.threads = 1;
            const propagator serial(opt);
            // The longest call first: later calls reuse its buffers. 3,000 steps
            // of RK8 with Moon and Sun span three stage chunks.
            allocations_of(serial, s, 0.0, 3000);
            REQUIRE(allocations_of(serial, s, 1e5, 3000) == 0);
            REQUIRE(allocations_of(serial, s, 2e5, 150) == 0);
            REQUIRE(allocations_of(serial, s, 3e5, 1) == 0);

            opt.threads = 2;
            const propagator parallel(opt);
            allocations_of(parallel, s, 4e5, 3000);
            const std::size_t short_call = allocations_of(parallel, s, 5e5, 150);
            REQUIRE(allocations_of(parallel, s, 6e5, 3000) <= short_call);
        }
    }
}
