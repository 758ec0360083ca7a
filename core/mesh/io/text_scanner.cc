#include "core/mesh/io/text_scanner.h"

#include <string>

#include "absl/strings/escaping.h"
#include "absl/strings/numbers.h"

namespace seaway::mesh::io_internal {
namespace {

bool IsSeparator(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }

// Longest token echoed in an error message, in bytes of the original token.
constexpr std::size_t kMaxQuotedBytes = 40;

}  // namespace

bool TextScanner::ConsumeLineEnd() {
  if (pos_ >= text_.size() || !IsLineEnd(text_[pos_])) return false;
  if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
  ++pos_;
  ++line_;
  return true;
}

bool TextScanner::NextLine(std::string_view* line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !IsLineEnd(text_[pos_])) ++pos_;
  *line = text_.substr(start, pos_ - start);
  ConsumeLineEnd();
  return true;
}

bool TextScanner::NextToken(Token* token) {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (IsSeparator(c)) {
      ++pos_;
    } else if (IsLineEnd(c)) {
      ConsumeLineEnd();
    } else {
      break;
    }
  }
  if (pos_ >= text_.size()) return false;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !IsSeparator(text_[pos_]) && !IsLineEnd(text_[pos_])) ++pos_;
  token->text = text_.substr(start, pos_ - start);
  token->line = line_;
  return true;
}

void TextScanner::SkipRestOfLine() {
  while (pos_ < text_.size() && !IsLineEnd(text_[pos_])) ++pos_;
  ConsumeLineEnd();
}

std::int64_t TextScanner::LastLine() const {
  std::int64_t line = 1;
  for (std::size_t i = 0; i < text_.size(); ++i) {
    const char c = text_[i];
    if (!IsLineEnd(c)) continue;
    if (c == '\r' && i + 1 < text_.size() && text_[i + 1] == '\n') ++i;
    if (i + 1 < text_.size()) ++line;  // a line end followed by more bytes opens a new line
  }
  return line;
}

std::vector<std::string_view> SplitTokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (IsSeparator(line[i]) || IsLineEnd(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsSeparator(line[i]) && !IsLineEnd(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool ParseDouble(std::string_view token, double* value) {
  if (token.empty()) return false;
  if (token.find_first_of("dD") == std::string_view::npos) {
    return absl::SimpleAtod(AsAbsl(token), value);
  }
  std::string copy(token);
  for (char& c : copy) {
    if (c == 'd' || c == 'D') c = 'e';
  }
  return absl::SimpleAtod(copy, value);
}

bool ParseInteger(std::string_view token, std::int64_t* value) {
  if (token.empty()) return false;
  return absl::SimpleAtoi(AsAbsl(token), value);
}

std::string Quote(std::string_view token) {
  const bool shortened = token.size() > kMaxQuotedBytes;
  std::string out = "'";
  out += absl::CHexEscape(AsAbsl(token.substr(0, kMaxQuotedBytes)));
  if (shortened) out += "...";
  out += "'";
  return out;
}

}  // namespace seaway::mesh::io_internal
