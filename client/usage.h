#pragma once
// The client's help texts, including the grammar of built-in hull specs.

#include <string>

namespace seaway::client {

std::string MainUsage();

}  // namespace seaway::client
