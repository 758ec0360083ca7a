#pragma once
// Content hashes that name stored objects: SHA-256, as 64 lower-case hex characters.

#include <string>
#include <string_view>

namespace seaway::storage {

// Incremental SHA-256 over length-prefixed parts, so that ("ab", "c") and ("a", "bc") differ.
class ContentHasher {
 public:
  ContentHasher();
  ~ContentHasher();
  ContentHasher(const ContentHasher&) = delete;
  ContentHasher& operator=(const ContentHasher&) = delete;

  // Adds one part: its length as 8 little-endian bytes, then its bytes.
  void AddPart(std::string_view bytes);
  // The hex digest; the hasher cannot be used afterwards.
  std::string HexDigest();

 private:
  struct Impl;
  Impl* impl_;
};

// SHA-256 of raw bytes as hex (no length prefix), e.g. for file checksums.
std::string Sha256Hex(std::string_view bytes);

}  // namespace seaway::storage
