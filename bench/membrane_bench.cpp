// Generation time of the form-found membrane (examples/membrane.h) across the scale series of
// issue 7: 1k, 10k, 100k and 1M triangles. Run: build/membrane_bench (target `benchmarks`).
#include <benchmark/benchmark.h>

#include "examples/membrane.h"

namespace {

void membrane_generation(benchmark::State& state) {
  const int requested = static_cast<int>(state.range(0));
  long long faces = 0;
  for (auto _ : state) {
    const tessella::Mesh mesh = tessella::make_membrane(requested);
    faces = mesh.F.rows();
    benchmark::DoNotOptimize(mesh.V.data());
  }
  state.counters["triangles"] = static_cast<double>(faces);
  state.counters["triangles_per_s"] = benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(membrane_generation)->Arg(1'000)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
