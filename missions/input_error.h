// The exception every file reader throws for bad input: where, which key, what, what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace simauv {

/// Bad input in a file: a YAML syntax error, a missing file, an unknown, missing or
/// duplicate key, a wrong type or an unphysical value.  what() reads
/// `FILE:LINE: key 'propeller.pitch_ratio' = 1.6: expected a number in [0.5, 1.4] (...)`.
/// `:LINE` is left out when the line is unknown (0), `key '...'` when the error is not about
/// one key, and ` = VALUE` becomes ` is missing` when the value is empty.  The CLI maps it to
/// exit code 2.
class InputError : public std::runtime_error {
 public:
  /// @param file      the file as it was opened
  /// @param line      1-based line of the offending text, 0 if unknown
  /// @param key       dotted key path (`propeller.pitch_ratio`, `planes[2].area_m2`), or empty
  /// @param value     the offending value as written in the file; empty for a missing key
  /// @param expected  what would have been accepted, e.g. `a number > 0`
  InputError(std::string file, int line, std::string key, std::string value, std::string expected)
      : std::runtime_error(Format(file, line, key, value, expected)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        value_(std::move(value)),
        expected_(std::move(expected)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }

 private:
  static std::string Format(const std::string& file, int line, const std::string& key,
      const std::string& value, const std::string& expected) {
    // Appends only: GCC 12 warns falsely (-Wrestrict) on `s += "x" + std::string`.
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) {
      s.append("key '").append(key).append("'");
      if (value.empty()) {
        s.append(" is missing: ");
      } else {
        s.append(" = ").append(value).append(": ");
      }
    } else if (!value.empty()) {
      s.append(value).append(": ");
    }
    return s.append("expected ").append(expected);
  }

  std::string file_;
  int line_;
  std::string key_;
  std::string value_;
  std::string expected_;
};

}  // namespace simauv
