#include "client/appendage_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <utility>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace seaway::client {
namespace {

constexpr std::size_t kMaxFileBytes = 1 << 20;

struct KindKeys {
  std::vector<std::string> required;
  std::vector<std::string> optional;
};

const std::map<std::string, KindKeys>& Kinds() {
  static const auto* kinds = new std::map<std::string, KindKeys>{
      {"trim_flap", {{"chord_m", "span_m", "deflection_deg"}, {}}},
      {"interceptor", {{"height_m", "span_m", "equivalent_chord_m"}, {"fit"}}},
      {"hydrofoil",
       {{"span_m", "chord_m", "x_m", "z_m"},
        {"y_m", "setting_deg", "thickness_ratio", "chordwise_panels", "spanwise_panels"}}},
  };
  return *kinds;
}

}  // namespace

absl::Status ParseAppendageText(const std::string& file_name, const std::string& text,
                                google::protobuf::RepeatedPtrField<v1::Appendage>* out) {
  int line_number = 0;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_number;
    const std::size_t hash = raw.find('#');
    absl::string_view line = absl::StripAsciiWhitespace(raw.substr(0, hash));
    if (line.empty()) continue;
    auto error = [&](const std::string& what) {
      return absl::InvalidArgumentError(absl::StrFormat("%s:%d: %s", file_name, line_number, what));
    };
    const std::vector<std::string> fields = absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (fields.size() < 2) return error("expected NAME KIND key=value ...");
    const auto kind = Kinds().find(fields[1]);
    if (kind == Kinds().end()) {
      return error(absl::StrFormat("kind '%s': allowed trim_flap, interceptor, hydrofoil", fields[1]));
    }
    std::map<std::string, std::string> values;
    for (std::size_t i = 2; i < fields.size(); ++i) {
      const std::size_t eq = fields[i].find('=');
      if (eq == std::string::npos) return error(absl::StrFormat("'%s' is not key=value", fields[i]));
      const std::string key = fields[i].substr(0, eq);
      const KindKeys& k = kind->second;
      const bool known = std::find(k.required.begin(), k.required.end(), key) != k.required.end() ||
                         std::find(k.optional.begin(), k.optional.end(), key) != k.optional.end();
      if (!known) {
        std::vector<std::string> all = k.required;
        all.insert(all.end(), k.optional.begin(), k.optional.end());
        return error(absl::StrFormat("%s: unknown key '%s' (allowed %s)", fields[1], key,
                                     absl::StrJoin(all, ", ")));
      }
      if (!values.emplace(key, fields[i].substr(eq + 1)).second) {
        return error(absl::StrFormat("key '%s' given twice", key));
      }
    }
    for (const std::string& key : kind->second.required) {
      if (!values.count(key)) return error(absl::StrFormat("%s: %s is missing", fields[1], key));
    }
    auto number = [&](const std::string& key, double* v) -> absl::Status {
      if (!absl::SimpleAtod(values[key], v) || !std::isfinite(*v)) {
        return error(absl::StrFormat("%s = '%s' is not a number", key, values[key]));
      }
      return absl::OkStatus();
    };
    v1::Appendage a;
    a.set_name(fields[0]);
    double x = 0.0;
    if (fields[1] == "trim_flap") {
      v1::TrimFlap* f = a.mutable_trim_flap();
      if (absl::Status s = number("chord_m", &x); !s.ok()) return s;
      f->set_chord_m(x);
      if (absl::Status s = number("span_m", &x); !s.ok()) return s;
      f->set_span_m(x);
      if (absl::Status s = number("deflection_deg", &x); !s.ok()) return s;
      f->set_deflection_deg(x);
    } else if (fields[1] == "hydrofoil") {
      v1::Hydrofoil* h = a.mutable_hydrofoil();
      auto optional_number = [&](const std::string& key, double* v) -> absl::Status {
        return values.count(key) ? number(key, v) : absl::OkStatus();
      };
      auto count = [&](const std::string& key, int* v) -> absl::Status {
        if (!values.count(key)) return absl::OkStatus();
        if (!absl::SimpleAtoi(values[key], v)) {
          return error(absl::StrFormat("%s = '%s' is not an integer", key, values[key]));
        }
        return absl::OkStatus();
      };
      double span = 0, chord = 0, xm = 0, ym = 0, zm = 0, setting = 0, thickness = 0;
      int chordwise = 0, spanwise = 0;
      for (auto [key, v] : std::vector<std::pair<const char*, double*>>{
               {"span_m", &span}, {"chord_m", &chord}, {"x_m", &xm}, {"z_m", &zm}}) {
        if (absl::Status s = number(key, v); !s.ok()) return s;
      }
      for (auto [key, v] : std::vector<std::pair<const char*, double*>>{
               {"y_m", &ym}, {"setting_deg", &setting}, {"thickness_ratio", &thickness}}) {
        if (absl::Status s = optional_number(key, v); !s.ok()) return s;
      }
      if (values.count("thickness_ratio") && !(thickness > 0.0)) {
        return error(absl::StrFormat("thickness_ratio = %g: must be > 0 (allowed [0.02, 0.3])", thickness));
      }
      if (absl::Status s = count("chordwise_panels", &chordwise); !s.ok()) return s;
      if (absl::Status s = count("spanwise_panels", &spanwise); !s.ok()) return s;
      h->set_span_m(span);
      h->set_chord_m(chord);
      h->set_x_m(xm);
      h->set_y_m(ym);
      h->set_z_m(zm);
      h->set_setting_deg(setting);
      h->set_thickness_ratio(thickness);
      h->set_chordwise_panels(chordwise);
      h->set_spanwise_panels(spanwise);
    } else {
      v1::Interceptor* b = a.mutable_interceptor();
      if (absl::Status s = number("height_m", &x); !s.ok()) return s;
      b->set_height_m(x);
      if (absl::Status s = number("span_m", &x); !s.ok()) return s;
      b->set_span_m(x);
      if (absl::Status s = number("equivalent_chord_m", &x); !s.ok()) return s;
      b->set_equivalent_chord_m(x);
      if (values.count("fit")) {
        const std::string& fit = values["fit"];
        if (fit == "dawson-blount") {
          b->set_fit(v1::INTERCEPTOR_FIT_DAWSON_BLOUNT_2002);
        } else if (fit == "villa-brizzolara") {
          b->set_fit(v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009);
        } else {
          return error(absl::StrFormat("fit = '%s': allowed dawson-blount, villa-brizzolara", fit));
        }
      }
    }
    *out->Add() = std::move(a);
  }
  return absl::OkStatus();
}

absl::Status ReadAppendageFile(const std::string& path,
                               google::protobuf::RepeatedPtrField<v1::Appendage>* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrFormat("cannot open appendage file '%s'", path));
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes) {
    return absl::InvalidArgumentError(absl::StrFormat("appendage file '%s' is larger than 1 MiB", path));
  }
  return ParseAppendageText(path, text, out);
}

}  // namespace seaway::client
