// libFuzzer target: the server's request validation (fuzz/entries/fuzz_entries.h FuzzRequest).
#include "fuzz/entries/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seaway::fuzz::FuzzRequest(data, size);
}
