// How the file readers quote a YAML node in their messages.
#include "missions/yaml_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace simauv {

namespace {
constexpr std::size_t kMaxValueText = 72;  // longer values are shortened in messages
}

int YamlLine(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

bool IsQuoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

std::string ValueText(const YAML::Node& node) {
  if (!node.IsDefined()) return "";
  if (node.IsNull()) return "null";
  std::string text;
  if (node.IsScalar()) {
    text = IsQuoted(node) ? "\"" + node.Scalar() + "\"" : node.Scalar();
  } else {
    YAML::Emitter emitter;
    emitter.SetMapFormat(YAML::Flow);
    emitter.SetSeqFormat(YAML::Flow);
    emitter << node;
    text = emitter.c_str();
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  if (text.size() > kMaxValueText) text = text.substr(0, kMaxValueText - 3) + "...";
  return text;
}

std::string KindSuffix(const YAML::Node& node) {
  if (node.IsSequence()) return ", not a list";
  if (node.IsMap()) return ", not a mapping";
  if (node.IsNull()) return ", not an empty value";
  if (IsQuoted(node)) return ", not a quoted string";
  return "";
}

std::optional<double> PlainFiniteNumber(const YAML::Node& node) {
  if (!node.IsScalar() || IsQuoted(node)) return std::nullopt;
  std::string_view s = node.Scalar();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double x = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || end != s.data() + s.size() || error != std::errc() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

}  // namespace simauv
