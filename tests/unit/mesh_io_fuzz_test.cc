// Robustness of every reader: random bytes, random token soup, every prefix of every valid
// sample and random mutations of them must each give a status (ok or an error naming the
// source) and never crash, hang or read out of bounds. Run this under the sanitizer build
// (-DSEAWAY_SANITIZE=ON) to catch out-of-bounds reads that do not crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/mesh/io/mesh_format.h"
#include "tests/support/test_data.h"

namespace seaway::mesh {
namespace {

using test_support::ReadMeshSample;
using ::testing::StartsWith;

constexpr char kSource[] = "fuzz.input";
constexpr std::uint32_t kSeed = 20240601;  // fixed: failures must reproduce
constexpr int kRandomInputs = 20000;
constexpr int kMutationsPerSample = 4000;

const char* const kSamples[] = {"box_half.gdf", "box_half_3perline.gdf", "box_half.dat",
                                "box_full_ascii.stl", "box_full_binary.stl"};
constexpr MeshFileFormat kReadable[] = {MeshFileFormat::kGdf, MeshFileFormat::kNemoh,
                                        MeshFileFormat::kStl};

// Feeds `bytes` to every reader. Each must return; an error must name the source first.
void ReadWithEveryReader(const std::string& bytes) {
  for (MeshFileFormat format : kReadable) {
    absl::StatusOr<PanelMesh> mesh = ReadMesh(format, bytes, kSource);
    if (mesh.ok()) {
      // Whatever was accepted is a consistent mesh.
      for (const Panel& p : mesh->panels()) {
        for (int c = 0; c < p.corner_count(); ++c) {
          ASSERT_GE(p.vertices[static_cast<std::size_t>(c)], 0);
          ASSERT_LT(p.vertices[static_cast<std::size_t>(c)], mesh->vertex_count());
        }
      }
    } else {
      ASSERT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument)
          << MeshFileFormatName(format) << ": " << mesh.status();
      ASSERT_THAT(std::string(mesh.status().message()), StartsWith(kSource));
    }
  }
}

TEST(MeshIoFuzzTest, RandomBytesNeverCrash) {
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<int> length(0, 400);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < kRandomInputs; ++i) {
    std::string bytes(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : bytes) c = static_cast<char>(byte(rng));
    ReadWithEveryReader(bytes);
  }
}

TEST(MeshIoFuzzTest, RandomTokenSoupNeverCrashes) {
  // Tokens of all three grammars, so the parsers get past their first checks.
  const std::vector<std::string> tokens = {"0",
                                           "1",
                                           "2",
                                           "-1",
                                           "7",
                                           "99",
                                           "1e308",
                                           "nan",
                                           "inf",
                                           "1.5",
                                           "-0.0",
                                           "1D3",
                                           "abc",
                                           "solid",
                                           "facet",
                                           "normal",
                                           "outer",
                                           "loop",
                                           "vertex",
                                           "endloop",
                                           "endfacet",
                                           "endsolid",
                                           "0.",
                                           "\n",
                                           "\n",
                                           "\n",
                                           "\r\n",
                                           "\r",
                                           " ",
                                           "\t",
                                           "ULEN",
                                           "4294967295",
                                           "536870911",
                                           "-9223372036854775808",
                                           std::string(1, '\0')};
  std::mt19937 rng(kSeed + 1);
  std::uniform_int_distribution<int> count(0, 120);
  std::uniform_int_distribution<std::size_t> pick(0, tokens.size() - 1);
  for (int i = 0; i < kRandomInputs; ++i) {
    std::string text;
    const int n = count(rng);
    for (int t = 0; t < n; ++t) {
      text += tokens[pick(rng)];
      text += ' ';
    }
    ReadWithEveryReader(text);
  }
}

TEST(MeshIoFuzzTest, EveryPrefixOfEverySampleIsHandled) {
  for (const char* name : kSamples) {
    const std::string bytes = ReadMeshSample(name);
    ASSERT_FALSE(bytes.empty()) << name;
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
      ReadWithEveryReader(bytes.substr(0, n));
      if (HasFatalFailure()) {
        ADD_FAILURE() << name << " prefix of " << n << " bytes";
        return;
      }
    }
  }
}

TEST(MeshIoFuzzTest, TruncatedSamplesAreRejectedByTheirOwnReader) {
  // Every cut of a binary STL changes its size and is an error. A text file cut anywhere
  // before its final line is an error too; only cuts inside the final line's last token (or
  // its line end) can leave a valid, different file.
  struct Case {
    const char* name;
    MeshFileFormat format;
    bool binary;
  };
  const Case cases[] = {{"box_half.gdf", MeshFileFormat::kGdf, false},
                        {"box_half_3perline.gdf", MeshFileFormat::kGdf, false},
                        {"box_half.dat", MeshFileFormat::kNemoh, false},
                        {"box_full_ascii.stl", MeshFileFormat::kStl, false},
                        {"box_full_binary.stl", MeshFileFormat::kStl, true}};
  for (const Case& c : cases) {
    const std::string bytes = ReadMeshSample(c.name);
    ASSERT_GE(bytes.size(), 2u);
    const std::size_t final_line_start = bytes.find_last_of('\n', bytes.size() - 2);
    ASSERT_NE(final_line_start, std::string::npos) << c.name;
    const std::size_t always_invalid = c.binary ? bytes.size() : final_line_start;
    for (std::size_t n = 0; n < always_invalid; ++n) {
      EXPECT_FALSE(ReadMesh(c.format, bytes.substr(0, n), kSource).ok())
          << c.name << " cut to " << n << " bytes";
    }
    EXPECT_TRUE(ReadMesh(c.format, bytes, kSource).ok()) << c.name;
  }
}

TEST(MeshIoFuzzTest, MutatedSamplesNeverCrash) {
  std::mt19937 rng(kSeed + 2);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> edits(1, 8);
  std::uniform_int_distribution<int> kind(0, 2);
  for (const char* name : kSamples) {
    const std::string original = ReadMeshSample(name);
    for (int i = 0; i < kMutationsPerSample; ++i) {
      std::string bytes = original;
      const int n = edits(rng);
      for (int e = 0; e < n && !bytes.empty(); ++e) {
        std::uniform_int_distribution<std::size_t> at(0, bytes.size() - 1);
        const std::size_t where = at(rng);
        switch (kind(rng)) {
          case 0:
            bytes[where] = static_cast<char>(byte(rng));
            break;
          case 1:
            bytes.insert(where, 1, static_cast<char>(byte(rng)));
            break;
          default:
            bytes.erase(where, 1);
            break;
        }
      }
      ReadWithEveryReader(bytes);
      if (HasFatalFailure()) {
        ADD_FAILURE() << name << " mutation " << i;
        return;
      }
    }
  }
}

}  // namespace
}  // namespace seaway::mesh
