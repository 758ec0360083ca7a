#pragma once
// Reading the committed sample files under tests/data (SEAWAY_TEST_DATA_DIR, which
// tests/CMakeLists.txt defines for every test executable).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#ifndef SEAWAY_TEST_DATA_DIR
#error "SEAWAY_TEST_DATA_DIR must name the tests/data folder (set by tests/CMakeLists.txt)"
#endif

namespace seaway::test_support {

// The bytes of tests/data/<relative_path>, read in binary mode, e.g.
// ReadTestDataFile("integration/truncated.gdf"). A missing or unreadable file is a test failure
// (non-fatal) and gives an empty string.
inline std::string ReadTestDataFile(const std::string& relative_path) {
  const std::string path = std::string(SEAWAY_TEST_DATA_DIR) + "/" + relative_path;
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The bytes of the mesh sample tests/data/meshes/<name> (made by make_samples.py there).
inline std::string ReadMeshSample(const std::string& name) {
  return ReadTestDataFile("meshes/" + name);
}

}  // namespace seaway::test_support
