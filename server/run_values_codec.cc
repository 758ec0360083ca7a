#include "server/run_values_codec.h"

#include <cstdint>
#include <cstring>

#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

void PutLittleEndian(double v, char* out) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (int b = 0; b < 8; ++b) out[b] = static_cast<char>((bits >> (8 * b)) & 0xff);
}

double GetLittleEndian(const char* in) {
  std::uint64_t bits = 0;
  for (int b = 0; b < 8; ++b) {
    bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[b])) << (8 * b);
  }
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace

std::string EncodeRunValues(const Eigen::MatrixXd& values) {
  std::string bytes(static_cast<std::size_t>(values.size()) * 8, '\0');
  char* out = bytes.data();
  for (Eigen::Index r = 0; r < values.rows(); ++r) {
    for (Eigen::Index c = 0; c < values.cols(); ++c, out += 8) PutLittleEndian(values(r, c), out);
  }
  return bytes;
}

absl::StatusOr<Eigen::MatrixXd> DecodeRunValues(std::string_view bytes, Eigen::Index rows,
                                                Eigen::Index cols) {
  if (rows < 0 || cols < 0 ||
      bytes.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * 8) {
    return absl::DataLossError(absl::StrFormat(
        "stored run values: %d bytes, expected %d x %d doubles", bytes.size(), rows, cols));
  }
  Eigen::MatrixXd values(rows, cols);
  const char* in = bytes.data();
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c, in += 8) values(r, c) = GetLittleEndian(in);
  }
  return values;
}

}  // namespace seaway::server
