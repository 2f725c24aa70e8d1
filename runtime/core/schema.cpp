// SPDX-License-Identifier: Apache-2.0
// Formatting of key specifications and values for messages, help and docs.
#include "noisefarm/schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "noisefarm/error.h"
#include "noisefarm/frame_set.h"

namespace noisefarm {
namespace {

std::string formatNumber(double value) {
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15) {
    return fmt::format("{:.1f}", value);
  }
  return fmt::format("{}", value);
}

std::string formatBound(double value, ValueType type) {
  return type == ValueType::kInteger ? fmt::format("{}", static_cast<std::int64_t>(value))
                                     : fmt::format("{}", value);
}

std::string rangeText(const KeySpec& spec, ValueType element_type) {
  if (spec.min && spec.max) {
    return fmt::format(" in [{}, {}]", formatBound(*spec.min, element_type),
                       formatBound(*spec.max, element_type));
  }
  if (spec.min) return fmt::format(" >= {}", formatBound(*spec.min, element_type));
  if (spec.max) return fmt::format(" <= {}", formatBound(*spec.max, element_type));
  return "";
}

// "1, 2, 3" or "[1, 2, 3]" as numbers, each converted by `toDouble` (which rejects bad text).
template <class ToDouble>
std::vector<double> splitNumbers(std::string_view text, ToDouble&& toDouble) {
  while (text.starts_with(' ')) text.remove_prefix(1);
  while (text.ends_with(' ')) text.remove_suffix(1);
  if (text.starts_with('[') && text.ends_with(']')) text = text.substr(1, text.size() - 2);
  std::vector<double> list;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    std::string_view part = text.substr(0, comma);
    while (part.starts_with(' ')) part.remove_prefix(1);
    while (part.ends_with(' ')) part.remove_suffix(1);
    list.push_back(toDouble(part));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return list;
}

}  // namespace

std::string KeySpec::allowedText() const {
  switch (type) {
    case ValueType::kInteger:
      return "an integer" + rangeText(*this, ValueType::kInteger);
    case ValueType::kNumber: {
      std::string text = "a finite number" + rangeText(*this, ValueType::kNumber);
      for (const std::string& word : choices) text += " | " + word;
      return text;
    }
    case ValueType::kBoolean:
      return "true | false";
    case ValueType::kFrames:
      return "a frame spec: N, A-B (or A..B), A-BxS, A-B:S or a comma list of those";
    case ValueType::kNumberList:
      return fmt::format("a list of {} finite numbers{}",
                         max_length ? fmt::format("at most {}", max_length) : "any",
                         rangeText(*this, ValueType::kNumber));
    case ValueType::kIntegerList:
      return fmt::format("a list of {} integers{}",
                         max_length ? fmt::format("at most {}", max_length) : "any",
                         rangeText(*this, ValueType::kInteger));
    case ValueType::kNumberMatrix:
      return fmt::format("a matrix (a list of equally long rows) of {} finite numbers{}",
                         max_length ? fmt::format("at most {0}x{0}", max_length) : "any",
                         rangeText(*this, ValueType::kNumber));
    case ValueType::kString:
      if (choices.empty()) return "a string";
      std::string text;
      for (const std::string& choice : choices) text += (text.empty() ? "" : " | ") + choice;
      return text;
  }
  return "";
}

const KeySpec* TableSpec::find(const std::string& key) const {
  for (const KeySpec& spec : keys) {
    if (spec.name == key) return &spec;
  }
  return nullptr;
}

std::string toTomlLiteral(const Value& value) {
  struct Visitor {
    std::string operator()(std::int64_t v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const { return formatNumber(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const {
      // A TOML basic string: quotes and backslashes escaped, and control characters (which
      // TOML forbids raw, e.g. a backspace in a file name) as \uXXXX.
      std::string quoted = "\"";
      for (char c : v) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
          quoted += fmt::format("\\u{:04X}", byte);
          continue;
        }
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
      }
      return quoted + "\"";
    }
    std::string operator()(const std::vector<double>& v) const {
      std::string text = "[";
      // Whole elements print as integers, which lists of integers and of numbers both accept.
      for (std::size_t i = 0; i < v.size(); ++i) {
        const bool whole = v[i] == std::floor(v[i]) && std::fabs(v[i]) < 1e15;
        text += (i ? ", " : "") +
                (whole ? fmt::format("{}", static_cast<std::int64_t>(v[i])) : formatNumber(v[i]));
      }
      return text + "]";
    }
    std::string operator()(const Matrix& m) const {
      std::string text = "[";
      for (std::size_t i = 0; i < m.size(); ++i) text += (i ? ", " : "") + (*this)(m[i]);
      return text + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

void checkValue(const KeySpec& spec, const Value& value, const std::string& path,
                const std::string& where) {
  auto fail = [&](const std::string& got) {
    throw JobError(where, path, fmt::format("must be {}, got {}", spec.allowedText(), got));
  };
  auto checkNumber = [&](double number, const std::string& got) {
    if (!std::isfinite(number) || (spec.min && number < *spec.min) ||
        (spec.max && number > *spec.max)) {
      fail(got);
    }
  };
  if (const auto* integer = std::get_if<std::int64_t>(&value)) {
    checkNumber(static_cast<double>(*integer), fmt::format("{}", *integer));
  } else if (const auto* number = std::get_if<double>(&value)) {
    checkNumber(*number, fmt::format("{}", *number));
  } else if (const auto* list = std::get_if<std::vector<double>>(&value)) {
    if (spec.max_length != 0 && list->size() > spec.max_length) fail(toTomlLiteral(value));
    for (double element : *list) {
      checkNumber(element, toTomlLiteral(value));
      if (spec.type == ValueType::kIntegerList && element != std::floor(element)) {
        fail(toTomlLiteral(value));
      }
    }
  } else if (const auto* matrix = std::get_if<Matrix>(&value)) {
    // Empty only where that is the default: a matrix of "none".
    const auto* default_matrix = std::get_if<Matrix>(&spec.default_value);
    const bool empty_allowed = default_matrix != nullptr && default_matrix->empty();
    if ((matrix->empty() && !empty_allowed) ||
        (spec.max_length != 0 && matrix->size() > spec.max_length)) {
      fail(toTomlLiteral(value));
    }
    for (const std::vector<double>& row : *matrix) {
      if (row.size() != matrix->front().size() || row.empty() ||
          (spec.max_length != 0 && row.size() > spec.max_length)) {
        fail(toTomlLiteral(value));
      }
      for (double element : row) checkNumber(element, toTomlLiteral(value));
    }
  } else if (const auto* text = std::get_if<std::string>(&value)) {
    if (spec.type == ValueType::kFrames) {
      try {
        FrameSet::parse(*text);
      } catch (const std::invalid_argument& error) {
        throw JobError(where, path,
                       fmt::format("{}: must be {}", error.what(), spec.allowedText()));
      }
    } else if (!spec.choices.empty() &&
               std::find(spec.choices.begin(), spec.choices.end(), *text) == spec.choices.end()) {
      fail(toTomlLiteral(value));
    }
  }
}

Value parseValueText(const KeySpec& spec, std::string_view text, const std::string& path,
                     const std::string& where) {
  auto fail = [&] {
    throw JobError(where, path, fmt::format("must be {}, got '{}'", spec.allowedText(), text));
  };
  auto toDouble = [&](std::string_view part) {
    double number = 0;
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), number);
    if (part.empty() || error != std::errc() || end != part.data() + part.size()) fail();
    return number;
  };
  Value value;
  switch (spec.type) {
    case ValueType::kInteger: {
      std::int64_t integer = 0;
      auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), integer);
      if (text.empty() || error != std::errc() || end != text.data() + text.size()) fail();
      value = integer;
      break;
    }
    case ValueType::kNumber:
      if (std::find(spec.choices.begin(), spec.choices.end(), text) != spec.choices.end()) {
        value = std::string(text);
      } else {
        value = toDouble(text);
      }
      break;
    case ValueType::kBoolean:
      if (text != "true" && text != "false") fail();
      value = text == "true";
      break;
    case ValueType::kNumberList:
    case ValueType::kIntegerList:
      value = splitNumbers(text, toDouble);
      break;
    case ValueType::kNumberMatrix: {
      // "[[1, 2], [3, 4]]" as in TOML, or rows separated by semicolons: "1,2;3,4".
      std::string rows(text);
      if (rows.starts_with("[[") && rows.ends_with("]]")) {
        rows = rows.substr(2, rows.size() - 4);
        for (std::size_t at; (at = rows.find("],")) != std::string::npos;) {
          const std::size_t open = rows.find('[', at);
          if (open == std::string::npos) fail();
          rows.replace(at, open + 1 - at, ";");
        }
      }
      Matrix matrix;
      std::string_view rest = rows;
      while (true) {
        const std::size_t semicolon = rest.find(';');
        matrix.push_back(splitNumbers(rest.substr(0, semicolon), toDouble));
        if (semicolon == std::string_view::npos) break;
        rest.remove_prefix(semicolon + 1);
      }
      value = std::move(matrix);
      break;
    }
    case ValueType::kString:
    case ValueType::kFrames:
      value = std::string(text);
      break;
  }
  checkValue(spec, value, path, where);
  return value;
}

JobError KeyPlace::error(const std::string& key, const std::string& message) const {
  return JobError(where ? where(key) : "", path(key), message);
}

namespace keys {

KeySpec number(std::string name, double default_value, double min, double max,
               std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kNumber,
          .default_value = default_value,
          .summary = std::move(summary),
          .min = min,
          .max = max};
}

KeySpec integer(std::string name, std::int64_t default_value, std::int64_t min, std::int64_t max,
                std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kInteger,
          .default_value = default_value,
          .summary = std::move(summary),
          .min = static_cast<double>(min),
          .max = static_cast<double>(max)};
}

KeySpec flag(std::string name, bool default_value, std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kBoolean,
          .default_value = default_value,
          .summary = std::move(summary)};
}

KeySpec choice(std::string name, std::string default_value, std::vector<std::string> choices,
               std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kString,
          .default_value = std::move(default_value),
          .summary = std::move(summary),
          .choices = std::move(choices)};
}

KeySpec text(std::string name, std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kString,
          .default_value = std::string(),
          .summary = std::move(summary),
          .required = true};
}

KeySpec numbers(std::string name, std::vector<double> default_value, double min, double max,
                std::size_t max_length, std::string summary) {
  return {.name = std::move(name),
          .type = ValueType::kNumberList,
          .default_value = std::move(default_value),
          .summary = std::move(summary),
          .min = min,
          .max = max,
          .max_length = max_length};
}

KeySpec integers(std::string name, std::vector<double> default_value, double min, double max,
                 std::size_t max_length, std::string summary) {
  KeySpec key =
      numbers(std::move(name), std::move(default_value), min, max, max_length, std::move(summary));
  key.type = ValueType::kIntegerList;
  return key;
}

}  // namespace keys

}  // namespace noisefarm
