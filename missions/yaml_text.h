// How the file readers quote a YAML node in their messages: its line, its text, its kind.
// Internal to simauv_missions (yaml-cpp stays out of the public headers).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace simauv {

/// 1-based line of a node, 0 when yaml-cpp has no mark for it.
int YamlLine(const YAML::Node& node);

/// A quoted scalar (yaml-cpp's non-specific tag "!"; a plain one has "?").
bool IsQuoted(const YAML::Node& node);

/// The value as written, on one line, shortened to 72 characters, for messages.
std::string ValueText(const YAML::Node& node);

/// The kind of a value that is not a plain scalar, for "a number, not a list".
std::string KindSuffix(const YAML::Node& node);

/// A finite number from a plain (unquoted) scalar, or nullopt.
std::optional<double> PlainFiniteNumber(const YAML::Node& node);

}  // namespace simauv
