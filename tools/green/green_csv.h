#pragma once
// The CSV rows of seaway-green (tools/green/main.cc), which evaluates the transient free-surface
// Green function G^F(R, Z, t) of core/green/transient_green_function.h at rows read on stdin.
//
// Input, one point per line: R,Z,t (metres, metres, seconds; R >= 0 the horizontal distance,
// Z = z_p + z_q <= 0, t >= 0 the time since the impulse; g = kGreenCsvGravity).
//   - Blank lines (nothing but whitespace) are skipped anywhere.
//   - Header: the first non-blank line is a header, and skipped, if none of its comma-separated
//     fields is a number (e.g. "R,Z,t" or "R [m], Z [m], t [s]"). Only that line: a later
//     non-numeric line is an error, and so is a first line with some numeric fields
//     ("1,Z,t": field 2 is not a number), so that a mistyped first row is not dropped silently.
//   - Whitespace (spaces, tabs, a trailing '\r') around fields is ignored.
//   - Numbers: decimal or scientific notation as std::from_chars reads it, with an optional
//     leading '+' ("1", "-0.5", "+2.5e-3", ".5"); no hexadecimal, no thousands separators.
// Errors (InvalidArgument; the message starts "<source>:<line>: ", line 1-based). The column
// count is checked first, then the fields from left to right (each: empty, number, range,
// finite, domain), then r'; only the first error is reported:
//   wrong column count   "stdin:7: expected 3 fields R,Z,t, found 4"
//   empty field          "stdin:7: field 2 (Z) is empty"
//   not a number         "stdin:7: field 2 (Z): 'abc' is not a number"
//   out of range         "stdin:7: field 1 (R): 1e999 is outside the range of a double"
//   not finite           "stdin:7: field 3 (t): inf is not finite"
//   R < 0                "stdin:7: field 1 (R): -1 is negative (R is a horizontal distance,
//                         R must be >= 0)"
//   Z > 0                "stdin:7: field 2 (Z): 0.5 is above the free surface (Z must be <= 0)"
//   t < 0                "stdin:7: field 3 (t): -0.1 is negative (t is the time since the
//                         impulse, t must be >= 0)"
//   r' = 0               "stdin:7: R = 0 and Z = 0: r' = sqrt(R^2 + Z^2) = 0, where G^F has no
//                         limit (both points on the free surface at the same horizontal
//                         position)"
// Values appear as written (trimmed, cut after 40 characters). -0 counts as 0 (R = -0, Z = -0
// and t = -0 are accepted, but R = Z = 0 in any sign is r' = 0).
//
// Output, one line per input row: R,Z,t,G,dG_dR,dG_dZ,dG_dt, every value as %.17g (round-trips
// a double exactly), after the header line kGreenCsvOutputHeader. G is the dimensional G^F
// (1/(m s), no Rankine part), dG_dR and dG_dZ in 1/(m^2 s), dG_dt in 1/(m s^2).

#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/green/transient_green_function.h"

namespace seaway::tools {

// Gravity of every evaluation, m/s^2 (the project's convention, README "Conventions").
inline constexpr double kGreenCsvGravity = 9.81;

// The first output line.
inline constexpr char kGreenCsvOutputHeader[] = "R,Z,t,G,dG_dR,dG_dZ,dG_dt";

// One input row: the arguments of green::EvaluateTransientGreenFunction.
struct GreenCsvRow {
  double R_m = 0.0;  // m, horizontal distance between field and source point, >= 0
  double Z_m = 0.0;  // m, z_p + z_q, <= 0
  double t_s = 0.0;  // s, time since the source impulse, >= 0
};

enum class GreenCsvLineKind { kBlank, kHeader, kRow };

// What one input line is; `row` is set for kRow only.
struct GreenCsvLine {
  GreenCsvLineKind kind = GreenCsvLineKind::kBlank;
  GreenCsvRow row;
};

// Parses one input line (without its '\n'). line_number (1-based) and source go into error
// messages as "<source>:<line_number>: ". header_allowed: no non-blank line came before, so a
// line without a numeric field is a header (kHeader) rather than an error. The caller clears it
// after the first non-blank line.
absl::StatusOr<GreenCsvLine> ParseGreenCsvLine(std::string_view line, std::int64_t line_number,
                                               bool header_allowed,
                                               std::string_view source = "stdin");

// Appends one output line "R,Z,t,G,dG_dR,dG_dZ,dG_dt\n" (%.17g each) to *out.
void AppendGreenCsvRow(const GreenCsvRow& row, const green::TransientGreen& value,
                       std::string* out);

}  // namespace seaway::tools
