#include "core/waves/spectrum_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"

namespace seaway::waves {
namespace {

std::vector<absl::string_view> SplitFields(absl::string_view line) {
  if (line.find(',') != absl::string_view::npos) {
    std::vector<absl::string_view> fields = absl::StrSplit(line, ',');
    for (absl::string_view& f : fields) f = absl::StripAsciiWhitespace(f);
    return fields;
  }
  return absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
}

absl::Status LineError(const std::string& source, int line, const std::string& message) {
  return absl::InvalidArgumentError(absl::StrFormat("%s:%d: %s", source, line, message));
}

}  // namespace

absl::StatusOr<Spectrum> ParseSpectrumCsv(const std::string& text, const std::string& source) {
  std::vector<double> omega;
  std::vector<double> density;
  bool first_content_line = true;
  int line_number = 0;
  for (absl::string_view raw : absl::StrSplit(absl::string_view(text), '\n')) {
    ++line_number;
    absl::string_view line = raw;
    if (const std::size_t hash = line.find('#'); hash != absl::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = absl::StripAsciiWhitespace(line);  // also drops the '\r' of "\r\n"
    if (line.empty()) continue;
    const bool may_be_header = first_content_line;
    first_content_line = false;
    const std::vector<absl::string_view> fields = SplitFields(line);
    double values[2] = {0.0, 0.0};
    const bool first_is_number = !fields.empty() && absl::SimpleAtod(fields[0], &values[0]);
    if (may_be_header && !first_is_number) continue;
    if (fields.size() != 2) {
      return LineError(source, line_number,
                       absl::StrFormat("expected 2 fields \"omega,S\", got %d", fields.size()));
    }
    const char* names[2] = {"omega", "S"};
    for (int f = 0; f < 2; ++f) {
      if (!absl::SimpleAtod(fields[static_cast<std::size_t>(f)], &values[f])) {
        return LineError(source, line_number,
                         absl::StrFormat("%s: \"%s\" is not a number", names[f],
                                         std::string(fields[static_cast<std::size_t>(f)])));
      }
      if (!std::isfinite(values[f])) {
        return LineError(source, line_number,
                         absl::StrFormat("%s = %g: NaN or infinite values are not allowed",
                                         names[f], values[f]));
      }
    }
    if (values[0] < 0.0) {
      return LineError(source, line_number,
                       absl::StrFormat("omega = %g rad/s must be >= 0", values[0]));
    }
    if (!omega.empty() && !(values[0] > omega.back())) {
      return LineError(source, line_number,
                       absl::StrFormat("omega = %g rad/s is not greater than the previous row's "
                                       "%g (omega must increase strictly)",
                                       values[0], omega.back()));
    }
    if (values[1] < 0.0) {
      return LineError(source, line_number,
                       absl::StrFormat("S = %g m^2 s/rad must be >= 0", values[1]));
    }
    if (static_cast<int>(omega.size()) >= kMaxTableRows) {
      return LineError(source, line_number,
                       absl::StrFormat("more than %d data rows", kMaxTableRows));
    }
    omega.push_back(values[0]);
    density.push_back(values[1]);
  }
  if (static_cast<int>(omega.size()) < kMinTableRows) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: %d data rows; a spectrum table needs at least %d rows \"omega,S\"",
                        source, omega.size(), kMinTableRows));
  }
  return Spectrum::FromTable(std::move(omega), std::move(density), source);
}

absl::StatusOr<Spectrum> ReadSpectrumCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrFormat("%s: cannot open the spectrum file", path));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return absl::NotFoundError(absl::StrFormat("%s: cannot read the file", path));
  return ParseSpectrumCsv(bytes.str(), path);
}

}  // namespace seaway::waves
