// Replays the fuzz seed corpus and every finding kept from fuzzing (test/fuzz/corpus/*)
// through the fuzz targets: none may crash, hang or throw an undocumented exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_targets.h"

namespace lc3sim::fuzz {
namespace {

namespace fs = std::filesystem;

int Replay(const std::string& folder, int (*target)(const std::uint8_t*, std::size_t)) {
  int replayed = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(LC3SIM_SOURCE_DIR) / "test/fuzz/corpus" / folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string data = bytes.str();
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(target(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()), 0);
    ++replayed;
  }
  return replayed;
}

TEST(FuzzCorpusTest, ScenarioLoaderSurvivesTheCorpus) {
  EXPECT_GE(Replay("scenario", FuzzScenario), 10);
}

TEST(FuzzCorpusTest, UrdfLoaderSurvivesTheCorpus) { EXPECT_GE(Replay("urdf", FuzzUrdf), 5); }

TEST(FuzzCorpusTest, MetricsReaderSurvivesTheCorpus) {
  EXPECT_GE(Replay("metricsjson", FuzzMetricsJson), 5);
}

TEST(FuzzCorpusTest, BatchReaderOfMergeSurvivesTheCorpus) {
  EXPECT_GE(Replay("batchjson", FuzzBatchJson), 5);
}

TEST(FuzzCorpusTest, BaselineReaderOfCheckSurvivesTheCorpus) {
  EXPECT_GE(Replay("baselinejson", FuzzBaselineJson), 5);
}

}  // namespace
}  // namespace lc3sim::fuzz
