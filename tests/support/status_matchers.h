#pragma once
// gMock matchers for the absl::Status and absl::StatusOr<T> results of the code under test.

#include <gmock/gmock.h>

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace seaway::test_support {
namespace internal {

inline const absl::Status& StatusOf(const absl::Status& status) { return status; }
template <typename T>
const absl::Status& StatusOf(const absl::StatusOr<T>& result) {
  return result.status();
}

MATCHER_P(IsErrorWithMessageMatcher, message_matcher,
          std::string(negation ? "isn't" : "is") + " an error whose message " +
              ::testing::DescribeMatcher<std::string>(message_matcher)) {
  const absl::Status& status = StatusOf(arg);
  if (status.ok()) {
    *result_listener << "which is OK";
    return false;
  }
  *result_listener << "which is " << status;
  return ::testing::ExplainMatchResult(message_matcher, std::string(status.message()),
                                       result_listener);
}

}  // namespace internal

// Matches an absl::Status or absl::StatusOr<T> that is not OK and whose message matches all of
// `message_matchers` (string matchers: StartsWith, HasSubstr, ...), e.g.
//   ASSERT_THAT(ReadGdf(text, "a.gdf"), IsErrorWithMessage(StartsWith("a.gdf:3: "),
//                                                          HasSubstr("ISY must be 0 or 1")));
template <typename... MessageMatchers>
auto IsErrorWithMessage(const MessageMatchers&... message_matchers) {
  static_assert(sizeof...(MessageMatchers) > 0, "give at least one message matcher");
  return internal::IsErrorWithMessageMatcher(::testing::AllOf(message_matchers...));
}

}  // namespace seaway::test_support
