#include "core/mesh/io/gdf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/mesh/io/raw_mesh.h"
#include "core/mesh/io/text_scanner.h"

namespace seaway::mesh {
namespace {

using io_internal::LineError;
using io_internal::ParseDouble;
using io_internal::ParseInteger;
using io_internal::Quote;
using io_internal::Token;

constexpr int kNumbersPerPanel = 12;
// Each number takes at least one digit and one separator: a cap on the panels that `bytes`
// can hold, so that a huge declared NPAN never drives an allocation.
constexpr std::size_t kMinBytesPerPanel = 2 * kNumbersPerPanel;
constexpr std::int64_t kMaxPanels = io_internal::kMaxVertices / 4;

// Reads header line `line` (2..4) and returns its first `count` tokens; the rest are comments.
absl::StatusOr<std::vector<std::string_view>> HeaderTokens(io_internal::TextScanner& scanner,
                                                           std::string_view source_name, int line,
                                                           int count, std::string_view what) {
  std::string_view text;
  if (!scanner.NextLine(&text)) {
    return LineError(source_name, line,
                     absl::StrFormat("file ends before line %d (%s)", line, what));
  }
  std::vector<std::string_view> tokens = io_internal::SplitTokens(text);
  if (static_cast<int>(tokens.size()) < count) {
    return LineError(source_name, line,
                     absl::StrFormat("expected %d numbers (%s), got %d", count, what,
                                     static_cast<int>(tokens.size())));
  }
  tokens.resize(static_cast<std::size_t>(count));
  return tokens;
}

absl::Status ParsePositive(std::string_view source_name, int line, std::string_view name,
                           std::string_view token) {
  double value = 0.0;
  if (!ParseDouble(token, &value)) {
    return LineError(source_name, line,
                     absl::StrFormat("expected a number for %s, got %s", name, Quote(token)));
  }
  if (!std::isfinite(value) || !(value > 0.0)) {
    return LineError(source_name, line,
                     absl::StrFormat("%s = %s: must be finite and > 0", name, Quote(token)));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> ParseSymmetryFlag(std::string_view source_name, std::string_view name,
                                       std::string_view token) {
  std::int64_t value = 0;
  if (!ParseInteger(token, &value) || (value != 0 && value != 1)) {
    return LineError(source_name, 3,
                     absl::StrFormat("%s must be 0 or 1, got %s", name, Quote(token)));
  }
  return value == 1;
}

}  // namespace

absl::StatusOr<PanelMesh> ReadGdf(std::string_view bytes, std::string_view source_name,
                                  double length_scale) {
  if (absl::Status s = io_internal::ValidateLengthScale(source_name, length_scale); !s.ok()) {
    return s;
  }
  io_internal::TextScanner scanner(bytes);
  std::string_view header;
  if (!scanner.NextLine(&header)) {
    return LineError(source_name, 1,
                     "empty file: expected a WAMIT GDF (line 1 header, line 2 ULEN GRAV, line 3 "
                     "ISX ISY, line 4 NPAN, then the panel vertices)");
  }

  absl::StatusOr<std::vector<std::string_view>> line2 =
      HeaderTokens(scanner, source_name, 2, 2, "ULEN GRAV");
  if (!line2.ok()) return line2.status();
  if (absl::Status s = ParsePositive(source_name, 2, "ULEN", (*line2)[0]); !s.ok()) return s;
  if (absl::Status s = ParsePositive(source_name, 2, "GRAV", (*line2)[1]); !s.ok()) return s;

  absl::StatusOr<std::vector<std::string_view>> line3 =
      HeaderTokens(scanner, source_name, 3, 2, "ISX ISY");
  if (!line3.ok()) return line3.status();
  io_internal::RawMesh raw;
  absl::StatusOr<bool> isx = ParseSymmetryFlag(source_name, "ISX", (*line3)[0]);
  if (!isx.ok()) return isx.status();
  absl::StatusOr<bool> isy = ParseSymmetryFlag(source_name, "ISY", (*line3)[1]);
  if (!isy.ok()) return isy.status();
  raw.symmetry.about_x0 = *isx;
  raw.symmetry.about_y0 = *isy;

  absl::StatusOr<std::vector<std::string_view>> line4 =
      HeaderTokens(scanner, source_name, 4, 1, "NPAN");
  if (!line4.ok()) return line4.status();
  std::int64_t npan = 0;
  const std::string_view npan_token = (*line4)[0];
  if (!ParseInteger(npan_token, &npan)) {
    return LineError(
        source_name, 4,
        absl::StrCat("expected the panel count NPAN (an integer), got ", Quote(npan_token)));
  }
  if (npan < 1 || npan > kMaxPanels) {
    return LineError(source_name, 4,
                     absl::StrFormat("panel count NPAN = %d must be in 1..%d", npan, kMaxPanels));
  }

  const std::size_t capacity =
      std::min(static_cast<std::size_t>(npan), bytes.size() / kMinBytesPerPanel + 1);
  raw.vertices.reserve(4 * capacity);
  raw.vertex_lines.reserve(4 * capacity);
  raw.panels.reserve(capacity);
  Token token;
  for (std::int64_t p = 0; p < npan; ++p) {
    for (int corner = 0; corner < 4; ++corner) {
      Eigen::Vector3d vertex;
      std::int64_t vertex_line = 0;
      for (int axis = 0; axis < 3; ++axis) {
        if (!scanner.NextToken(&token)) {
          const int got = 3 * corner + axis;
          return LineError(
              source_name, scanner.LastLine(),
              absl::StrFormat("panel count %d declared on line 4 but file ends after %d panels%s",
                              npan, p,
                              got == 0 ? std::string()
                                       : absl::StrFormat(" (panel %d has %d of its %d numbers)",
                                                         p + 1, got, kNumbersPerPanel)));
        }
        std::string problem;
        if (!io_internal::ParseCoordinate(token.text, axis, length_scale, &vertex[axis],
                                          &problem)) {
          return LineError(source_name, token.line,
                           absl::StrFormat("panel %d vertex %d: %s", p + 1, corner + 1, problem));
        }
        if (axis == 0) vertex_line = token.line;
      }
      raw.vertices.push_back(vertex);
      raw.vertex_lines.push_back(vertex_line);
    }
    Panel panel;
    const auto first = static_cast<std::int32_t>(4 * p);
    panel.vertices = {first, first + 1, first + 2, first + 3};
    raw.panels.push_back(panel);
  }
  if (scanner.NextToken(&token)) {
    return LineError(source_name, token.line,
                     absl::StrFormat("unexpected data %s after the %d panels declared on line 4 "
                                     "(is NPAN too small?)",
                                     Quote(token.text), npan));
  }
  return io_internal::FinishMesh(std::move(raw), source_name);
}

}  // namespace seaway::mesh
