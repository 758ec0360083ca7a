#pragma once
// A user wave spectrum from a CSV table (Spectrum::FromTable).
//
// Format: one row per line, "omega,S" with omega in rad/s (wave frequency, strictly increasing,
// >= 0) and S in m^2 s/rad (finite, >= 0); spaces around the comma are allowed, and a line
// without any comma may separate the two numbers by spaces or tabs instead. Blank lines and
// everything after a '#' are ignored. The first non-blank line may be a header (e.g.
// "omega_rad_s,S_m2_s_rad"): it is skipped when its first field is not a number. At least
// kMinTableRows data rows. Line ends "\n" or "\r\n". Numbers are read without the locale.

#include <string>

#include "absl/status/statusor.h"
#include "core/waves/spectrum.h"

namespace seaway::waves {

// `source` names the text in messages ("<source>:<line>: ..."), e.g. the file name.
// InvalidArgumentError for: a row without exactly two fields, a field that is not a number, NaN
// or infinite values, omega < 0, omega not greater than the previous row's, S < 0, fewer than
// kMinTableRows or more than kMaxTableRows rows, or no energy.
absl::StatusOr<Spectrum> ParseSpectrumCsv(const std::string& text, const std::string& source);

// Reads the file at `path` and parses it; NotFoundError when it cannot be opened.
absl::StatusOr<Spectrum> ReadSpectrumCsv(const std::string& path);

}  // namespace seaway::waves
