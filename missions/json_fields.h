// Reading a JSON output file back by key, with errors that name the file and the dotted key.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace simauv {

/// One JSON object of a file, read key by key.  Every accessor that finds a key missing or
/// of the wrong type throws InputError(file, 0, "a.b.key", value, expected).
class JsonFields {
 public:
  /// Parses `file`.  @throws InputError for a missing file, a parse error or a non-object
  static JsonFields Read(const std::filesystem::path& file);

  bool Has(const std::string& key) const;
  /// A nested object.
  JsonFields Object(const std::string& key) const;
  /// A number; null (what JsonNumber writes for NaN) reads as NaN.
  double Number(const std::string& key) const;
  double NumberOr(const std::string& key, double fallback) const;
  int Integer(const std::string& key) const;
  std::string Text(const std::string& key) const;
  std::string TextOr(const std::string& key, const std::string& fallback) const;
  bool Flag(const std::string& key) const;
  /// An array of objects.
  std::vector<JsonFields> Objects(const std::string& key) const;
  std::vector<std::string> Texts(const std::string& key) const;
  std::vector<double> Numbers(const std::string& key) const;
  /// The value as JSON text (for what is shown, not read: the configuration as run).
  std::string Dump(const std::string& key, int indent = 2) const;

  const std::string& file() const { return file_; }
  /// `key`'s dotted path from the file's top ("cases[3].optimal.stw_mps").
  std::string KeyPath(const std::string& key) const;

 private:
  JsonFields(std::string file, std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node,
      std::string path);
  const nlohmann::json& Get(const std::string& key) const;
  [[noreturn]] void Wrong(
      const std::string& key, const nlohmann::json& value, const std::string& expected) const;

  std::string file_;
  std::shared_ptr<const nlohmann::json> root_;
  const nlohmann::json* node_;
  std::string path_;
};

}  // namespace simauv
