#pragma once
// Progress of a table build (or of a run) as the client shows it: on a terminal one line redrawn
// in place ("memory  [#########-----------]  45%  ETA 12 s"), otherwise plain lines, one per
// phase change and per 10 % step, so logs stay short.

#include <cstdio>
#include <string>
#include <utility>

#include "seaway/v1/tables.pb.h"

namespace seaway::client {

// The bar text for a terminal line (no carriage return), `width` characters of bar.
std::string FormatProgressBar(const v1::TablesProgress& progress, int width);
// One plain line ("tables: memory 40% (ETA 12 s)"; `label` replaces "tables"), without a newline.
std::string FormatProgressLine(const v1::TablesProgress& progress,
                               const std::string& label = "tables");

class ProgressDisplay {
 public:
  ProgressDisplay(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}
  // Plain lines of this display start with `label` ("run: ...") instead of "tables".
  void set_label(std::string label) { label_ = std::move(label); }
  ~ProgressDisplay() { Finish(); }
  void Update(const v1::TablesProgress& progress);
  // Ends the redrawn line (terminal); idempotent.
  void Finish();

 private:
  std::FILE* out_;
  bool terminal_;
  bool drawn_ = false;      // a terminal line is open
  std::string label_ = "tables";
  std::string last_phase_;  // plain mode: last printed phase
  int last_decile_ = -1;    // plain mode: last printed 10 % step
};

}  // namespace seaway::client
