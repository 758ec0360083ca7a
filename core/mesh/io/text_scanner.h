#pragma once
// Internal to the mesh readers: a bounds-safe scanner over the bytes of a text mesh file that
// hands out whitespace-separated tokens together with their 1-based line numbers, and the
// number parsing and token quoting that every text reader's error messages share.
//
// Line ends are "\n", "\r\n" or a lone "\r"; separators are space, tab, vertical tab and form
// feed. Commas are NOT separators: "1,5" is one (malformed) token, so a decimal comma is
// reported instead of being silently read as two numbers.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/strings/string_view.h"

namespace seaway::mesh::io_internal {

// Debian's Abseil is built with its own absl::string_view (not an alias of std::string_view);
// this converts for the absl string functions.
inline absl::string_view AsAbsl(std::string_view s) {
  return absl::string_view(s.data(), s.size());
}

struct Token {
  std::string_view text;  // a view into the scanned bytes; never empty
  std::int64_t line = 0;  // 1-based
};

class TextScanner {
 public:
  explicit TextScanner(std::string_view text) : text_(text) {}

  // Returns the rest of the current line (without its line end) and moves to the start of the
  // next line. False at the end of the text (a final line without a line end still counts).
  bool NextLine(std::string_view* line);

  // The next token, crossing line ends. False at the end of the text.
  bool NextToken(Token* token);

  // Skips whatever remains of the current line, line end included.
  void SkipRestOfLine();

  // 1-based line number of the next unread byte.
  std::int64_t line() const { return line_; }

  // 1-based number of the last line that holds any byte (for "file ends ..." messages).
  std::int64_t LastLine() const;

 private:
  // Consumes the line end at pos_ (one of "\n", "\r\n", "\r"), if any.
  bool ConsumeLineEnd();

  std::string_view text_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
};

// Whitespace-separated tokens of one line.
std::vector<std::string_view> SplitTokens(std::string_view line);

// Parses a decimal floating-point number; also accepts a Fortran exponent letter D or d
// ("1.5D+02"). Does not check finiteness: "nan" and "inf" parse, for the caller to reject.
bool ParseDouble(std::string_view token, double* value);

// Parses a decimal integer (optional sign) that fits in 64 bits.
bool ParseInteger(std::string_view token, std::int64_t* value);

// The token in single quotes for an error message, non-printable bytes escaped and long
// tokens shortened: 'abc', '\x00\x7f...'.
std::string Quote(std::string_view token);

}  // namespace seaway::mesh::io_internal
