#pragma once
// The values of a run as stored: (steps + 1) x channels doubles, row-major (time step by time
// step), each as 8 little-endian bytes (IEEE 754 binary64), whatever the host's byte order.

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "absl/status/statusor.h"

namespace seaway::server {

// rows x cols doubles -> rows * cols * 8 bytes.
std::string EncodeRunValues(const Eigen::MatrixXd& values);
// DataLoss unless `bytes` holds exactly rows x cols doubles.
absl::StatusOr<Eigen::MatrixXd> DecodeRunValues(std::string_view bytes, Eigen::Index rows,
                                                Eigen::Index cols);

}  // namespace seaway::server
