#include "fuzz/entries/fuzz_entries.h"

#include <cstdlib>
#include <string>
#include <string_view>

#include "seaway/v1/calm_water.pb.h"
#include "seaway/v1/coefficients.pb.h"
#include "seaway/v1/runs.pb.h"
#include "seaway/v1/tables.pb.h"
#include "server/calm_water_request.h"
#include "server/coefficient_request.h"
#include "server/run_request.h"
#include "server/table_settings.h"

namespace seaway::fuzz {
int FuzzRequest(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const void* wire = data + 1;
  const int n = static_cast<int>(size - 1);
  switch (data[0] % 4) {
    case 0: {
      v1::RunRequest r;
      if (!r.ParseFromArray(wire, n)) return 0;
      absl::StatusOr<server::RunSpec> spec = server::ValidateRunRequest(r);
      RequireMessage(spec.status());
      if (spec.ok()) {
        server::RunLimits small;  // low enough that the limit checks take both branches
        small.max_steps = 1000;
        small.max_components = 50;
        RequireMessage(server::CheckRunLimits(*spec, small));
        const std::string id(64, 'a');
        (void)server::CanonicalRunRequest(*spec, id);
        (void)server::RunKeyText(*spec, id, 9.81, 1, 1);
      }
      break;
    }
    case 1: {
      v1::TableSettings t;
      if (!t.ParseFromArray(wire, n)) return 0;
      RequireMessage(server::ValidateTableSettings(t).status());
      break;
    }
    case 2: {
      v1::CalmWaterRequest c;
      if (!c.ParseFromArray(wire, n)) return 0;
      RequireMessage(server::ValidateCalmWaterRequest(c).status());
      break;
    }
    default: {
      v1::ComputeCoefficientsRequest c;
      if (!c.ParseFromArray(wire, n)) return 0;
      RequireMessage(server::ValidateCoefficientGrid(c).status());
      break;
    }
  }
  return 0;
}

}  // namespace seaway::fuzz
