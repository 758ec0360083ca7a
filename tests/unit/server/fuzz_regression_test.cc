// Replays the fuzz targets' seeds and every input that once crashed them (fuzz/regressions)
// through the same bodies the libFuzzer programs run (fuzz/entries/fuzz_entries.h), in the
// normal build: the test fails by crashing. Mesh seeds are the reader tests' sample files, each
// under every format byte; request seeds are text protos (fuzz/seeds/requests), encoded here
// with the message-selector byte the fuzzer uses, and each also cut at every length.
#include "fuzz/entries/fuzz_entries.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include "seaway/v1/calm_water.pb.h"
#include "seaway/v1/coefficients.pb.h"
#include "seaway/v1/runs.pb.h"
#include "seaway/v1/tables.pb.h"

namespace seaway::fuzz {
namespace {

const std::filesystem::path kFuzz = std::filesystem::path(SEAWAY_TEST_DATA_DIR) / ".." / ".." / "fuzz";

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int Replay(int (*entry)(const std::uint8_t*, std::size_t), const std::string& bytes) {
  return entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::vector<std::filesystem::path> Files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().extension() != ".md") {
      out.push_back(e.path());
    }
  }
  return out;
}

TEST(FuzzRegressionTest, MeshReaderSeedsAndRegressions) {
  const std::vector<std::filesystem::path> samples = Files(std::filesystem::path(SEAWAY_TEST_DATA_DIR) / "meshes");
  ASSERT_GE(samples.size(), 5u);
  for (const auto& p : samples) {
    const std::string file = Slurp(p);
    for (char format = 0; format < 5; ++format) {
      EXPECT_EQ(Replay(FuzzMeshReader, std::string(1, format) + file), 0) << p;
    }
  }
  for (const auto& p : Files(kFuzz / "regressions" / "mesh_reader")) EXPECT_EQ(Replay(FuzzMeshReader, Slurp(p)), 0) << p;
}

TEST(FuzzRegressionTest, RequestSeedsAndRegressions) {
  const std::vector<std::filesystem::path> seeds = Files(kFuzz / "seeds" / "requests");
  ASSERT_GE(seeds.size(), 5u);
  for (const auto& p : seeds) {
    const std::string text = Slurp(p);
    const std::string type = text.substr(11, text.find('\n') - 11);  // "# message: X"
    std::unique_ptr<google::protobuf::Message> m;
    char selector = 0;
    if (type == "seaway.v1.RunRequest") m = std::make_unique<v1::RunRequest>(), selector = 0;
    else if (type == "seaway.v1.TableSettings") m = std::make_unique<v1::TableSettings>(), selector = 1;
    else if (type == "seaway.v1.CalmWaterRequest") m = std::make_unique<v1::CalmWaterRequest>(), selector = 2;
    else if (type == "seaway.v1.ComputeCoefficientsRequest") m = std::make_unique<v1::ComputeCoefficientsRequest>(), selector = 3;
    ASSERT_NE(m, nullptr) << p << ": unknown message '" << type << "'";
    ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(text, m.get())) << p;
    const std::string wire = std::string(1, selector) + m->SerializeAsString();
    for (std::size_t n = 0; n <= wire.size(); ++n) EXPECT_EQ(Replay(FuzzRequest, wire.substr(0, n)), 0) << p << " cut at " << n;
  }
  for (const auto& p : Files(kFuzz / "regressions" / "request")) EXPECT_EQ(Replay(FuzzRequest, Slurp(p)), 0) << p;
}

}  // namespace
}  // namespace seaway::fuzz
