#pragma once
// Fuzz entry points for the loaders users feed files to: scenarios, URDFs, and the JSON
// files `merge` and `check` read (metrics.json, batch.json, the baseline). Each returns 0; the only
// exceptions a loader may throw are its documented ones (InputError; std::invalid_argument
// from the dynamics check), anything else escapes and is a finding. Built into libFuzzer
// executables by scripts/fuzz.sh, and replayed over test/fuzz/corpus by fuzz_corpus_test.
#include <cstddef>
#include <cstdint>

namespace lc3sim::fuzz {

int FuzzScenario(const std::uint8_t* data, std::size_t size);
int FuzzUrdf(const std::uint8_t* data, std::size_t size);
int FuzzMetricsJson(const std::uint8_t* data, std::size_t size);
int FuzzBatchJson(const std::uint8_t* data, std::size_t size);
int FuzzBaselineJson(const std::uint8_t* data, std::size_t size);

}  // namespace lc3sim::fuzz
