// Runs a block of steps over a range of lanes, a tile of SIMD batches at a
// time (kernels/tile_runner.hpp): each batch is loaded once, advanced through
// every step of the block in registers, checked once per block (with an exact
// replay of a tile with a failed lane) and stored once. A lane that fails
// (non-finite, or inside the central body) is frozen at its last good state
// and gets a status; its neighbours in the batch go on untouched. Pad lanes
// are masked like frozen lanes.
#pragma once

#include <cstddef>

#include "kernel_api.hpp"
#include "tile_runner.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <method_id M, int NB, class V, lane_modes Modes, class AttStep>
std::size_t replay_checked(const lane_arrays& lanes, std::size_t begin, std::size_t end,
                           const step_block& block) noexcept;

// Lanes [begin, end) through the block, tile by tile. With deferred checks a
// tile in which some lane failed is not stored: it is run through the block
// again from the unchanged arrays with a check after every step (the same lane
// order, since order_tile_lanes reads only those arrays, and the same
// arithmetic), so the failed lane keeps its last good state with the same bits
// as if checked every step, and is masked from then on. Rare: a lane fails once.
template <method_id M, int NB, class V, lane_modes Modes, class AttStep, lane_checks Checks>
inline std::size_t run_tiles(const lane_arrays& lanes, std::size_t begin, std::size_t end,
                             const step_block& block) noexcept {
    using tile_type = tile_runner<M, NB, V, Modes, AttStep, Checks>;
    tile_type tile(lanes, block);
    std::size_t failed = 0;
    for (std::size_t first = begin; first < end; first += tile_type::capacity) {
        const bool any_alive = tile.load(first, end);
        for (std::size_t n = 0; any_alive && n < block.n_steps; ++n) tile.step(n);
        if constexpr (Checks == lane_checks::end_of_block) {
            if (tile.some_lane_failed()) {
                const std::size_t tile_end =
                    end - first < tile_type::capacity ? end : first + tile_type::capacity;
                failed += replay_checked<M, NB, V, Modes, AttStep>(lanes, first, tile_end, block);
                continue;
            }
        }
        failed += tile.store();
    }
    return failed;
}

// The replay, out of line and through GCC's normal inliner: inlined into the
// common path it would slow that (stabilised RK4 ~20%), and flattened it would
// double the kernels' compile time for a path that runs once per failed lane.
template <method_id M, int NB, class V, lane_modes Modes, class AttStep>
[[gnu::noinline]] std::size_t replay_checked(const lane_arrays& lanes, std::size_t begin, std::size_t end,
                                             const step_block& block) noexcept {
    return run_tiles<M, NB, V, Modes, AttStep, lane_checks::every_step>(lanes, begin, end, block);
}

// The common path: everything inlined into one function per kernel.
template <method_id M, int NB, class V, lane_modes Modes, class AttStep>
SWARMPROP_KERNEL_FLATTEN std::size_t run_tiles_checked_per_block(const lane_arrays& lanes, std::size_t begin,
                                                                 std::size_t end,
                                                                 const step_block& block) noexcept {
    return run_tiles<M, NB, V, Modes, AttStep, lane_checks::end_of_block>(lanes, begin, end, block);
}

template <method_id M, int NB, class V, class AttStep = no_attitude>
std::size_t run_block(const lane_arrays& lanes, std::size_t begin, std::size_t end,
                      const step_block& block) noexcept {
    return block.stabilise == stabilise_mode_code::off
               ? run_tiles_checked_per_block<M, NB, V, lane_modes::cowell_only, AttStep>(lanes, begin, end,
                                                                                         block)
               : run_tiles_checked_per_block<M, NB, V, lane_modes::per_lane, AttStep>(lanes, begin, end,
                                                                                      block);
}

// Method M's entries of one ISA's table: every third-body count, the
// point-mass kernels and the general ones (attitude and the environment's
// forces; one generated TU per method and ISA calls this, see
// cmake/swarmprop_kernels.cmake).
template <method_id M, class V>
void fill_method_kernels(kernel_table& table) noexcept {
    using Step = step_for<M>;
    static_assert(Step::evaluations == schemes::evaluation_fractions<M>().size());
    using AttStep = attitude_step_for<M>;
    table.batch_lanes = lane_ops<V>::width;
    table.run[int(M)][0] = &run_block<M, 0, V>;
    table.run[int(M)][1] = &run_block<M, 1, V>;
    table.run[int(M)][2] = &run_block<M, 2, V>;
    table.run_general[int(M)][0] = &run_block<M, 0, V, AttStep>;
    table.run_general[int(M)][1] = &run_block<M, 1, V, AttStep>;
    table.run_general[int(M)][2] = &run_block<M, 2, V, AttStep>;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
