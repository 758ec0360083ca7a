#pragma once
// The fuzz targets' bodies (mesh_reader_entry.cc, request_entry.cc), shared by the libFuzzer
// programs (fuzz/*_fuzzer.cc, built with clang by scripts/fuzz.sh) and the regression test that
// replays the seeds and every input that once crashed (tests/unit/server/fuzz_regression_test.cc,
// built with the normal suite).
// Each returns 0; a crash, a sanitizer report or an abort is the failure.
//
//   FuzzMeshReader: byte 0 picks the format (gdf, nemoh, stl, vtk, vtp; mod 5), the rest is the
//                   file; every reader must give a mesh or an error naming the source.
//   FuzzRequest:    byte 0 picks the message (RunRequest, TableSettings, CalmWaterRequest,
//                   ComputeCoefficientsRequest; mod 4), the rest is its wire encoding; a message
//                   that parses goes through the server's validation (and, if valid, its
//                   canonical form and key), which must return, never crash or hang.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "absl/status/status.h"

namespace seaway::fuzz {

int FuzzMeshReader(const std::uint8_t* data, std::size_t size);
int FuzzRequest(const std::uint8_t* data, std::size_t size);

// Aborts (a finding) when `s` is an error without a message: users are shown the message.
inline void RequireMessage(const absl::Status& s) {
  if (!s.ok() && s.message().empty()) std::abort();
}

}  // namespace seaway::fuzz
