#pragma once
// A small streaming JSON writer for the client's --json output (RFC 8259 text, UTF-8 passed
// through, control characters escaped, doubles with 17 significant digits, non-finite -> null).

#include <string>
#include <string_view>
#include <vector>

namespace seaway::client {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);
  JsonWriter& Integer(long long value);
  JsonWriter& Bool(bool value);
  const std::string& text() const { return text_; }

 private:
  void BeforeValue();
  std::string text_;
  std::vector<bool> first_in_scope_;  // per open scope: no element written yet
  bool after_key_ = false;
};

}  // namespace seaway::client
