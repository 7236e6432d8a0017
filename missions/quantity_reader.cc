// Reads YAML files of quantities ({value, source, note}) key by key, checking every key.
#include "missions/quantity_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/yaml_text.h"

namespace simauv {
namespace {

constexpr std::string_view kSourceNames[] = {
    "paper", "public", "empirical", "calibration", "assumption", "derived"};

std::string SourceList() {
  std::string s;
  for (std::string_view n : kSourceNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

std::string Join(const std::vector<std::string>& names, std::string_view separator = ", ") {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : std::string(separator)) + n;
  return s;
}

std::string WithWhy(std::string expected, std::string_view why) {
  if (!why.empty()) expected += " (" + std::string(why) + ")";
  return expected;
}

std::string ToLower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

enum class NumberStatus { kOk, kNotANumber, kNonFinite };

// Parses a plain scalar as a double; YAML's .inf/.nan spellings count as non-finite.
NumberStatus ParseDouble(const std::string& text, double* out) {
  const std::string lower = ToLower(text);
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    return NumberStatus::kNonFinite;
  }
  std::string_view s = text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberStatus::kNotANumber;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), *out);
  if (end != s.data() + s.size()) return NumberStatus::kNotANumber;
  if (error == std::errc::result_out_of_range) return NumberStatus::kNonFinite;
  if (error != std::errc()) return NumberStatus::kNotANumber;
  return std::isfinite(*out) ? NumberStatus::kOk : NumberStatus::kNonFinite;
}

// State shared by every reader of one file.
struct Document {
  std::string file;
  ProvenanceMap provenance;
};

[[noreturn]] void Throw(const Document& doc, int line, const std::string& key, const std::string& value,
    const std::string& expected) {
  throw InputError(doc.file, line, key, value, expected);
}

// A finite number in range from a scalar node; `noun` is "a number" or "an integer".
double ParseNumber(const Document& doc, const YAML::Node& node, int fallback_line,
    const std::string& path, const Interval& range, std::string_view why,
    std::string_view noun = "a number") {
  const int line = YamlLine(node) > 0 ? YamlLine(node) : fallback_line;
  const std::string expected = WithWhy(range.Describe(noun), why);
  if (!node.IsScalar() || IsQuoted(node)) {
    Throw(doc, line, path, ValueText(node), expected + KindSuffix(node));
  }
  double x = 0;
  switch (ParseDouble(node.Scalar(), &x)) {
    case NumberStatus::kNotANumber:
      Throw(doc, line, path, ValueText(node), expected + ", not text");
    case NumberStatus::kNonFinite:
      Throw(doc, line, path, ValueText(node), WithWhy("a finite number", why));
    case NumberStatus::kOk:
      break;
  }
  if (!range.Contains(x)) Throw(doc, line, path, ValueText(node), expected);
  return x;
}

// A plain list of finite numbers in range; `count` 0 accepts any non-empty length.
std::vector<double> ParseList(const Document& doc, const YAML::Node& node, int fallback_line,
    const std::string& path, std::size_t count, const Interval& range, std::string_view why) {
  const int line = YamlLine(node) > 0 ? YamlLine(node) : fallback_line;
  const std::string expected =
      count > 0 ? fmt::format("a list of {} numbers", count) : "a list of numbers";
  if (!node.IsSequence()) {
    Throw(doc, line, path, ValueText(node),
        expected + (node.IsScalar() ? ", not a single value" : KindSuffix(node)));
  }
  if ((count > 0 && node.size() != count) || node.size() == 0) {
    Throw(doc, line, path, ValueText(node), fmt::format("{} (found {})", expected, node.size()));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(ParseNumber(doc, node[i], line, fmt::format("{}[{}]", path, i), range, why));
  }
  return values;
}

}  // namespace

std::string_view SourceName(Source source) { return kSourceNames[static_cast<int>(source)]; }

std::optional<Source> ParseSource(std::string_view name) {
  for (int i = 0; i < static_cast<int>(std::size(kSourceNames)); ++i) {
    if (kSourceNames[i] == name) return static_cast<Source>(i);
  }
  return std::nullopt;
}

std::string NearestName(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string lower = ToLower(name);
  const std::size_t max_distance = lower.size() <= 3 ? 1 : (lower.size() <= 8 ? 2 : 3);
  std::string best;
  std::size_t best_score = std::numeric_limits<std::size_t>::max();
  for (const std::string& candidate : candidates) {
    const std::string c = ToLower(candidate);
    std::size_t score = EditDistance(lower, c);
    if (score > max_distance) {
      // A forgotten or extra unit suffix: `mass` for `mass_kg`.
      const bool prefix =
          std::min(c.size(), lower.size()) >= 3 && (c.starts_with(lower) || lower.starts_with(c));
      if (!prefix) continue;
    }
    if (score < best_score) {
      best_score = score;
      best = candidate;
    }
  }
  return best;
}

// --- MapReader ---------------------------------------------------------------------------

struct MapReader::Impl {
  struct Entry {
    std::string key;
    YAML::Node value;
    int line = 0;  // line of the key
    bool consumed = false;
  };

  std::shared_ptr<Document> doc;
  std::string path;
  int line = 0;  // line of this mapping's key in its parent; 0 at the root
  std::vector<Entry> entries;
  std::vector<std::string> asked;  // keys asked for, present or not, for NearestName
  bool is_table = false;
  std::string first_column;
  std::size_t column_length = 0;

  // Checks the node is a mapping of scalar keys, each given once.
  Impl(std::shared_ptr<Document> document, std::string map_path, int map_line, const YAML::Node& node)
      : doc(std::move(document)), path(std::move(map_path)), line(map_line) {
    if (!node.IsMap()) {
      if (path.empty()) {
        Throw(*doc, YamlLine(node), "", "",
            "a mapping of keys at the top level" +
                std::string(node.IsNull() ? " (the file is empty)" : KindSuffix(node)));
      }
      Throw(*doc, line, path, ValueText(node),
          "a mapping of keys" +
              std::string(node.IsScalar() ? ", not a single value" : KindSuffix(node)));
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: the iterator's pair is a temporary.
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar()) {
        Throw(*doc, YamlLine(key), path, ValueText(key), "a plain key name");
      }
      const Entry* first = FindEntry(key.Scalar());
      if (first != nullptr) {
        Throw(*doc, YamlLine(key), Path(key.Scalar()), ValueText(value),
            fmt::format("each key once (first given on line {})", first->line));
      }
      entries.push_back({key.Scalar(), value, YamlLine(key)});
    }
  }

  std::string Path(std::string_view key) const {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }

  const Entry* FindEntry(std::string_view key) const {
    for (const Entry& e : entries) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  // Marks the key asked for and consumed; nullptr if absent.
  Entry* Take(std::string_view key) {
    if (std::find(asked.begin(), asked.end(), key) == asked.end()) asked.emplace_back(key);
    for (Entry& e : entries) {
      if (e.key == key) {
        e.consumed = true;
        return &e;
      }
    }
    return nullptr;
  }

  // As Take, but a missing key is an error expecting `what`, pointing at a key not yet
  // read that looks like a misspelling of it.
  Entry& Require(std::string_view key, const std::string& what) {
    Entry* e = Take(key);
    if (e != nullptr) return *e;
    for (const Entry& other : entries) {
      if (!other.consumed && !NearestName(other.key, {std::string(key)}).empty()) {
        Throw(*doc, line, Path(key), "",
            fmt::format("{} (is '{}' on line {} a misspelling?)", what, other.key, other.line));
      }
    }
    Throw(*doc, line, Path(key), "", what);
  }

  // Checks the {value, source, note} form, records the provenance and returns the value.
  YAML::Node Quantity(std::string_view key, const std::string& value_kind) {
    const std::string what = "a quantity {value: " + value_kind + ", source: ...}";
    Entry& e = Require(key, what);
    const std::string key_path = Path(key);
    if (!e.value.IsMap()) {
      Throw(*doc, e.line, key_path, ValueText(e.value),
          what + (e.value.IsScalar() ? ", not a bare value" : KindSuffix(e.value)));
    }
    Impl q(doc, key_path, e.line, e.value);
    Entry* value = q.Take("value");
    Entry* source = q.Take("source");
    Entry* note = q.Take("note");
    q.Finish();
    if (value == nullptr) {
      Throw(*doc, e.line, key_path, ValueText(e.value), "a quantity with a 'value'");
    }
    if (source == nullptr) {
      Throw(*doc, e.line, key_path, ValueText(e.value),
          "a quantity with a 'source': one of " + SourceList());
    }
    Provenance provenance;
    provenance.line = e.line;
    provenance.source = q.ReadSource(*source);
    if (note != nullptr) provenance.note = q.ReadText(*note, "note");
    doc->provenance[key_path] = provenance;
    return value->value;
  }

  Source ReadSource(const Entry& source) const {
    const std::optional<Source> parsed =
        source.value.IsScalar() ? ParseSource(source.value.Scalar()) : std::nullopt;
    if (!parsed) {
      Throw(*doc, source.line, Path("source"), ValueText(source.value), "one of " + SourceList());
    }
    return *parsed;
  }

  std::string ReadText(const Entry& e, std::string_view key) const {
    if (!e.value.IsScalar()) {
      Throw(*doc, e.line, Path(key), ValueText(e.value), "text" + KindSuffix(e.value));
    }
    if (!IsValidUtf8(e.value.Scalar())) {
      std::string shown = e.value.Scalar();
      for (char& ch : shown)
        if (static_cast<unsigned char>(ch) >= 0x80) ch = '?';
      Throw(*doc, e.line, Path(key), shown, "UTF-8 text (a byte that is not UTF-8 is shown as ?)");
    }
    return e.value.Scalar();
  }

  void Finish() const {
    for (const Entry& e : entries) {
      if (e.consumed) continue;
      // Keys the file gives are no suggestion: it has them already.
      std::vector<std::string> absent;
      for (const std::string& a : asked) {
        if (FindEntry(a) == nullptr) absent.push_back(a);
      }
      const std::string nearest = NearestName(e.key, absent);
      std::string expected;
      if (!nearest.empty()) {
        expected = "a known key (did you mean '" + nearest + "'?)";
      } else if (asked.empty()) {
        expected = "no keys here";
      } else {
        expected = "one of the known keys: " + Join(asked);
      }
      Throw(*doc, e.line, Path(e.key), ValueText(e.value), expected);
    }
  }
};

MapReader::MapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MapReader::MapReader(MapReader&&) noexcept = default;
MapReader& MapReader::operator=(MapReader&&) noexcept = default;
MapReader::~MapReader() = default;

double MapReader::Number(std::string_view key, double min, double max, std::string_view why) {
  return Number(key, Interval::Closed(min, max), why);
}

double MapReader::Number(std::string_view key, const Interval& range, std::string_view why) {
  const YAML::Node value = impl_->Quantity(key, "<number>");
  return ParseNumber(*impl_->doc, value, impl_->FindEntry(key)->line, impl_->Path(key), range, why);
}

std::optional<double> MapReader::OptionalNumber(
    std::string_view key, const Interval& range, std::string_view why) {
  if (!Has(key)) {
    impl_->Take(key);
    return std::nullopt;
  }
  return Number(key, range, why);
}

int MapReader::Integer(std::string_view key, int min, int max, std::string_view why) {
  const YAML::Node value = impl_->Quantity(key, "<integer>");
  const Interval range = Interval::Closed(min, max);
  const double x = ParseNumber(
      *impl_->doc, value, impl_->FindEntry(key)->line, impl_->Path(key), range, why, "an integer");
  if (x != std::round(x)) {
    Throw(*impl_->doc, YamlLine(value), impl_->Path(key), ValueText(value),
        WithWhy(range.Describe("an integer"), why));
  }
  return static_cast<int>(x);
}

Eigen::Vector3d MapReader::Vector3(std::string_view key) {
  const YAML::Node value = impl_->Quantity(key, "[x, y, z]");
  const std::vector<double> v = ParseList(
      *impl_->doc, value, impl_->FindEntry(key)->line, impl_->Path(key), 3, Interval::Any(), {});
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Matrix3d MapReader::Matrix3(std::string_view key) {
  const YAML::Node value = impl_->Quantity(key, "[[..], [..], [..]]");
  const int line = impl_->FindEntry(key)->line;
  const std::string path = impl_->Path(key);
  const std::string expected = "a list of 3 rows of 3 numbers";
  if (!value.IsSequence() || value.size() != 3) {
    Throw(*impl_->doc, YamlLine(value) > 0 ? YamlLine(value) : line, path, ValueText(value),
        expected +
            (value.IsSequence() ? fmt::format(" (found {} rows)", value.size()) : KindSuffix(value)));
  }
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> row =
        ParseList(*impl_->doc, value[i], line, fmt::format("{}[{}]", path, i), 3, Interval::Any(), {});
    for (int j = 0; j < 3; ++j) m(i, j) = row[j];
  }
  return m;
}

int MapReader::Choice(std::string_view key, const std::vector<std::string>& options) {
  const YAML::Node value = impl_->Quantity(key, Join(options, "|"));
  const int line = YamlLine(value) > 0 ? YamlLine(value) : impl_->FindEntry(key)->line;
  const std::string expected = "one of " + Join(options);
  if (!value.IsScalar()) {
    Throw(*impl_->doc, line, impl_->Path(key), ValueText(value), expected + KindSuffix(value));
  }
  const auto it = std::find(options.begin(), options.end(), value.Scalar());
  if (it == options.end()) Throw(*impl_->doc, line, impl_->Path(key), ValueText(value), expected);
  return static_cast<int>(it - options.begin());
}

std::string MapReader::String(std::string_view key) {
  return impl_->ReadText(impl_->Require(key, "text"), key);
}

std::optional<std::string> MapReader::OptionalString(std::string_view key) {
  if (!Has(key)) {
    impl_->Take(key);
    return std::nullopt;
  }
  return String(key);
}

double MapReader::PlainNumber(std::string_view key, const Interval& range, std::string_view why) {
  const Impl::Entry& e = impl_->Require(key, WithWhy(range.Describe(), why));
  return ParseNumber(*impl_->doc, e.value, e.line, impl_->Path(key), range, why);
}

std::optional<double> MapReader::OptionalPlainNumber(
    std::string_view key, const Interval& range, std::string_view why) {
  if (!Has(key)) {
    impl_->Take(key);
    return std::nullopt;
  }
  return PlainNumber(key, range, why);
}

bool MapReader::PlainBool(std::string_view key) {
  const Impl::Entry& e = impl_->Require(key, "true or false");
  const int line = YamlLine(e.value) > 0 ? YamlLine(e.value) : e.line;
  bool b = false;
  if (!e.value.IsScalar() || IsQuoted(e.value) || !YAML::convert<bool>::decode(e.value, b)) {
    Throw(
        *impl_->doc, line, impl_->Path(key), ValueText(e.value), "true or false" + KindSuffix(e.value));
  }
  return b;
}

std::optional<bool> MapReader::OptionalPlainBool(std::string_view key) {
  if (!Has(key)) {
    impl_->Take(key);
    return std::nullopt;
  }
  return PlainBool(key);
}

std::vector<double> MapReader::NumberList(
    std::string_view key, std::size_t count, const Interval& range) {
  const Impl::Entry& e = impl_->Require(key, fmt::format("a list of {} numbers", count));
  return ParseList(*impl_->doc, e.value, e.line, impl_->Path(key), count, range, {});
}

MapReader MapReader::Sub(std::string_view key) {
  const Impl::Entry& e = impl_->Require(key, "a mapping of keys");
  return MapReader(std::make_unique<Impl>(impl_->doc, impl_->Path(key), e.line, e.value));
}

std::optional<MapReader> MapReader::OptionalSub(std::string_view key) {
  if (!Has(key)) {
    impl_->Take(key);
    return std::nullopt;
  }
  return Sub(key);
}

std::vector<MapReader> MapReader::List(
    std::string_view key, std::size_t min_count, std::size_t max_count) {
  const Impl::Entry& e = impl_->Require(key, "a list of mappings");
  const std::string path = impl_->Path(key);
  const std::string count = min_count == max_count ? fmt::format("{}", min_count)
                                                   : fmt::format("{} to {}", min_count, max_count);
  const std::string expected = "a list of " + count + " mappings";
  if (!e.value.IsSequence()) {
    Throw(*impl_->doc, e.line, path, ValueText(e.value),
        expected + (e.value.IsScalar() ? ", not a single value" : KindSuffix(e.value)));
  }
  if (e.value.size() < min_count || e.value.size() > max_count) {
    Throw(*impl_->doc, e.line, path, ValueText(e.value),
        fmt::format("{} (found {})", expected, e.value.size()));
  }
  std::vector<MapReader> items;
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    const YAML::Node item = e.value[i];
    const int line = YamlLine(item) > 0 ? YamlLine(item) : e.line;
    items.push_back(
        MapReader(std::make_unique<Impl>(impl_->doc, fmt::format("{}[{}]", path, i), line, item)));
  }
  return items;
}

MapReader MapReader::Table(std::string_view key) {
  MapReader table = Sub(key);
  Impl& t = *table.impl_;
  const Impl::Entry& source = t.Require("source", "a 'source' for the table: one of " + SourceList());
  Provenance provenance;
  provenance.line = t.line;
  provenance.source = t.ReadSource(source);
  if (Impl::Entry* note = t.Take("note")) provenance.note = t.ReadText(*note, "note");
  t.doc->provenance[t.path] = provenance;
  t.is_table = true;
  return table;
}

std::vector<double> MapReader::Column(
    std::string_view key, const Interval& range, std::string_view why, Order order) {
  Impl& t = *impl_;
  const Impl::Entry& e = t.Require(key, "a list of numbers");
  const std::string path = t.Path(key);
  std::vector<double> column = ParseList(*t.doc, e.value, e.line, path, 0, range, why);
  if (t.is_table && !t.first_column.empty() && column.size() != t.column_length) {
    Throw(*t.doc, e.line, path, ValueText(e.value),
        fmt::format("a list of {} numbers, as many as '{}' (found {})", t.column_length,
            t.Path(t.first_column), column.size()));
  }
  if (t.first_column.empty()) {
    t.first_column = std::string(key);
    t.column_length = column.size();
  }
  if (order == Order::kStrictlyMonotonic) {
    if (column.size() < 2) {
      Throw(*t.doc, e.line, path, ValueText(e.value),
          fmt::format("at least 2 strictly monotonic numbers (found {})", column.size()));
    }
    const bool increasing = column[1] > column[0];
    for (std::size_t i = 1; i < column.size(); ++i) {
      const bool ok = increasing ? column[i] > column[i - 1] : column[i] < column[i - 1];
      if (!ok) {
        const YAML::Node element = e.value[i];
        Throw(*t.doc, YamlLine(element) > 0 ? YamlLine(element) : e.line, path, ValueText(e.value),
            fmt::format("strictly {} numbers ({}[{}] = {} follows {}[{}] = {})",
                increasing ? "increasing" : "decreasing", key, i, column[i], key, i - 1, column[i - 1]));
      }
    }
  }
  return column;
}

bool MapReader::Has(std::string_view key) const { return impl_->FindEntry(key) != nullptr; }

std::vector<std::string> MapReader::Keys() const {
  std::vector<std::string> keys;
  for (const Impl::Entry& e : impl_->entries) keys.push_back(e.key);
  return keys;
}

void MapReader::Fail(std::string_view key, const std::string& expected) const {
  const Impl::Entry* e = impl_->FindEntry(key);
  if (e == nullptr) {
    // A missing key next to one no accessor asked for that looks like it: say so.
    for (const Impl::Entry& other : impl_->entries)
      if (!other.consumed && !NearestName(other.key, {std::string(key)}).empty())
        Throw(*impl_->doc, impl_->line, impl_->Path(key), "",
            fmt::format("{} (is '{}' on line {} a misspelling?)", expected, other.key, other.line));
    Throw(*impl_->doc, impl_->line, impl_->Path(key), "", expected);
  }
  // Of a quantity, the value is what the check is about.
  const YAML::Node value = e->value.IsMap() && e->value["value"] ? e->value["value"] : e->value;
  Throw(*impl_->doc, e->line, impl_->Path(key), ValueText(value), expected);
}

void MapReader::RefuseRenamed(
    std::string_view old_key, std::string_view new_key, std::string_view meaning) const {
  if (!Has(old_key)) return;
  Fail(old_key, fmt::format("'{}' instead: key '{}' was renamed to '{}' ({})", new_key, old_key, new_key,
                    meaning));
}

void MapReader::Finish() const { impl_->Finish(); }

const std::string& MapReader::path() const { return impl_->path; }
int MapReader::line() const { return impl_->line; }
const std::string& MapReader::file() const { return impl_->doc->file; }
const ProvenanceMap& MapReader::provenance() const { return impl_->doc->provenance; }

MapReader OpenYamlMap(const std::filesystem::path& file) {
  auto doc = std::make_shared<Document>();
  doc->file = file.string();
  if (std::filesystem::is_directory(file)) {
    Throw(*doc, 0, "", "", "a YAML file, not a folder");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const std::string reason = std::strerror(errno);
    Throw(*doc, 0, "", "",
        "a readable file" +
            (std::filesystem::exists(file) ? " (" + reason + ")" : std::string(" (it does not exist)")));
  }
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    Throw(*doc, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "",
        fmt::format("valid YAML (yaml-cpp: {}, column {})", e.msg, e.mark.column + 1));
  }
  return MapReader(std::make_unique<MapReader::Impl>(doc, "", 0, root));
}

}  // namespace simauv
