// One explicit Runge-Kutta step (SPEC section 3) of the first-order system
// y = (r, v), f = (v, A(t, r)), for any tableau known at compile time:
//   k_j = h f(t + c_j h, y + sum_{i<j} a_ji k_i),  y_{n+1} = y_n + sum_j b_j k_j.
//
// Written as stages (see tile_runner.hpp): stage<j> computes k_j from the
// k_i already in the scratch, finish() forms y_{n+1}. force(stage_index<j>, r)
// is the acceleration at stage j (see force_models.hpp).
#pragma once

#include "force_models.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// sum_{i<N} w[i] k[i] over the non-zero weights (known at compile time): the
// first term is a product, the others fused multiply-adds, in ascending i.
template <std::size_t N, class W, class V>
inline vec3<V> weighted_sum(const W& w, const vec3<V>* k) noexcept {
    vec3<V> sum{V(0.0), V(0.0), V(0.0)};
    bool started = false;
    static_for<N>([&](auto i_index) {
        constexpr std::size_t i = decltype(i_index)::value;
        if (w[i] != 0.0) {
            sum = started ? fma3(V(w[i]), k[i], sum) : V(w[i]) * k[i];
            started = true;
        }
    });
    return sum;
}

// init + sum_i w_i k_i over the non-zero weights w[0..N), grouped by value:
// sum_g w_g (sum_{i in g} k_i), so a group costs one product or fused
// multiply-add and the rest are additions - which run on the adder pipes, not
// on the multiply-add ones that the evaluations' sqrt and div share. A group
// whose weight is exactly twice the first group's joins it doubled
// (g + g is exact), and with one group left init is added by the same fused
// operation: RK4's v + (K_1 + K_4 + 2 (K_2 + K_3))/6 in one multiply-add.
// Members are listed from the highest index down, so groups with a common
// tail share its partial sums (RK4: b and b A both sum K_3 + K_2).
// (Measured, RK4 two-body, standalone probe: ~5% per object-step.)
template <std::size_t N>
struct weight_groups {
    std::size_t count = 0;
    double weight[N]{};
    std::size_t size[N]{};
    std::size_t member[N][N]{};
    bool doubled[N]{};  // weight == 2 x weight[0]: summed into group 0
    std::size_t scaled_groups = 0;  // groups with a product of their own
};

template <std::size_t N>
constexpr weight_groups<N> group_by_weight(const double (&w)[N]) {
    weight_groups<N> g{};
    for (std::size_t i = N; i-- > 0;) {
        if (w[i] == 0.0) continue;
        std::size_t k = 0;
        while (k < g.count && g.weight[k] != w[i]) ++k;
        if (k == g.count) g.weight[g.count++] = w[i];
        g.member[k][g.size[k]++] = i;
    }
    for (std::size_t k = 0; k < g.count; ++k) {
        g.doubled[k] = k > 0 && g.weight[k] == 2.0 * g.weight[0];
        if (!g.doubled[k]) ++g.scaled_groups;
    }
    return g;
}

// The sum of group g's members, from the highest index down.
template <const auto& G, std::size_t g, class V>
inline vec3<V> group_total(const vec3<V>* k) noexcept {
    vec3<V> sum = k[G.member[g][0]];
    static_for<G.size[g] - 1>([&](auto m) { sum = sum + k[G.member[g][decltype(m)::value + 1]]; });
    return sum;
}

// Group 0 with the doubled groups added in.
template <const auto& G, class V>
inline vec3<V> doubled_base(const vec3<V>* k) noexcept {
    vec3<V> base = group_total<G, 0>(k);
    static_for<G.count>([&](auto g_index) {
        constexpr std::size_t g = decltype(g_index)::value;
        if constexpr (G.doubled[g]) {
            const vec3<V> twice = group_total<G, g>(k);
            base = base + (twice + twice);
        }
    });
    return base;
}

// sum_i w_i k_i alone.
template <const auto& G, class V>
inline vec3<V> grouped_sum(const vec3<V>* k) noexcept {
    if constexpr (G.count == 0) {
        return {V(0.0), V(0.0), V(0.0)};
    } else {
        vec3<V> sum = V(G.weight[0]) * doubled_base<G>(k);
        static_for<G.count>([&](auto g_index) {
            constexpr std::size_t g = decltype(g_index)::value;
            if constexpr (g > 0 && !G.doubled[g]) sum = fma3(V(G.weight[g]), group_total<G, g>(k), sum);
        });
        return sum;
    }
}

// init + sum_i w_i k_i: the small terms summed first, init added once (fused
// into the product where there is only one).
template <const auto& G, class V>
inline vec3<V> grouped_sum(const vec3<V>* k, const vec3<V>& init) noexcept {
    if constexpr (G.count == 0)
        return init;  // (Euler's b A)
    else if constexpr (G.scaled_groups == 1)
        return fma3(V(G.weight[0]), doubled_base<G>(k), init);
    else
        return init + grouped_sum<G>(k);
}

// The same method in Nystrom form. The point masses' acceleration depends on
// the position only, so the velocity stages V_j = v + sum_i a_ji K_i (K_i = h A_i) can be
// substituted into the position stages:
//   R_j = r + h (sum_i a_ji) v + h sum_k (A^2)_jk K_k,
//   r1 = r + h (sum_j b_j) v + h sum_k (b A)_k K_k,   v1 = v + sum_j b_j K_j,
// which is algebraically the Runge-Kutta step above (Hairer, Norsett & Wanner,
// Solving ODEs I, sec. II.14) with about half the stage sums and no position
// increments to keep. A^2 and b A are formed at compile time. The row sums
// are the nodes, sum_i a_ji = c_j, and sum_j b_j = 1 (the conditions every
// consistent tableau meets exactly, Hairer et al. sec. II.1): the step takes
// the tableau's c_j and 1 itself, not their sums rounded in double (RK4's b
// sum to 1 - 2^-53, RK8's row of c = 0 to 2.8e-17), which would add a
// spurious (1 - 2^-53) h v product or a v term to a stage at c = 0. (The
// tableaux meet both to rounding: tests/test_rk_order_conditions checks the
// row sums, and sum_j b_j = 1 is its order-1 condition.) A force that depends
// on the velocity too (drag) is given V_j itself (velocity_stage): the same
// Runge-Kutta step of the first-order system.
template <const auto& T>
struct nystrom_coefficients {
    static constexpr std::size_t S = T.stages;
    struct table {
        double a2[S][S];     // (A^2)_jk, nonzero for k < j - 1
        double ba[S];        // (b A)_k
    };
    static constexpr table value = [] {
        table t{};
        for (std::size_t j = 0; j < S; ++j)
            for (std::size_t k = 0; k < S; ++k)
                for (std::size_t i = 0; i < S; ++i) t.a2[j][k] += T.a[j][i] * T.a[i][k];
        for (std::size_t j = 0; j < S; ++j)
            for (std::size_t k = 0; k < S; ++k) t.ba[k] += T.b[j] * T.a[j][k];
        return t;
    }();
    static constexpr weight_groups<S> b_groups = group_by_weight(T.b);
    static constexpr weight_groups<S> ba_groups = group_by_weight(value.ba);
};

// The start state of a deviation integrated from rest (Encke's method: d = 0
// and d' = 0 at the step start, kernels/encke.hpp): the stage sums lose their
// r and v terms, and a stage whose position is then exactly zero - stages 0
// and 1 of every tableau, where (A^2)_jk = 0 - asks the force functor for its
// value at rest instead of evaluating it at d = 0. The same step as the
// general stage with r = v = 0 (the stage sums are grouped differently, so
// not always the same last bits). (The tag, from_rest, is in lane_math.hpp.)

template <const auto& T>
struct rk_step {
    static constexpr std::size_t evaluations = T.stages;
    static constexpr const auto& N = nystrom_coefficients<T>::value;

    template <class V>
    struct scratch {
        vec3<V> kv[T.stages];  // K_j = h A(R_j)
    };

    template <std::size_t J, class V, class Force>
    static void stage(const vec3<V>& r, const vec3<V>& v, const V& h, Force& force,
                      scratch<V>& s) noexcept {
        // The velocity stage V_j = v + sum_i a_ji K_i, for forces that need it.
        auto velocity = [&] { return velocity_stage<J>(v, s); };
        if constexpr (J == 0) {
            s.kv[0] = scaled_force(force, stage_index<J>{}, r, h, velocity);
        } else if constexpr (T.c[J] != 0.0) {
            // R_j = r + (c_j h) (v + sum_k ((A^2)_jk / c_j) K_k): the velocity-
            // like sum is formed first and added to r last by one fused
            // multiply-add, so its small terms are not rounded against |r|.
            // Factoring c_j h out of the increment saves the products c_j v
            // and h (...) of the textbook form (12 of RK4's 27 stage-sum
            // operations); where c_j and (A^2)_jk / c_j are powers of two and a
            // row has one K term (RK3, RK4) it is even the textbook form's
            // arithmetic, bit for bit.
            vec3<V> sum = v;
            static_for<J>([&](auto k_index) {
                constexpr std::size_t k = decltype(k_index)::value;
                if constexpr (N.a2[J][k] != 0.0) sum = fma3(V(N.a2[J][k] / T.c[J]), s.kv[k], sum);
            });
            s.kv[J] = scaled_force(force, stage_index<J>{}, fma3(V(T.c[J]) * h, sum, r), h, velocity);
        } else {
            // (c_j = 0 after the first stage: RK8's twelfth, Fehlberg's c_12 = 0.)
            vec3<V> increment = weighted_sum<J - 1>(N.a2[J], s.kv);
            s.kv[J] = scaled_force(force, stage_index<J>{}, fma3(h, increment, r), h, velocity);
        }
    }

    template <std::size_t J, class V>
    static vec3<V> velocity_stage(const vec3<V>& v, const scratch<V>& s) noexcept {
        if constexpr (J == 0)
            return v;
        else
            return v + weighted_sum<J>(T.a[J], s.kv);
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V& h, const scratch<V>& s) noexcept {
        using NC = nystrom_coefficients<T>;
        r = fma3(h, grouped_sum<NC::ba_groups>(s.kv, v), r);
        v = grouped_sum<NC::b_groups>(s.kv, v);
    }

    template <std::size_t J>
    static constexpr bool at_rest() {
        for (std::size_t k = 0; k < J; ++k)
            if (N.a2[J][k] != 0.0) return false;
        return true;
    }

    template <std::size_t J, class V, class Force>
    static void stage(from_rest, const V& h, Force& force, scratch<V>& s) noexcept {
        if constexpr (at_rest<J>())
            s.kv[J] = force.scaled_at_rest(stage_index<J>{}, h);
        else
            s.kv[J] = scaled_force(force, stage_index<J>{}, h * weighted_sum<J - 1>(N.a2[J], s.kv), h, no_velocity{});
    }

    template <class V>
    static void finish(from_rest, vec3<V>& r, vec3<V>& v, const V& h, const scratch<V>& s) noexcept {
        using NC = nystrom_coefficients<T>;
        r = h * grouped_sum<NC::ba_groups>(s.kv);
        v = grouped_sum<NC::b_groups>(s.kv);
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
