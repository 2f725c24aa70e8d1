// SPDX-License-Identifier: Apache-2.0
// TOML values read against typed keys (KeySpec), each error naming where the value was written
// (file:line, or --set).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#include <toml.hpp>
#pragma GCC diagnostic pop

#include "noisefarm/schema.h"

namespace noisefarm::detail {

using TomlValue = toml::value;

// The source name of values given by `--set`.
inline constexpr std::string_view kOverrideSource = "--set";

// "file:line" of `value`, "--set" for an override's, empty where unknown.
std::string whereOf(const TomlValue& value);

// Converts a TOML value to the spec's type and checks it; throws JobError naming `path`.
Value convert(const KeySpec& spec, const TomlValue& value, const std::string& path);

// A table's entries in the order they were written.
std::vector<std::pair<std::string, const TomlValue*>> orderedEntries(const TomlValue& table);

// "[output], [pattern] and [preview]", for errors.
std::string tablesText(const std::vector<TableSpec>& tables);

// A table's values by key, every key of its spec present (defaults filled in).
using Resolved = std::map<std::string, Value>;

// The values of `table` (null: absent) by `spec`, `child_tables` being keys that hold tables of
// their own; throws JobError naming the key, at `where` for a missing one.
Resolved resolveTable(const TableSpec& spec, const TomlValue* table, const std::string& where,
                      const std::vector<std::string>& child_tables = {});

}  // namespace noisefarm::detail
