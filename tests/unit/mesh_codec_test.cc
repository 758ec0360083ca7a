// The canonical mesh encoding: exact round trip, and refusal of damaged blobs.
#include "core/mesh/mesh_codec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/mesh/parametric/primitives.h"
#include "tests/support/status_matchers.h"

namespace seaway::mesh {
namespace {

using test_support::IsErrorWithMessage;

TEST(MeshCodecTest, RoundTripIsExact) {
  auto mesh = MakeHemisphere({1.5, 200});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const std::string bytes = EncodeMesh(*mesh);
  auto back = DecodeMesh(bytes);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(EncodeMesh(*back), bytes);
  EXPECT_EQ(back->symmetry(), mesh->symmetry());
  ASSERT_EQ(back->vertex_count(), mesh->vertex_count());
  EXPECT_EQ(back->vertices()[7], mesh->vertices()[7]);
}

TEST(MeshCodecTest, RejectsEveryTruncation) {
  auto mesh = MakeBoxBarge({4, 2, 1, 20});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const std::string bytes = EncodeMesh(*mesh);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_FALSE(DecodeMesh(bytes.substr(0, n)).ok()) << n;
  }
}

TEST(MeshCodecTest, RejectsOutOfRangeIndex) {
  std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  Panel p;
  p.vertices = {0, 1, 2, kNoVertex};
  std::string bytes = EncodeMesh(PanelMesh(v, {p}, {}));
  // The panel's third index sits after the header and 3 vertices; make it 7.
  bytes[8 + 1 + 12 + 3 * 24 + 8] = 7;
  ASSERT_THAT(DecodeMesh(bytes), IsErrorWithMessage(::testing::HasSubstr("out of range")));
}

}  // namespace
}  // namespace seaway::mesh
