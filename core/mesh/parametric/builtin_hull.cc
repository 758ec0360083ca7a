#include "core/mesh/parametric/builtin_hull.h"

#include <map>
#include <utility>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/mesh/parametric/fast_monohull.h"
#include "core/mesh/parametric/primitives.h"
#include "core/mesh/parametric/wigley.h"

namespace seaway::mesh {
namespace {

// Key (lower case) -> value text (whitespace stripped), as given in the spec.
using Values = std::map<std::string, std::string>;
// Key -> canonical value text; std::map keeps the keys in alphabetical order.
using Canonical = std::map<std::string, std::string>;

std::string_view Strip(std::string_view s) {
  constexpr std::string_view kSpace = " \t\n\r\f\v";
  const std::size_t begin = s.find_first_not_of(kSpace);
  if (begin == std::string_view::npos) return {};
  return s.substr(begin, s.find_last_not_of(kSpace) - begin + 1);
}

std::string Lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return r;
}

// Debian's Abseil has its own string_view type.
absl::string_view AbslView(std::string_view s) { return absl::string_view(s.data(), s.size()); }

std::string Real(double v) { return absl::StrFormat("%.17g", v); }
std::string Integer(int v) { return absl::StrFormat("%d", v); }

absl::StatusOr<double> GetReal(const Values& values, const std::string& key, double fallback) {
  auto it = values.find(key);
  if (it == values.end()) return fallback;
  double v = 0.0;
  if (!absl::SimpleAtod(AbslView(it->second), &v)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("bad number '%s' for key '%s'", it->second, key));
  }
  return v;
}

absl::StatusOr<int> GetInteger(const Values& values, const std::string& key, int fallback) {
  auto it = values.find(key);
  if (it == values.end()) return fallback;
  int v = 0;
  if (!absl::SimpleAtoi(AbslView(it->second), &v)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("bad number '%s' for key '%s' (expected an integer)", it->second, key));
  }
  return v;
}

// Unwraps a StatusOr into `out` or returns its status from the enclosing function (local to
// this file; #undef-ed below).
#define BUILTIN_HULL_ASSIGN_OR_RETURN_IMPL(out, expr, tmp) \
  auto tmp = (expr);                                       \
  if (!tmp.ok()) return tmp.status();                      \
  out = *std::move(tmp)
#define BUILTIN_HULL_CONCAT_INNER(a, b) a##b
#define BUILTIN_HULL_CONCAT(a, b) BUILTIN_HULL_CONCAT_INNER(a, b)
#define BUILTIN_HULL_ASSIGN_OR_RETURN(out, expr) \
  BUILTIN_HULL_ASSIGN_OR_RETURN_IMPL(out, expr, BUILTIN_HULL_CONCAT(status_or_, __LINE__))

BuiltinHull Finish(std::string_view kind, PanelMesh surface, const Canonical& canonical) {
  BuiltinHull hull;
  hull.surface = std::move(surface);
  hull.kind = std::string(kind);
  std::vector<std::string> items;
  for (const auto& [key, value] : canonical) items.push_back(key + "=" + value);
  hull.canonical_spec = hull.kind + ":" + absl::StrJoin(items, ",");
  return hull;
}

absl::StatusOr<BuiltinHull> BuildHemisphere(const Values& v) {
  HemisphereSpec spec;
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.radius_m, GetReal(v, "radius", spec.radius_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.panels, GetInteger(v, "panels", spec.panels));
  BUILTIN_HULL_ASSIGN_OR_RETURN(PanelMesh mesh, MakeHemisphere(spec));
  return Finish("hemisphere", std::move(mesh),
                {{"panels", Integer(spec.panels)}, {"radius", Real(spec.radius_m)}});
}

absl::StatusOr<BuiltinHull> BuildCylinder(const Values& v) {
  VerticalCylinderSpec spec;
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.radius_m, GetReal(v, "radius", spec.radius_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.draft_m, GetReal(v, "draft", spec.draft_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.panels, GetInteger(v, "panels", spec.panels));
  BUILTIN_HULL_ASSIGN_OR_RETURN(PanelMesh mesh, MakeVerticalCylinder(spec));
  return Finish("cylinder", std::move(mesh),
                {{"draft", Real(spec.draft_m)},
                 {"panels", Integer(spec.panels)},
                 {"radius", Real(spec.radius_m)}});
}

absl::StatusOr<BuiltinHull> BuildBox(const Values& v) {
  BoxBargeSpec spec;
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.length_m, GetReal(v, "length", spec.length_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.beam_m, GetReal(v, "beam", spec.beam_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.draft_m, GetReal(v, "draft", spec.draft_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.panels, GetInteger(v, "panels", spec.panels));
  BUILTIN_HULL_ASSIGN_OR_RETURN(PanelMesh mesh, MakeBoxBarge(spec));
  return Finish("box", std::move(mesh),
                {{"beam", Real(spec.beam_m)},
                 {"draft", Real(spec.draft_m)},
                 {"length", Real(spec.length_m)},
                 {"panels", Integer(spec.panels)}});
}

absl::StatusOr<BuiltinHull> BuildWigley(const Values& v) {
  WigleySpec spec;
  if (auto it = v.find("model"); it != v.end()) {
    BUILTIN_HULL_ASSIGN_OR_RETURN(spec.model, ParseWigleyModel(it->second));
  }
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.length_m, GetReal(v, "length", spec.length_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.panels, GetInteger(v, "panels", spec.panels));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.freeboard_m, GetReal(v, "freeboard", spec.freeboard_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(const WigleySpec resolved, ResolveWigleySpec(spec));
  BUILTIN_HULL_ASSIGN_OR_RETURN(PanelMesh mesh, MakeWigley(resolved));
  return Finish("wigley", std::move(mesh),
                {{"freeboard", Real(resolved.freeboard_m)},
                 {"length", Real(resolved.length_m)},
                 {"model", std::string(WigleyModelName(resolved.model))},
                 {"panels", Integer(resolved.panels)}});
}

absl::StatusOr<BuiltinHull> BuildFastMonohull(FastMonohullKind kind, std::string_view name,
                                              const Values& v) {
  FastMonohullSpec spec;
  spec.kind = kind;
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.panels, GetInteger(v, "panels", spec.panels));
  BUILTIN_HULL_ASSIGN_OR_RETURN(spec.freeboard_m, GetReal(v, "freeboard", spec.freeboard_m));
  BUILTIN_HULL_ASSIGN_OR_RETURN(PanelMesh mesh, MakeFastMonohull(spec));
  BuiltinHull hull =
      Finish(name, std::move(mesh),
             {{"freeboard", Real(spec.freeboard_m)}, {"panels", Integer(spec.panels)}});
  hull.target_gm_t_m = PublishedParticulars(kind).gm_t_m;
  return hull;
}

absl::StatusOr<BuiltinHull> BuildPhf(const Values& v) {
  return BuildFastMonohull(FastMonohullKind::kPhf, "phf", v);
}
absl::StatusOr<BuiltinHull> BuildAxe(const Values& v) {
  return BuildFastMonohull(FastMonohullKind::kAxe, "axe", v);
}

#undef BUILTIN_HULL_ASSIGN_OR_RETURN
#undef BUILTIN_HULL_ASSIGN_OR_RETURN_IMPL
#undef BUILTIN_HULL_CONCAT
#undef BUILTIN_HULL_CONCAT_INNER

struct HullKind {
  std::string_view name;
  std::vector<std::string_view> keys;  // alphabetical
  absl::StatusOr<BuiltinHull> (*build)(const Values&);
};

// Alphabetical by name.
const std::vector<HullKind>& HullKinds() {
  static const auto* kinds = new std::vector<HullKind>{
      {"axe", {"freeboard", "panels"}, &BuildAxe},
      {"box", {"beam", "draft", "length", "panels"}, &BuildBox},
      {"cylinder", {"draft", "panels", "radius"}, &BuildCylinder},
      {"hemisphere", {"panels", "radius"}, &BuildHemisphere},
      {"phf", {"freeboard", "panels"}, &BuildPhf},
      {"wigley", {"freeboard", "length", "model", "panels"}, &BuildWigley},
  };
  return *kinds;
}

template <typename Range>
std::string JoinViews(const Range& views) {
  std::vector<std::string> parts;
  for (std::string_view s : views) parts.emplace_back(s);
  return absl::StrJoin(parts, ", ");
}

absl::StatusOr<BuiltinHull> Parse(std::string_view spec) {
  const std::string_view text = Strip(spec);
  if (text.empty()) {
    return absl::InvalidArgumentError("empty spec (expected NAME[:KEY=VALUE[,KEY=VALUE]...])");
  }
  const std::size_t colon = text.find(':');
  const std::string_view name = Strip(text.substr(0, colon));
  const std::string lower_name = Lower(name);
  const HullKind* kind = nullptr;
  std::vector<std::string_view> names;
  for (const HullKind& k : HullKinds()) {
    names.push_back(k.name);
    if (k.name == lower_name) kind = &k;
  }
  if (name.empty()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("missing hull name before ':' (allowed: %s)", JoinViews(names)));
  }
  if (kind == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrFormat("unknown hull '%s' (allowed: %s)", std::string(name), JoinViews(names)));
  }
  Values values;
  if (colon != std::string_view::npos) {
    std::string_view rest = text.substr(colon + 1);
    if (Strip(rest).empty()) {
      return absl::InvalidArgumentError("missing KEY=VALUE after ':'");
    }
    while (true) {
      const std::size_t comma = rest.find(',');
      const std::string_view item = Strip(rest.substr(0, comma));
      if (item.empty()) {
        return absl::InvalidArgumentError("empty KEY=VALUE item (a stray ',')");
      }
      const std::size_t equals = item.find('=');
      if (equals == std::string_view::npos) {
        return absl::InvalidArgumentError(
            absl::StrFormat("missing '=' in '%s' (expected KEY=VALUE)", std::string(item)));
      }
      const std::string key = Lower(Strip(item.substr(0, equals)));
      const std::string_view value = Strip(item.substr(equals + 1));
      if (key.empty()) {
        return absl::InvalidArgumentError(
            absl::StrFormat("missing key before '=' in '%s'", std::string(item)));
      }
      bool known = false;
      for (std::string_view k : kind->keys) known = known || k == key;
      if (!known) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "unknown key '%s' for %s (allowed: %s)", std::string(Strip(item.substr(0, equals))),
            kind->name, JoinViews(kind->keys)));
      }
      if (values.count(key) > 0) {
        return absl::InvalidArgumentError(absl::StrFormat("duplicate key '%s'", key));
      }
      if (value.empty()) {
        return absl::InvalidArgumentError(absl::StrFormat("missing value for key '%s'", key));
      }
      values[key] = std::string(value);
      if (comma == std::string_view::npos) break;
      rest = rest.substr(comma + 1);
    }
  }
  return kind->build(values);
}

}  // namespace

absl::StatusOr<BuiltinHull> MakeBuiltinHull(std::string_view spec) {
  absl::StatusOr<BuiltinHull> hull = Parse(spec);
  if (!hull.ok()) {
    return absl::Status(hull.status().code(),
                        absl::StrFormat("hull spec '%s': %s", std::string(spec),
                                        std::string(hull.status().message())));
  }
  return hull;
}

}  // namespace seaway::mesh
