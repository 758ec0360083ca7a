#include "storage/content_hash.h"

#include <openssl/evp.h>

#include <cstdint>
#include <cstdlib>

namespace seaway::storage {
namespace {

std::string ToHex(const unsigned char* digest, unsigned int size) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * size);
  for (unsigned int i = 0; i < size; ++i) {
    hex.push_back(kDigits[digest[i] >> 4]);
    hex.push_back(kDigits[digest[i] & 0xF]);
  }
  return hex;
}

// OpenSSL failures here mean memory exhaustion or a broken library: not user input.
void CheckOpenSsl(int ok) {
  if (ok != 1) std::abort();
}

}  // namespace

struct ContentHasher::Impl {
  EVP_MD_CTX* ctx = nullptr;
};

ContentHasher::ContentHasher() : impl_(new Impl) {
  impl_->ctx = EVP_MD_CTX_new();
  if (impl_->ctx == nullptr) std::abort();
  CheckOpenSsl(EVP_DigestInit_ex(impl_->ctx, EVP_sha256(), nullptr));
}

ContentHasher::~ContentHasher() {
  EVP_MD_CTX_free(impl_->ctx);
  delete impl_;
}

void ContentHasher::AddPart(std::string_view bytes) {
  unsigned char length[8];
  const std::uint64_t n = bytes.size();
  for (int i = 0; i < 8; ++i) length[i] = static_cast<unsigned char>((n >> (8 * i)) & 0xFF);
  CheckOpenSsl(EVP_DigestUpdate(impl_->ctx, length, sizeof(length)));
  CheckOpenSsl(EVP_DigestUpdate(impl_->ctx, bytes.data(), bytes.size()));
}

std::string ContentHasher::HexDigest() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  CheckOpenSsl(EVP_DigestFinal_ex(impl_->ctx, digest, &size));
  return ToHex(digest, size);
}

std::string Sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  CheckOpenSsl(EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr));
  return ToHex(digest, size);
}

}  // namespace seaway::storage
