// libFuzzer target: every mesh reader (fuzz/entries/fuzz_entries.h FuzzMeshReader).
#include "fuzz/entries/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seaway::fuzz::FuzzMeshReader(data, size);
}
