#pragma once
// The appendage file of `seaway hull add --appendage FILE`: one transom appendage per line,
// '#' starts a comment, blank lines are skipped, fields are separated by white space:
//
//   NAME trim_flap chord_m=C span_m=S deflection_deg=D
//   NAME interceptor height_m=H span_m=S equivalent_chord_m=L [fit=dawson-blount|villa-brizzolara]
//   NAME hydrofoil span_m=S chord_m=C x_m=X z_m=Z [y_m=Y] [setting_deg=A] [thickness_ratio=T]
//        [chordwise_panels=N] [spanwise_panels=M]
//
// A hydrofoil (hull.proto Hydrofoil) is panelled and solved with the hull: quarter chord at
// (X, 0, Z) in the hull's frame (Y > 0: a pair of fins at +-Y), set A degrees nose up.
//
// NAME: [A-Za-z0-9_]{1,32}. Lengths in metres, the deflection in degrees (trailing edge down).
// The server checks the ranges (against the hull's transom for TrimFlap and Interceptor).

#include <string>

#include "absl/status/status.h"
#include "google/protobuf/repeated_field.h"
#include "seaway/v1/hull.pb.h"

namespace seaway::client {

// Appends the appendages of `text` to `out`. InvalidArgument "<file>:<line>: ..." naming the
// field: an unknown kind or key, a missing or repeated key, a value that is not a number.
absl::Status ParseAppendageText(const std::string& file_name, const std::string& text,
                                google::protobuf::RepeatedPtrField<v1::Appendage>* out);

// Reads `path` (at most 1 MiB) and parses it. NotFound when it cannot be opened.
absl::Status ReadAppendageFile(const std::string& path,
                               google::protobuf::RepeatedPtrField<v1::Appendage>* out);

}  // namespace seaway::client
