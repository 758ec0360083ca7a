#pragma once
// The database schema as an ordered list of migrations: migration i (0-based) takes the file
// from version i to version i + 1 (PRAGMA user_version). Never edit a released migration;
// append a new one.

#include <vector>

namespace seaway::storage {

const std::vector<const char*>& SchemaMigrations();

}  // namespace seaway::storage
