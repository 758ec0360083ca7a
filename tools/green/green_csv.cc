#include "tools/green/green_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <system_error>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::tools {
namespace {

constexpr std::array<const char*, 3> kFieldNames = {"R", "Z", "t"};
// Longest value quoted back in a message; longer ones are cut with "...".
constexpr std::size_t kMaxQuotedChars = 40;

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

struct Number {
  NumberStatus status = NumberStatus::kNotANumber;
  double value = 0.0;
};

// The whole of `text` as a double (optional leading '+', then what std::from_chars accepts).
Number ParseNumber(std::string_view text) {
  Number result;
  if (text.size() > 1 && text.front() == '+' && text[1] != '+' && text[1] != '-') {
    text.remove_prefix(1);
  }
  if (text.empty()) return result;
  const char* end = text.data() + text.size();
  const std::from_chars_result parsed = std::from_chars(text.data(), end, result.value);
  if (parsed.ptr != end) return result;  // trailing characters, or nothing read
  if (parsed.ec == std::errc::result_out_of_range) {
    result.status = NumberStatus::kOutOfRange;
  } else if (parsed.ec == std::errc()) {
    result.status = NumberStatus::kOk;
  }
  return result;
}

std::string Quoted(std::string_view text) {
  if (text.size() <= kMaxQuotedChars) return std::string(text);
  return std::string(text.substr(0, kMaxQuotedChars)) + "...";
}

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// `text` without leading and trailing ASCII whitespace. (Debian's Abseil is built as C++14, so
// its absl::string_view is not std::string_view; this file stays with std.)
std::string_view Trimmed(std::string_view text) {
  while (!text.empty() && IsSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsSpace(text.back())) text.remove_suffix(1);
  return text;
}

// The comma-separated fields of `line`, each trimmed.
std::vector<std::string_view> TrimmedFields(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t comma = line.find(',');
    fields.push_back(Trimmed(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

absl::StatusOr<GreenCsvLine> ParseGreenCsvLine(std::string_view line, std::int64_t line_number,
                                               bool header_allowed, std::string_view source) {
  GreenCsvLine result;
  if (Trimmed(line).empty()) return result;  // kBlank

  const std::vector<std::string_view> fields = TrimmedFields(line);
  if (header_allowed) {
    bool any_number = false;
    for (std::string_view field : fields) {
      any_number = any_number || ParseNumber(field).status != NumberStatus::kNotANumber;
    }
    if (!any_number) {
      result.kind = GreenCsvLineKind::kHeader;
      return result;
    }
  }

  const std::string where = absl::StrFormat("%s:%d: ", std::string(source), line_number);
  if (fields.size() != kFieldNames.size()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%sexpected 3 fields R,Z,t, found %d", where, fields.size()));
  }
  std::array<double, 3> values{};
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string field_name = absl::StrFormat("field %d (%s)", k + 1, kFieldNames[k]);
    const std::string_view text = fields[k];
    if (text.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(where, field_name, " is empty"));
    }
    const Number number = ParseNumber(text);
    const std::string prefix = absl::StrCat(where, field_name, ": ");
    switch (number.status) {
      case NumberStatus::kNotANumber:
        return absl::InvalidArgumentError(
            absl::StrCat(prefix, "'", Quoted(text), "' is not a number"));
      case NumberStatus::kOutOfRange:
        return absl::InvalidArgumentError(
            absl::StrCat(prefix, Quoted(text), " is outside the range of a double"));
      case NumberStatus::kOk:
        break;
    }
    const double v = number.value;
    if (!std::isfinite(v)) {
      return absl::InvalidArgumentError(absl::StrCat(prefix, Quoted(text), " is not finite"));
    }
    if (k == 0 && v < 0.0) {
      return absl::InvalidArgumentError(absl::StrCat(
          prefix, Quoted(text), " is negative (R is a horizontal distance, R must be >= 0)"));
    }
    if (k == 1 && v > 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat(prefix, Quoted(text), " is above the free surface (Z must be <= 0)"));
    }
    if (k == 2 && v < 0.0) {
      return absl::InvalidArgumentError(absl::StrCat(
          prefix, Quoted(text), " is negative (t is the time since the impulse, t must be >= 0)"));
    }
    values[k] = v;
  }
  if (values[0] == 0.0 && values[1] == 0.0) {
    return absl::InvalidArgumentError(absl::StrCat(
        where,
        "R = 0 and Z = 0: r' = sqrt(R^2 + Z^2) = 0, where G^F has no limit (both points on the "
        "free surface at the same horizontal position)"));
  }
  result.kind = GreenCsvLineKind::kRow;
  result.row = GreenCsvRow{values[0], values[1], values[2]};
  return result;
}

void AppendGreenCsvRow(const GreenCsvRow& row, const green::TransientGreen& value,
                       std::string* out) {
  // 7 values of at most 24 characters ("-1.2345678901234567e-308"), 6 commas, '\n', '\0'.
  char buffer[7 * 24 + 8];
  const int n = std::snprintf(buffer, sizeof(buffer), "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                              row.R_m, row.Z_m, row.t_s, value.G, value.G_R, value.G_Z, value.G_t);
  if (n <= 0) return;  // cannot happen for doubles
  out->append(buffer, std::min(static_cast<std::size_t>(n), sizeof(buffer) - 1));
}

}  // namespace seaway::tools
