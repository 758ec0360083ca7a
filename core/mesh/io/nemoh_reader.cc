#include "core/mesh/io/nemoh_reader.h"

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
using io_internal::ParseInteger;
using io_internal::Quote;

// The next non-blank line's tokens and its line number; false at the end of the text.
bool NextDataLine(io_internal::TextScanner& scanner, std::vector<std::string_view>* tokens,
                  std::int64_t* line) {
  std::string_view text;
  while (true) {
    *line = scanner.line();
    if (!scanner.NextLine(&text)) return false;
    *tokens = io_internal::SplitTokens(text);
    if (!tokens->empty()) return true;
  }
}

absl::Status ReadHeader(io_internal::TextScanner& scanner, std::string_view source_name,
                        MeshSymmetry* symmetry) {
  std::vector<std::string_view> tokens;
  std::int64_t line = 1;
  if (!NextDataLine(scanner, &tokens, &line)) {
    return LineError(source_name, 1, "empty file: expected a Nemoh mesh, first line '2 ISYM'");
  }
  std::int64_t marker = 0;
  if (!ParseInteger(tokens[0], &marker) || marker != 2) {
    return LineError(source_name, line,
                     absl::StrCat("expected '2' (the Nemoh mesh format marker) as the first "
                                  "number of the header '2 ISYM', got ",
                                  Quote(tokens[0])));
  }
  if (tokens.size() < 2) {
    return LineError(source_name, line, "expected 2 numbers '2 ISYM', got 1");
  }
  std::int64_t isym = 0;
  if (!ParseInteger(tokens[1], &isym) || (isym != 0 && isym != 1)) {
    return LineError(source_name, line,
                     absl::StrCat("ISYM must be 0 or 1, got ", Quote(tokens[1])));
  }
  symmetry->about_y0 = isym == 1;
  return absl::OkStatus();
}

absl::Status ReadNodes(io_internal::TextScanner& scanner, std::string_view source_name,
                       double length_scale, io_internal::RawMesh* raw) {
  std::vector<std::string_view> tokens;
  std::int64_t line = 0;
  while (true) {
    if (!NextDataLine(scanner, &tokens, &line)) {
      return LineError(source_name, scanner.LastLine(),
                       absl::StrFormat("file ends after %d nodes, before the end-of-nodes line "
                                       "'0 0. 0. 0.'",
                                       raw->vertices.size()));
    }
    std::int64_t id = 0;
    if (!ParseInteger(tokens[0], &id)) {
      return LineError(source_name, line,
                       absl::StrCat("expected a node line 'id x y z' with an integer id, got ",
                                    Quote(tokens[0])));
    }
    if (id == 0) break;
    const auto expected = static_cast<std::int64_t>(raw->vertices.size()) + 1;
    if (id != expected) {
      return LineError(source_name, line,
                       absl::StrFormat("node id %d out of sequence: expected %d (nodes are "
                                       "numbered 1, 2, 3, ... in file order)",
                                       id, expected));
    }
    if (tokens.size() < 4) {
      return LineError(
          source_name, line,
          absl::StrFormat("node %d: expected 4 numbers 'id x y z', got %d", id, tokens.size()));
    }
    if (expected > io_internal::kMaxVertices) {
      return LineError(source_name, line, "too many nodes for 32-bit vertex indices");
    }
    Eigen::Vector3d vertex;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string_view token = tokens[static_cast<std::size_t>(axis) + 1];
      std::string problem;
      if (!io_internal::ParseCoordinate(token, axis, length_scale, &vertex[axis], &problem)) {
        return LineError(source_name, line, absl::StrFormat("node %d: %s", id, problem));
      }
    }
    raw->vertices.push_back(vertex);
    raw->vertex_lines.push_back(line);
  }
  if (raw->vertices.empty()) {
    return LineError(source_name, line, "end-of-nodes line before any node: the mesh is empty");
  }
  return absl::OkStatus();
}

absl::Status ReadPanels(io_internal::TextScanner& scanner, std::string_view source_name,
                        io_internal::RawMesh* raw) {
  const auto node_count = static_cast<std::int64_t>(raw->vertices.size());
  std::vector<std::string_view> tokens;
  std::int64_t line = 0;
  while (true) {
    if (!NextDataLine(scanner, &tokens, &line)) {
      return LineError(source_name, scanner.LastLine(),
                       absl::StrFormat("file ends after %d panels, before the end-of-panels line "
                                       "'0 0 0 0'",
                                       raw->panels.size()));
    }
    const auto number = static_cast<std::int64_t>(raw->panels.size()) + 1;
    if (tokens.size() < 4) {
      return LineError(source_name, line,
                       absl::StrFormat("panel %d: expected 4 node ids 'n1 n2 n3 n4', got %d "
                                       "numbers",
                                       number, tokens.size()));
    }
    std::int64_t ids[4] = {0, 0, 0, 0};
    for (int c = 0; c < 4; ++c) {
      const std::string_view token = tokens[static_cast<std::size_t>(c)];
      if (!ParseInteger(token, &ids[c])) {
        return LineError(
            source_name, line,
            absl::StrFormat("panel %d: expected an integer node id, got %s", number, Quote(token)));
      }
    }
    if (ids[0] == 0 && ids[1] == 0 && ids[2] == 0 && ids[3] == 0) break;
    Panel panel;
    for (int c = 0; c < 4; ++c) {
      if (ids[c] < 1 || ids[c] > node_count) {
        return LineError(source_name, line,
                         absl::StrFormat("panel %d: vertex index %d out of range 1..%d", number,
                                         ids[c], node_count));
      }
      panel.vertices[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(ids[c] - 1);
    }
    raw->panels.push_back(panel);
  }
  if (raw->panels.empty()) {
    return LineError(source_name, line,
                     "end-of-panels line before any panel: the mesh has no panels");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<PanelMesh> ReadNemoh(std::string_view bytes, std::string_view source_name,
                                    double length_scale) {
  if (absl::Status s = io_internal::ValidateLengthScale(source_name, length_scale); !s.ok()) {
    return s;
  }
  io_internal::TextScanner scanner(bytes);
  io_internal::RawMesh raw;
  if (absl::Status s = ReadHeader(scanner, source_name, &raw.symmetry); !s.ok()) return s;
  if (absl::Status s = ReadNodes(scanner, source_name, length_scale, &raw); !s.ok()) return s;
  if (absl::Status s = ReadPanels(scanner, source_name, &raw); !s.ok()) return s;
  return io_internal::FinishMesh(std::move(raw), source_name);
}

}  // namespace seaway::mesh
