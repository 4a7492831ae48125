// ns per segment of the segment integrators (render/integrator.h) at several optical depths.
// The reported time per iteration is the time per segment. Each benchmark cycles through 4096
// prepared random segments (seeded), so that branch prediction and constant folding cannot fake the
// common case.
#include "render/integrator.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

struct Segment {
    double s0, s1, length;
};

// default_tf on [0, 1] (3 control points, tau from 0.1 to 1). With `one_piece`, both scalars lie
// in [0.05, 0.45] (one interval); otherwise they straddle the control point at 0.5. The
// lengths are chosen so that the optical depth is about `depth`.
std::vector<Segment> make_segments(double depth, bool one_piece) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> lo(0.05, 0.45), hi(0.55, 0.95), jitter(0.5, 1.5);
    std::vector<Segment> out;
    for (int i = 0; i < 4096; ++i) {
        double s0 = lo(rng), s1 = one_piece ? lo(rng) : hi(rng);
        if (i % 2) std::swap(s0, s1);
        const double mean_tau = 0.1 + 0.45 * (s0 + s1); // tau(s) ~ 0.1 + 0.9 s below 0.5
        out.push_back({s0, s1, depth * jitter(rng) / mean_tau});
    }
    return out;
}

const vo::TransferFunction& tf() {
    static const vo::TransferFunction f = vo::default_tf(0, 1, 1);
    return f;
}

void run(benchmark::State& state, const vo::Integrator& integrator, double depth, bool one_piece) {
    const std::vector<Segment> segs = make_segments(depth, one_piece);
    size_t i = 0;
    for (auto _ : state) {
        const Segment& s = segs[i++ & 4095];
        benchmark::DoNotOptimize(integrator(tf(), s.s0, s.s1, s.length));
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_Exact(benchmark::State& state) {
    run(state, {vo::IntegratorKind::exact, 1}, std::pow(10.0, state.range(0)), true);
}
void BM_ExactTwoPieces(benchmark::State& state) {
    run(state, {vo::IntegratorKind::exact, 1}, std::pow(10.0, state.range(0)), false);
}
void BM_PiecewiseConstant(benchmark::State& state) {
    run(state, {vo::IntegratorKind::piecewise_constant, 1}, std::pow(10.0, state.range(0)), true);
}
void BM_Riemann8(benchmark::State& state) {
    run(state, {vo::IntegratorKind::riemann, 8}, std::pow(10.0, state.range(0)), true);
}
void BM_Riemann64(benchmark::State& state) {
    run(state, {vo::IntegratorKind::riemann, 64}, std::pow(10.0, state.range(0)), true);
}
void BM_EmissionWeights(benchmark::State& state) {
    // The closed form alone on one piece, no transfer-function lookup.
    const double d = std::pow(10.0, state.range(0));
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 2 * d);
    std::vector<double> a(4096), b(4096);
    for (size_t k = 0; k < a.size(); ++k) a[k] = u(rng), b[k] = u(rng);
    size_t i = 0;
    for (auto _ : state) {
        const size_t k = i++ & 4095;
        benchmark::DoNotOptimize(vo::emission_weights(a[k], b[k]));
    }
}

// Optical depth 10^arg: 1e-3, 1e-2, 1e-1, 1, 10, 100.
BENCHMARK(BM_Exact)->DenseRange(-3, 2);
BENCHMARK(BM_ExactTwoPieces)->DenseRange(-3, 2);
BENCHMARK(BM_EmissionWeights)->DenseRange(-3, 2);
BENCHMARK(BM_PiecewiseConstant)->DenseRange(-3, 2);
BENCHMARK(BM_Riemann8)->DenseRange(-3, 2);
BENCHMARK(BM_Riemann64)->DenseRange(-3, 2);

} // namespace

BENCHMARK_MAIN();
