#include "client/hydrodynamics_commands.h"

#include <grpcpp/grpcpp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "client/coefficient_csv.h"
#include "client/json_writer.h"
#include "client/progress_display.h"
#include "client/rpc_status.h"
#include "client/table_args.h"
#include "seaway/v1/hydrodynamics_service.grpc.pb.h"

namespace seaway::client {
namespace {

constexpr double kBytesPerMiB = 1024.0 * 1024.0;

std::unique_ptr<ProgressDisplay> MakeDisplay(const CommandContext& context) {
  // --json keeps stdout for the JSON document; progress then goes to stderr.
  std::FILE* out = context.json ? stderr : stdout;
  return std::make_unique<ProgressDisplay>(out, isatty(fileno(out)) == 1);
}

void SetStreamDeadline(grpc::ClientContext& rpc, const CommandContext& context) {
  if (!context.timeout_given) return;
  rpc.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::milliseconds(static_cast<long long>(context.timeout_s * 1000)));
}

const char* OriginPhrase(v1::TablesOrigin origin) {
  switch (origin) {
    case v1::TABLES_ORIGIN_ALREADY_BUILT:
      return "already built";
    case v1::TABLES_ORIGIN_LOADED_FROM_FILE:
      return "loaded from file";
    case v1::TABLES_ORIGIN_NEWLY_BUILT:
      return "newly built";
    default:
      return "ready";
  }
}

const char* OriginKey(v1::TablesOrigin origin) {
  switch (origin) {
    case v1::TABLES_ORIGIN_ALREADY_BUILT:
      return "already_built";
    case v1::TABLES_ORIGIN_LOADED_FROM_FILE:
      return "loaded_from_file";
    case v1::TABLES_ORIGIN_NEWLY_BUILT:
      return "newly_built";
    default:
      return "unspecified";
  }
}

std::string FormatSummary(const v1::TablesSummary& t) {
  std::string s = absl::StrFormat("tables %s for hull %s (%s)\n", OriginPhrase(t.origin()),
                                  t.hull_id(), t.hull_name());
  s += absl::StrFormat("  speed     %.6g m/s (%.6g kn), dt %.6g s, K %d steps, g %.6g m/s^2\n",
                       t.speed_m_s(), t.speed_m_s() / kMetresPerSecondPerKnot, t.time_step_s(),
                       t.memory_steps(), t.gravity_m_s2());
  s += absl::StrFormat("  panels    %d%s\n", t.panels(),
                       t.symmetric_y() ? " (stored half, symmetric about y = 0)" : "");
  s += absl::StrFormat("  size      %.1f MiB memory tables, %.1f MiB Rankine matrices\n",
                       t.memory_table_bytes() / kBytesPerMiB, t.rankine_bytes() / kBytesPerMiB);
  s += absl::StrFormat("  time      built in %.2f s; this request %.2f s\n", t.build_seconds(),
                       t.request_seconds());
  s += absl::StrFormat("  file      %s\n",
                       t.file().empty() ? "(not saved)" : t.file() + " (in the server's data dir)");
  if (t.last_lag_relative_magnitude() > 0.0) {
    s += absl::StrFormat("  last lag  %.3g of the kernels' peak (memory truncation)\n",
                         t.last_lag_relative_magnitude());
  }
  for (const std::string& w : t.warnings()) s += "  warning: " + w + "\n";
  return s;
}

void WriteSummaryJson(const v1::TablesSummary& t, JsonWriter& json) {
  json.BeginObject()
      .Key("origin")
      .String(OriginKey(t.origin()))
      .Key("hull_id")
      .String(t.hull_id())
      .Key("hull_name")
      .String(t.hull_name())
      .Key("speed_m_s")
      .Number(t.speed_m_s())
      .Key("time_step_s")
      .Number(t.time_step_s())
      .Key("memory_steps")
      .Integer(t.memory_steps())
      .Key("gravity_m_s2")
      .Number(t.gravity_m_s2())
      .Key("panels")
      .Integer(t.panels())
      .Key("symmetric_y")
      .Bool(t.symmetric_y())
      .Key("memory_table_bytes")
      .Integer(t.memory_table_bytes())
      .Key("rankine_bytes")
      .Integer(t.rankine_bytes())
      .Key("build_seconds")
      .Number(t.build_seconds())
      .Key("request_seconds")
      .Number(t.request_seconds())
      .Key("file")
      .String(t.file())
      .Key("code_version")
      .Integer(t.code_version())
      .Key("last_lag_relative_magnitude")
      .Number(t.last_lag_relative_magnitude())
      .Key("warnings")
      .BeginArray();
  for (const std::string& w : t.warnings()) json.String(w);
  json.EndArray().EndObject();
}

// Reads a progress/result stream to its end; `on_final` takes the last (non-progress) message.
template <typename Response, typename OnFinal>
absl::Status ReadStream(const CommandContext& context,
                        grpc::ClientReaderInterface<Response>& reader, OnFinal on_final) {
  std::unique_ptr<ProgressDisplay> display = MakeDisplay(context);
  Response response;
  bool got_final = false;
  while (reader.Read(&response)) {
    if (response.has_progress()) {
      display->Update(response.progress());
    } else {
      display->Finish();
      on_final(response);
      got_final = true;
    }
  }
  display->Finish();
  if (absl::Status s = FromGrpc(reader.Finish(), context.server); !s.ok()) return s;
  if (!got_final) return absl::InternalError("the server ended the stream without a result");
  return absl::OkStatus();
}

absl::Status WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return absl::UnavailableError(absl::StrFormat("cannot write '%s'", path));
  return absl::OkStatus();
}

// Data lines (not '#', not the header) of a CSV text.
long long DataRows(const std::string& csv) {
  long long lines = 0, comments = 0;
  bool line_start = true;
  for (char ch : csv) {
    if (line_start && ch == '#') ++comments;
    if (ch == '\n') ++lines;
    line_start = ch == '\n';
  }
  return lines - comments - 1;
}

}  // namespace

absl::Status RunPrepareCommand(const CommandContext& context, const ParsedArgs& args) {
  if (args.positional.size() != 1) {
    return absl::InvalidArgumentError(
        "usage: seaway prepare HULL --speed-kn V [--dt 0.05] [--memory-steps 100]");
  }
  v1::PrepareTablesRequest request;
  absl::StatusOr<v1::TableSettings> settings = ParseTableSettings(args.positional[0], args);
  if (!settings.ok()) return settings.status();
  *request.mutable_tables() = *settings;
  auto stub = v1::HydrodynamicsService::NewStub(context.channel);
  grpc::ClientContext rpc;
  SetStreamDeadline(rpc, context);
  std::unique_ptr<grpc::ClientReader<v1::PrepareTablesResponse>> reader =
      stub->PrepareTables(&rpc, request);
  v1::TablesSummary summary;
  absl::Status s = ReadStream(context, *reader,
                              [&](const v1::PrepareTablesResponse& r) { summary = r.summary(); });
  if (!s.ok()) return s;
  if (context.json) {
    JsonWriter json;
    WriteSummaryJson(summary, json);
    std::cout << json.text() << "\n";
  } else {
    std::cout << FormatSummary(summary);
  }
  return absl::OkStatus();
}

absl::Status RunCoefficientsCommand(const CommandContext& context, const ParsedArgs& args) {
  if (args.positional.size() != 1 || !args.Has("--omega") || !args.Has("--out")) {
    return absl::InvalidArgumentError(
        "usage: seaway coefficients HULL --speed-kn V --omega MIN:MAX:N [--heading DEG ...] "
        "[--dt S] [--memory-steps K] --out PREFIX");
  }
  v1::ComputeCoefficientsRequest request;
  absl::StatusOr<v1::TableSettings> settings = ParseTableSettings(args.positional[0], args);
  if (!settings.ok()) return settings.status();
  *request.mutable_tables() = *settings;
  if (absl::Status s = ParseOmegaGrid(*args.Value("--omega"), &request); !s.ok()) return s;
  absl::StatusOr<std::vector<double>> headings = ParseHeadings(args);
  if (!headings.ok()) return headings.status();
  for (double h : *headings) request.add_headings_deg(h);

  auto stub = v1::HydrodynamicsService::NewStub(context.channel);
  grpc::ClientContext rpc;
  SetStreamDeadline(rpc, context);
  std::unique_ptr<grpc::ClientReader<v1::ComputeCoefficientsResponse>> reader =
      stub->ComputeCoefficients(&rpc, request);
  v1::Coefficients result;
  absl::Status s = ReadStream(
      context, *reader, [&](const v1::ComputeCoefficientsResponse& r) { result = r.result(); });
  if (!s.ok()) return s;

  const std::string prefix = *args.Value("--out");
  struct Output {
    std::string path;
    std::string text;
  };
  std::vector<Output> outputs = {{prefix + "_radiation.csv", RadiationCsv(result)},
                                 {prefix + "_excitation.csv", ExcitationCsv(result)}};
  if (result.raos_size() > 0) outputs.push_back({prefix + "_rao.csv", RaoCsv(result)});
  if (result.deflection_size() > 0) outputs.push_back({prefix + "_deflection.csv", DeflectionCsv(result)});
  for (const Output& o : outputs) {
    if (absl::Status w = WriteFile(o.path, o.text); !w.ok()) return w;
  }
  if (context.json) {
    JsonWriter json;
    json.BeginObject().Key("tables");
    WriteSummaryJson(result.tables(), json);
    json.Key("files").BeginArray();
    for (const Output& o : outputs) {
      json.BeginObject().Key("path").String(o.path).Key("rows").Integer(DataRows(o.text));
      json.EndObject();
    }
    json.EndArray().Key("raos_omitted_reason").String(result.raos_omitted_reason());
    json.Key("warnings").BeginArray();
    for (const std::string& w : result.warnings()) json.String(w);
    json.EndArray().Key("seconds").Number(result.seconds()).EndObject();
    std::cout << json.text() << "\n";
  } else {
    std::cout << FormatSummary(result.tables());
    for (const Output& o : outputs) {
      std::cout << absl::StrFormat("wrote %s (%d rows)\n", o.path, DataRows(o.text));
    }
    if (!result.raos_omitted_reason().empty()) std::cout << result.raos_omitted_reason() << "\n";
    for (const std::string& w : result.warnings()) std::cout << "warning: " << w << "\n";
    std::cout << absl::StrFormat("coefficients computed in %.2f s\n", result.seconds());
  }
  return absl::OkStatus();
}

}  // namespace seaway::client
