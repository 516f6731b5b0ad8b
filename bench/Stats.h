// The statistic the benchmark table uses. bench/run.sh runs each benchmark
// several times (--benchmark_repetitions); on a shared machine noise only ever
// adds time, and runs here differ by up to 2x from one to the next, so the
// table takes each figure's minimum, for the project, baseline and floor alike.
// The runs are interleaved in random order across benchmarks, since a slow
// spell of the machine can outlast every run of one benchmark.
#pragma once

#include <benchmark/benchmark.h>
#include <algorithm>
#include <vector>

namespace skelbench {

inline double minimum(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}

// Adds the "min" aggregate to a benchmark.
inline void reportMinimum(benchmark::internal::Benchmark* b) {
    b->ComputeStatistics("min", minimum);
}

}  // namespace skelbench
