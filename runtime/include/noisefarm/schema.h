// SPDX-License-Identifier: Apache-2.0
// Typed, documented keys: the one description of every job key and noise parameter that the
// validator, `--help`, `noisefarm schema` and docs/jobs.md all read.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "noisefarm/error.h"

namespace noisefarm {

// kFrames is a frame spec (see frame_set.h), written as a string or a single integer. Lists of
// integers are held as lists of numbers whose elements are whole. A matrix is a list of rows of
// numbers, every row as long as the first.
enum class ValueType {
  kInteger,
  kNumber,
  kString,
  kBoolean,
  kNumberList,
  kIntegerList,
  kFrames,
  kNumberMatrix
};

using Matrix = std::vector<std::vector<double>>;

// A validated value: integers as int64, numbers as double, lists of numbers as vectors.
using Value = std::variant<std::int64_t, double, std::string, bool, std::vector<double>, Matrix>;

struct KeySpec {
  std::string name;  // within its table, e.g. "width"
  ValueType type = ValueType::kNumber;
  Value default_value;
  std::string summary;
  std::optional<double> min;  // numbers, integers and each list element
  std::optional<double> max;  // likewise
  // Strings: the allowed values, when enumerated. Numbers: words also allowed in their place
  // (octaves = "auto").
  std::vector<std::string> choices;
  std::size_t max_length = 0;  // lists: at most this many elements, matrices this many
                               // rows and columns (0: any)
  bool required = false;
  // Whether the key changes the rendered pixels, and so belongs in the job's hash: the output
  // path, frame range and previews do not, so a resumed or re-chunked job keeps its identity.
  bool affects_image = true;

  // What `value` may be, e.g. "an integer in [1, 65536]" or one of "none | zip".
  std::string allowedText() const;
};

// Keys declared in a line each, as the node kinds and registries declare theirs; the
// KeySpec's other fields keep their defaults (a key that needs them is a KeySpec of its own).
namespace keys {
KeySpec number(std::string name, double default_value, double min, double max, std::string summary);
KeySpec integer(std::string name, std::int64_t default_value, std::int64_t min, std::int64_t max,
                std::string summary);
KeySpec flag(std::string name, bool default_value, std::string summary);
KeySpec choice(std::string name, std::string default_value, std::vector<std::string> choices,
               std::string summary);
KeySpec text(std::string name, std::string summary);  // required, a string
// Lists of at most `max_length` numbers (integers) each in [min, max]: per-axis vectors.
KeySpec numbers(std::string name, std::vector<double> default_value, double min, double max,
                std::size_t max_length, std::string summary);
KeySpec integers(std::string name, std::vector<double> default_value, double min, double max,
                 std::size_t max_length, std::string summary);
}  // namespace keys

// A TOML table of the job file and the keys it accepts.
struct TableSpec {
  std::string name;  // e.g. "output"
  std::string summary;
  std::vector<KeySpec> keys;
  const KeySpec* find(const std::string& key) const;
};

// Formats a value as a TOML literal ("960", "4.0", "\"zip\"", "[0.0, 0.5]").
std::string toTomlLiteral(const Value& value);

// Checks a value of the right type against the spec's range, choices and length. `path` is the
// full key ("output.width"), `where` is "file:line" or empty. Throws JobError.
void checkValue(const KeySpec& spec, const Value& value, const std::string& path,
                const std::string& where);

// Parses command-line text ("1920", "0.5", "zip", "true", "0.5,1,2", "[[1,2],[3,4]]" or
// "1,2;3,4") as a value of the spec's type and checks it. Throws JobError.
Value parseValueText(const KeySpec& spec, std::string_view text, const std::string& path,
                     const std::string& where);

// Where a table's keys are, for the errors of whatever checks their values: a key's path is
// `prefix` + its name ("pattern.noise." + "period"; "--param " + "period") and `where` says
// where it was written ("job.toml:12", "--set"; empty where unknown, as on a command line), so
// a check throws its error located at once.
struct KeyPlace {
  std::string prefix;
  std::function<std::string(const std::string& key)> where;

  std::string path(const std::string& key) const { return prefix + key; }
  // The JobError of `key`: where it was written, its path, `message`.
  JobError error(const std::string& key, const std::string& message) const;
};

}  // namespace noisefarm
