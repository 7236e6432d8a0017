// Reading a JSON output file back by key, with errors that name the file and the dotted key.
#include "missions/json_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "missions/input_error.h"
#include "missions/input_file.h"

namespace simauv {

namespace {

// A value as it would appear in a message, shortened.
std::string Shown(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 72 ? s.substr(0, 69) + "..." : s;
}

}  // namespace

JsonFields::JsonFields(std::string file, std::shared_ptr<const nlohmann::json> root,
    const nlohmann::json* node, std::string path)
    : file_(std::move(file)), root_(std::move(root)), node_(node), path_(std::move(path)) {}

JsonFields JsonFields::Read(const std::filesystem::path& file) {
  std::ifstream in = OpenInputFile(file, "a JSON file written by simauv");
  std::stringstream text;
  text << in.rdbuf();
  auto root = std::make_shared<nlohmann::json>();
  try {
    *root = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(
        file.string(), 0, "", e.what(), "well-formed JSON (a complete file written by simauv)");
  }
  if (!root->is_object()) throw InputError(file.string(), 0, "", Shown(*root), "a JSON object");
  const nlohmann::json* node = root.get();
  return JsonFields(file.string(), std::move(root), node, "");
}

std::string JsonFields::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonFields::Wrong(
    const std::string& key, const nlohmann::json& value, const std::string& expected) const {
  throw InputError(file_, 0, KeyPath(key), Shown(value), expected);
}

bool JsonFields::Has(const std::string& key) const { return node_->contains(key); }

const nlohmann::json& JsonFields::Get(const std::string& key) const {
  auto it = node_->find(key);
  if (it == node_->end()) throw InputError(file_, 0, KeyPath(key), "", "the key, as simauv writes it");
  return *it;
}

JsonFields JsonFields::Object(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_object()) Wrong(key, v, "an object");
  return JsonFields(file_, root_, &v, KeyPath(key));
}

double JsonFields::Number(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (v.is_null()) return NAN;
  if (!v.is_number()) Wrong(key, v, "a number (or null)");
  return v.get<double>();
}

double JsonFields::NumberOr(const std::string& key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}

int JsonFields::Integer(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_number_integer()) Wrong(key, v, "an integer");
  return v.get<int>();
}

std::string JsonFields::Text(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_string()) Wrong(key, v, "a string");
  return v.get<std::string>();
}

std::string JsonFields::TextOr(const std::string& key, const std::string& fallback) const {
  return Has(key) ? Text(key) : fallback;
}

bool JsonFields::Flag(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_boolean()) Wrong(key, v, "true or false");
  return v.get<bool>();
}

std::vector<JsonFields> JsonFields::Objects(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_array()) Wrong(key, v, "an array of objects");
  std::vector<JsonFields> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!v[i].is_object()) throw InputError(file_, 0, item, Shown(v[i]), "an object");
    out.push_back(JsonFields(file_, root_, &v[i], item));
  }
  return out;
}

std::vector<std::string> JsonFields::Texts(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_array()) Wrong(key, v, "an array of strings");
  std::vector<std::string> out;
  for (const auto& x : v) {
    if (!x.is_string()) Wrong(key, v, "an array of strings");
    out.push_back(x.get<std::string>());
  }
  return out;
}

std::vector<double> JsonFields::Numbers(const std::string& key) const {
  const nlohmann::json& v = Get(key);
  if (!v.is_array()) Wrong(key, v, "an array of numbers");
  std::vector<double> out;
  for (const auto& x : v) {
    if (!x.is_number() && !x.is_null()) Wrong(key, v, "an array of numbers");
    out.push_back(x.is_null() ? NAN : x.get<double>());
  }
  return out;
}

std::string JsonFields::Dump(const std::string& key, int indent) const { return Get(key).dump(indent); }

}  // namespace simauv
