#include "client/sweep_args.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/run_args.h"

namespace seaway::client {
namespace {

constexpr std::size_t kMaxCases = 10000;

bool Same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

absl::StatusOr<std::vector<double>> ParseValueList(const std::string& flag, const std::string& text) {
  std::vector<double> values;
  for (const std::string& item : std::vector<std::string>(absl::StrSplit(text, ','))) {
    if (item.empty()) {
      return absl::InvalidArgumentError(absl::StrFormat("%s = '%s': an empty item", flag, text));
    }
    absl::StatusOr<double> v = ParseNumber(flag, item);
    if (!v.ok()) return v.status();
    for (const double u : values) {
      if (Same(u, *v)) {
        return absl::InvalidArgumentError(absl::StrFormat("%s = '%s': %s is repeated", flag, text, item));
      }
    }
    values.push_back(*v);
  }
  return values;
}

absl::StatusOr<SweepPlan> ParseSweepPlan(const ParsedArgs& args) {
  SweepPlan plan;
  auto list = [&](const std::string& flag) -> absl::StatusOr<std::vector<double>> {
    std::vector<std::string> given = args.Values(flag);
    if (auto v = args.Value(flag)) given = {*v};
    if (given.size() != 1) {
      return absl::InvalidArgumentError(absl::StrFormat("sweep: %s LIST is required, once", flag));
    }
    return ParseValueList(flag, given[0]);
  };
  absl::StatusOr<std::vector<double>> speeds = list("--speed-kn");
  if (!speeds.ok()) return speeds.status();
  absl::StatusOr<std::vector<double>> headings = list("--heading");
  if (!headings.ok()) return headings.status();
  const std::optional<std::string> grid = args.Value("--jonswap-grid");
  if (!grid) {
    return absl::InvalidArgumentError("sweep: --jonswap-grid hs=LIST,tp=LIST[,gamma=G] is required");
  }
  // "hs=2,3.5,tp=7,8.5,gamma=3.3": a "key=" item starts that key's list.
  std::vector<std::string> hs_items, tp_items, gamma_items;
  std::vector<std::string>* current = nullptr;
  for (const std::string& item : std::vector<std::string>(absl::StrSplit(*grid, ','))) {
    std::string value = item;
    if (const std::size_t eq = item.find('='); eq != std::string::npos) {
      const std::string key = item.substr(0, eq);
      current = key == "hs" ? &hs_items : key == "tp" ? &tp_items : key == "gamma" ? &gamma_items : nullptr;
      if (current == nullptr || !current->empty()) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "--jonswap-grid = '%s': key '%s' %s (allowed hs, tp, gamma, each once)", *grid, key,
            current == nullptr ? "unknown" : "repeated"));
      }
      value = item.substr(eq + 1);
    }
    if (current == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrFormat("--jonswap-grid = '%s': start with hs=LIST", *grid));
    }
    current->push_back(value);
  }
  if (hs_items.empty() || tp_items.empty() || gamma_items.size() > 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "--jonswap-grid = '%s': give hs=LIST and tp=LIST (and at most one gamma=G)", *grid));
  }
  absl::StatusOr<std::vector<double>> hs = ParseValueList("--jonswap-grid hs", absl::StrJoin(hs_items, ","));
  if (!hs.ok()) return hs.status();
  absl::StatusOr<std::vector<double>> tp = ParseValueList("--jonswap-grid tp", absl::StrJoin(tp_items, ","));
  if (!tp.ok()) return tp.status();
  if (!gamma_items.empty()) {
    absl::StatusOr<double> g = ParseNumber("--jonswap-grid gamma", gamma_items[0]);
    if (!g.ok()) return g.status();
    plan.gamma = *g;
  }
  const std::size_t n = speeds->size() * headings->size() * hs->size() * tp->size();
  if (n > kMaxCases) {
    return absl::InvalidArgumentError(
        absl::StrFormat("sweep: %d cases; at most %d per sweep", static_cast<int>(n), static_cast<int>(kMaxCases)));
  }
  for (double v : *speeds)
    for (double h : *headings)
      for (double s : *hs)
        for (double t : *tp) plan.cases.push_back({v, h, s, t});
  if (auto c = args.Value("--concurrency")) {
    absl::StatusOr<int> k = ParseInteger("--concurrency", *c);
    if (!k.ok()) return k.status();
    if (*k < 1 || *k > 64) {
      return absl::InvalidArgumentError(absl::StrFormat("--concurrency = %d: allowed 1..64", *k));
    }
    plan.concurrency = *k;
  }
  const std::optional<std::string> out = args.Value("--out");
  if (!out || out->empty()) return absl::InvalidArgumentError("sweep: --out FILE.csv is required");
  plan.out = *out;
  for (const char* own : {"--regular", "--spectrum", "--jonswap"}) {
    if (args.Has(own)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("sweep: %s is not allowed; the sea states come from --jonswap-grid", own));
    }
  }
  return plan;
}

absl::StatusOr<v1::RunRequest> SweepRunRequest(const std::string& hull_id, const ParsedArgs& args,
                                               const SweepPlan& plan, const SweepCase& c) {
  ParsedArgs one = args;
  for (const char* grid_flag : {"--jonswap-grid", "--concurrency", "--out", "--speed-kn", "--heading"}) {
    one.values.erase(grid_flag);
    one.repeated.erase(grid_flag);
  }
  one.values["--speed-kn"] = absl::StrFormat("%.17g", c.speed_kn);
  one.repeated["--heading"] = {absl::StrFormat("%.17g", c.heading_deg)};
  std::string sea = absl::StrFormat("hs=%.17g,tp=%.17g", c.hs_m, c.tp_s);
  if (plan.gamma) absl::StrAppendFormat(&sea, ",gamma=%.17g", *plan.gamma);
  one.values["--jonswap"] = sea;
  return ParseRunRequest(hull_id, one);
}

std::string SweepRoutingKey(const std::string& hull_id, double speed_kn) {
  return absl::StrFormat("%s@%gkn", hull_id, speed_kn);
}

std::string SweepCaseKey(const SweepCase& c) {
  return absl::StrFormat("%.10g,%.10g,%.10g,%.10g", c.speed_kn, c.heading_deg, c.hs_m, c.tp_s);
}

bool RowIsCase(const std::string& row, const SweepCase& c) {
  const std::vector<std::string> f = absl::StrSplit(row, ',');
  if (f.size() < 4) return false;
  const double want[4] = {c.speed_kn, c.heading_deg, c.hs_m, c.tp_s};
  for (int i = 0; i < 4; ++i) {
    double v = 0.0;
    if (!absl::SimpleAtod(f[static_cast<std::size_t>(i)], &v) || !Same(v, want[i])) return false;
  }
  return true;
}

}  // namespace seaway::client
