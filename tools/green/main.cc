// seaway-green: evaluates the transient free-surface Green function G^F(R, Z, t) and its first
// derivatives at CSV rows read on stdin (the row format: tools/green/green_csv.h).
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "core/green/transient_green_function.h"
#include "tools/green/green_csv.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitIoError = 1;   // stdin not readable, stdout not writable
constexpr int kExitBadInput = 2;  // a bad row or a bad command line
// Rows evaluated per call of the batch form (about 100 KiB of results).
constexpr std::size_t kBatchRows = 2048;

constexpr char kUsage[] =
    R"(usage: seaway-green [--help] < points.csv > values.csv

Evaluates the transient (memory) part of the deep-water free-surface Green function,
  G^F(R, Z, t) = 2 int_0^inf sqrt(g k) sin(sqrt(g k) t) e^(k Z) J0(k R) dk
               = sqrt(g / r'^3) F(mu, beta),  r' = sqrt(R^2 + Z^2), mu = -Z / r',
                 beta = t sqrt(g / r'),
and its first derivatives, dimensional, g = 9.81 m/s^2, no Rankine part
(core/green/transient_green_function.h).

Input (stdin): CSV rows R,Z,t
  R  horizontal distance between field and source point, m, R >= 0
  Z  z_p + z_q (z up, fluid below z = 0), m, Z <= 0
  t  time since the source impulse, s, t >= 0
  R = Z = 0 (r' = 0) is refused: G^F has no limit there.
  Blank lines are skipped; whitespace around fields is allowed. The first non-blank line is
  a header, and skipped, if none of its fields is a number (e.g. "R,Z,t"); only that line.

Output (stdout): the header line
  R,Z,t,G,dG_dR,dG_dZ,dG_dt
then one row per input row, every value with 17 significant digits (%.17g):
  G      G^F, 1/(m s)
  dG_dR  dG^F/dR, 1/(m^2 s)
  dG_dZ  dG^F/dZ, 1/(m^2 s)
  dG_dt  dG^F/dt, 1/(m s^2)

Errors: a bad row (wrong number of fields, a field that is empty, not a number or not
finite, R < 0, Z > 0, t < 0, or R = Z = 0) stops the program with a message naming the line
and field on stderr, e.g.
  stdin:7: field 2 (Z): 0.5 is above the free surface (Z must be <= 0)
(line numbers count every input line, blank and header lines included) and exit code 2. Nothing is written for the bad line or after it; the rows of the lines before
it have been written to stdout and stand (check the exit code before using the output).
Exit codes: 0 success; 1 stdin could not be read or stdout not written; 2 a bad input row or
an unknown option.
)";

// Evaluates the pending rows, appends their lines to stdout and clears them.
void Flush(std::vector<seaway::tools::GreenCsvRow>* rows, std::vector<double>* R,
           std::vector<double>* Z, std::vector<double>* t,
           std::vector<seaway::green::TransientGreen>* values, std::string* text) {
  const std::size_t n = rows->size();
  if (n == 0) return;
  values->resize(n);
  seaway::green::EvaluateTransientGreenFunctions(
      R->data(), Z->data(), t->data(), seaway::tools::kGreenCsvGravity, n, values->data());
  text->clear();
  for (std::size_t k = 0; k < n; ++k) {
    seaway::tools::AppendGreenCsvRow((*rows)[k], (*values)[k], text);
  }
  std::fwrite(text->data(), 1, text->size(), stdout);
  rows->clear();
  R->clear();
  Z->clear();
  t->clear();
}

}  // namespace

int main(int argc, char** argv) {
  using seaway::tools::GreenCsvLine;
  using seaway::tools::GreenCsvLineKind;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    std::fprintf(stderr,
                 "seaway-green: unknown argument '%s' (the input is read from stdin; see --help)\n",
                 argv[k]);
    return kExitBadInput;
  }

  std::ios::sync_with_stdio(false);
  std::vector<seaway::tools::GreenCsvRow> rows;
  std::vector<double> R, Z, t;
  std::vector<seaway::green::TransientGreen> values;
  std::string text;
  rows.reserve(kBatchRows);
  R.reserve(kBatchRows);
  Z.reserve(kBatchRows);
  t.reserve(kBatchRows);

  std::printf("%s\n", seaway::tools::kGreenCsvOutputHeader);
  std::string line;
  std::int64_t line_number = 0;
  bool header_allowed = true;
  while (std::getline(std::cin, line)) {
    ++line_number;
    absl::StatusOr<GreenCsvLine> parsed =
        seaway::tools::ParseGreenCsvLine(line, line_number, header_allowed);
    if (!parsed.ok()) {
      Flush(&rows, &R, &Z, &t, &values, &text);
      std::fflush(stdout);
      std::fprintf(stderr, "%.*s\n", static_cast<int>(parsed.status().message().size()),
                   parsed.status().message().data());
      return kExitBadInput;
    }
    if (parsed->kind == GreenCsvLineKind::kBlank) continue;
    header_allowed = false;
    if (parsed->kind == GreenCsvLineKind::kHeader) continue;
    rows.push_back(parsed->row);
    R.push_back(parsed->row.R_m);
    Z.push_back(parsed->row.Z_m);
    t.push_back(parsed->row.t_s);
    if (rows.size() == kBatchRows) Flush(&rows, &R, &Z, &t, &values, &text);
  }
  if (std::cin.bad()) {
    Flush(&rows, &R, &Z, &t, &values, &text);
    std::fflush(stdout);
    std::fprintf(stderr, "seaway-green: cannot read stdin after line %lld\n",
                 static_cast<long long>(line_number));
    return kExitIoError;
  }
  Flush(&rows, &R, &Z, &t, &values, &text);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "seaway-green: cannot write stdout: %s\n", std::strerror(errno));
    return kExitIoError;
  }
  return kExitOk;
}
