#include "client/progress_display.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace seaway::client {
namespace {

std::string Eta(double eta_s) {
  if (!(eta_s >= 0.0)) return "";
  if (eta_s < 100.0) return absl::StrFormat("ETA %.0f s", eta_s);
  return absl::StrFormat("ETA %.0f min", std::ceil(eta_s / 60.0));
}

}  // namespace

std::string FormatProgressBar(const v1::TablesProgress& p, int width) {
  const double f = std::clamp(p.fraction(), 0.0, 1.0);
  const int filled = static_cast<int>(std::floor(f * width + 1e-9));
  return absl::StrFormat("%-12s [%s%s] %3.0f%%  %-12s", p.phase(), std::string(filled, '#'),
                         std::string(width - filled, '-'), 100.0 * f, Eta(p.eta_s()));
}

std::string FormatProgressLine(const v1::TablesProgress& p, const std::string& label) {
  const std::string eta = Eta(p.eta_s());
  return absl::StrFormat("%s: %s %.0f%%%s", label, p.phase(),
                         100.0 * std::clamp(p.fraction(), 0.0, 1.0),
                         eta.empty() ? "" : " (" + eta + ")");
}

void ProgressDisplay::Update(const v1::TablesProgress& p) {
  if (terminal_) {
    std::fprintf(out_, "\r%s", FormatProgressBar(p, 30).c_str());
    drawn_ = true;
  } else {
    const int decile = static_cast<int>(std::floor(10.0 * std::clamp(p.fraction(), 0.0, 1.0)));
    if (p.phase() == last_phase_ && decile == last_decile_) return;
    last_phase_ = p.phase();
    last_decile_ = decile;
    std::fprintf(out_, "%s\n", FormatProgressLine(p, label_).c_str());
  }
  std::fflush(out_);
}

void ProgressDisplay::Finish() {
  if (drawn_) {
    std::fprintf(out_, "\n");
    std::fflush(out_);
  }
  drawn_ = false;
}

}  // namespace seaway::client
