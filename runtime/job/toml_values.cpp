// SPDX-License-Identifier: Apache-2.0
// TOML values against typed keys: conversion, order, defaults, and where each was written.
#include "job/toml_values.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

// A value's text as written, where the parser kept it; empty where not.
std::string literalOf(const TomlValue& value) {
  const toml::source_location location = value.location();
  const std::string& line = location.line_str();
  if (location.column() == 0 || location.column() - 1 + location.region() > line.size()) return "";
  return line.substr(location.column() - 1, location.region());
}

std::string typeName(const TomlValue& value) {
  const std::string literal = literalOf(value);
  if (value.is_integer()) {
    return "the integer " + (literal.empty() ? fmt::format("{}", value.as_integer()) : literal);
  }
  if (value.is_floating()) {
    return "the number " + (literal.empty() ? fmt::format("{}", value.as_floating()) : literal);
  }
  if (value.is_string()) return fmt::format("the string \"{}\"", value.as_string().str);
  if (value.is_boolean()) return value.as_boolean() ? "true" : "false";
  if (value.is_array()) return "an array";
  if (value.is_table()) return "a table";
  return "a date or time";
}

// The parser saturates a number beyond what it can hold (99999999999999999999 reads as
// 2^63 - 1, 1e999 as the largest double): such a value is refused with its own text, not the
// saturated one. Told apart from one written at the limit by its text.
bool saturated(const TomlValue& value) {
  std::string digits;
  for (const char c : literalOf(value)) {
    if (c != '_') digits += c;
  }
  if (value.is_integer()) {
    const std::int64_t number = value.as_integer();
    if (number != std::numeric_limits<std::int64_t>::max() &&
        number != std::numeric_limits<std::int64_t>::min()) {
      return false;
    }
    const bool negative = digits.starts_with('-');
    if (negative || digits.starts_with('+')) digits.erase(0, 1);
    int base = 10;
    if (digits.size() > 2 && digits[0] == '0' &&
        std::isalpha(static_cast<unsigned char>(digits[1]))) {
      base = digits[1] == 'x' ? 16 : digits[1] == 'o' ? 8 : 2;
      digits.erase(0, 2);
    }
    if (negative) digits.insert(0, "-");
    std::int64_t parsed = 0;
    return std::from_chars(digits.data(), digits.data() + digits.size(), parsed, base).ec ==
           std::errc::result_out_of_range;
  }
  if (!value.is_floating() ||
      std::fabs(value.as_floating()) != std::numeric_limits<double>::max()) {
    return false;
  }
  errno = 0;
  std::strtod(digits.c_str(), nullptr);
  return errno == ERANGE;
}

double toNumber(const TomlValue& value) {
  return value.is_integer() ? static_cast<double>(value.as_integer()) : value.as_floating();
}

std::string keysText(const TableSpec& table) {
  std::string text;
  for (const KeySpec& key : table.keys) text += (text.empty() ? "" : " | ") + key.name;
  return text;
}

}  // namespace

std::string whereOf(const TomlValue& value) {
  const toml::source_location location = value.location();
  if (location.file_name() == kOverrideSource) return std::string(kOverrideSource);
  if (location.line() == 0) return "";
  return fmt::format("{}:{}", location.file_name(), location.line());
}

Value convert(const KeySpec& spec, const TomlValue& value, const std::string& path) {
  const std::string where = whereOf(value);
  auto wrongType = [&]() -> Value {
    throw JobError(where, path,
                   fmt::format("must be {}, got {}", spec.allowedText(), typeName(value)));
  };
  auto checkHeld = [&](const TomlValue& number) {
    if (saturated(number)) {
      throw JobError(
          where, path,
          fmt::format("must be {}, got {}, beyond what a {} holds", spec.allowedText(),
                      literalOf(number), number.is_integer() ? "64-bit integer" : "double"));
    }
  };
  Value result;
  switch (spec.type) {
    case ValueType::kInteger:
      if (!value.is_integer()) return wrongType();
      checkHeld(value);
      result = static_cast<std::int64_t>(value.as_integer());
      break;
    case ValueType::kNumber:
      if (value.is_string() && !spec.choices.empty()) {
        result = value.as_string().str;  // one of the words, or an error from checkValue
        break;
      }
      if (!value.is_integer() && !value.is_floating()) return wrongType();
      checkHeld(value);
      result = toNumber(value);
      break;
    case ValueType::kBoolean:
      if (!value.is_boolean()) return wrongType();
      result = value.as_boolean();
      break;
    case ValueType::kString:
      if (!value.is_string()) return wrongType();
      result = value.as_string().str;
      break;
    case ValueType::kFrames:
      if (value.is_integer()) {
        checkHeld(value);
        result = fmt::format("{}", value.as_integer());
      } else if (value.is_string()) {
        result = value.as_string().str;
      } else {
        return wrongType();
      }
      break;
    case ValueType::kNumberList:
    case ValueType::kIntegerList: {
      if (!value.is_array()) return wrongType();
      std::vector<double> list;
      for (const TomlValue& element : value.as_array()) {
        const bool integer_only = spec.type == ValueType::kIntegerList;
        if (!element.is_integer() && (integer_only || !element.is_floating())) return wrongType();
        checkHeld(element);
        list.push_back(toNumber(element));
      }
      result = std::move(list);
      break;
    }
    case ValueType::kNumberMatrix: {
      if (!value.is_array()) return wrongType();
      Matrix matrix;
      for (const TomlValue& row : value.as_array()) {
        std::vector<double>& numbers = matrix.emplace_back();
        if (!row.is_array()) {
          throw JobError(where, path,
                         fmt::format("must be {}; row {} is {}", spec.allowedText(), matrix.size(),
                                     typeName(row)));
        }
        for (const TomlValue& element : row.as_array()) {
          if (!element.is_integer() && !element.is_floating()) {
            throw JobError(where, path,
                           fmt::format("must be {}; row {}, column {} is {}", spec.allowedText(),
                                       matrix.size(), numbers.size() + 1, typeName(element)));
          }
          checkHeld(element);
          numbers.push_back(toNumber(element));
        }
      }
      result = std::move(matrix);
      break;
    }
  }
  checkValue(spec, result, path, where);
  return result;
}

// The keys of one table, in file order, so the first error reported is the first in the file.
std::vector<std::pair<std::string, const TomlValue*>> orderedEntries(const TomlValue& table) {
  std::vector<std::pair<std::string, const TomlValue*>> entries;
  for (const auto& [key, value] : table.as_table()) entries.emplace_back(key, &value);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return std::pair(a.second->location().line(), a.first) <
           std::pair(b.second->location().line(), b.first);
  });
  return entries;
}

std::string tablesText(const std::vector<TableSpec>& tables) {
  std::string text;
  for (const TableSpec& table : tables) text += (text.empty() ? "" : " | ") + table.name;
  return text;
}

// The validated values of one table: every key of its spec, defaults filled in.
Resolved resolveTable(const TableSpec& spec, const TomlValue* table, const std::string& where,
                      const std::vector<std::string>& child_tables) {
  Resolved resolved;
  if (table != nullptr) {
    for (const auto& [key, value] : orderedEntries(*table)) {
      const std::string path = spec.name + "." + key;
      if (std::find(child_tables.begin(), child_tables.end(), key) != child_tables.end()) {
        if (!value->is_table()) {
          throw JobError(whereOf(*value), path, fmt::format("must be a table: [{}]", path));
        }
        continue;
      }
      const KeySpec* key_spec = spec.find(key);
      if (key_spec == nullptr) {
        std::string tables;
        for (const std::string& child : child_tables)
          tables += fmt::format(" and [{}.{}]", spec.name, child);
        throw JobError(
            whereOf(*value), path,
            fmt::format("unknown key; [{}] takes {}{}", spec.name, keysText(spec), tables));
      }
      resolved[key] = convert(*key_spec, *value, path);
    }
  }
  for (const KeySpec& key : spec.keys) {
    if (resolved.contains(key.name)) continue;
    if (key.required) {
      // Blamed on what asks for it: the table's type, where it was written (a --set too).
      const bool typed = table != nullptr && table->contains("type");
      throw JobError(typed ? whereOf(table->at("type")) : where, spec.name + "." + key.name,
                     fmt::format("missing; must be {}", key.allowedText()));
    }
    resolved[key.name] = key.default_value;
  }
  return resolved;
}

}  // namespace noisefarm::detail
