// Reads YAML files of quantities ({value, source, note}) key by key, checking every key.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/interval.h"
#include "missions/input_error.h"

namespace simauv {

/// Where a quantity's value came from; the table in docs/vehicle_format.md, "Quantities".
enum class Source { kPaper, kPublic, kEmpirical, kCalibration, kAssumption, kDerived };

/// The file spelling of a source: `paper`, `public`, `empirical`, `calibration`,
/// `assumption`, `derived`.
std::string_view SourceName(Source source);

/// The source spelled `name` in a file, or nullopt if it is none of them.
std::optional<Source> ParseSource(std::string_view name);

/// Provenance of one quantity or table as read from its file.
struct Provenance {
  Source source = Source::kAssumption;
  std::string note;  ///< empty if the file gave none
  int line = 0;      ///< 1-based line of the quantity's key
};

/// Key path (`propeller.pitch_ratio`, `planes[0].area_m2`) -> provenance, for one file.
using ProvenanceMap = std::map<std::string, Provenance>;

/// Order a list of numbers must have.
enum class Order { kAny, kStrictlyMonotonic };

/// The name in `candidates` that `name` is an obvious misspelling of (a small edit distance,
/// ignoring case, or a prefix of it such as `mass` for `mass_kg`), or empty if none is.
std::string NearestName(std::string_view name, const std::vector<std::string>& candidates);

/// One YAML mapping, read key by key.  Each accessor consumes its key; Finish() then throws
/// for any key that no accessor asked for, naming the nearest asked-for key.  Key paths in
/// errors and provenance are dotted from the file's root (`tanks.fore.capacity_kg`,
/// `planes[1].area_m2`).  Duplicate keys are rejected when the reader is made.
///
/// A *quantity* is a mapping `{value: V, source: S, note: "..."}` with S one of Source;
/// the quantity accessors check that form, record its provenance and return V.  The plain
/// accessors (String, NumberList, Column, ...) read bare values.  Every accessor throws
/// InputError naming the file, line, key path, value as written and what was expected.
class MapReader {
 public:
  MapReader(MapReader&&) noexcept;
  MapReader& operator=(MapReader&&) noexcept;
  ~MapReader();

  // --- Quantities ---------------------------------------------------------------------
  /// A number quantity in the closed range [min, max]; `why` is appended to the expectation.
  double Number(std::string_view key, double min, double max, std::string_view why = {});
  /// A finite number quantity in `range`.
  double Number(
      std::string_view key, const Interval& range = Interval::Any(), std::string_view why = {});
  /// As Number, or nullopt if the key is absent.
  std::optional<double> OptionalNumber(
      std::string_view key, const Interval& range = Interval::Any(), std::string_view why = {});
  /// An integer-valued quantity in [min, max].
  int Integer(std::string_view key, int min, int max, std::string_view why = {});
  /// A quantity whose value is a list of 3 finite numbers.
  Eigen::Vector3d Vector3(std::string_view key);
  /// A quantity whose value is a list of 3 rows of 3 finite numbers; row i is matrix row i.
  Eigen::Matrix3d Matrix3(std::string_view key);
  /// A quantity whose value is one of `options` (text); returns its index in `options`.
  int Choice(std::string_view key, const std::vector<std::string>& options);

  // --- Plain values and structure -----------------------------------------------------
  /// A plain text value (not a quantity).
  std::string String(std::string_view key);
  /// As String, or nullopt if the key is absent.
  std::optional<std::string> OptionalString(std::string_view key);
  /// A plain finite number in `range` (not a quantity), for files such as missions whose
  /// keys carry their unit and need no provenance; `why` is appended to the expectation.
  double PlainNumber(
      std::string_view key, const Interval& range = Interval::Any(), std::string_view why = {});
  /// As PlainNumber, or nullopt if the key is absent.
  std::optional<double> OptionalPlainNumber(
      std::string_view key, const Interval& range = Interval::Any(), std::string_view why = {});
  /// A plain YAML boolean: true or false (yaml-cpp also reads yes/no, on/off).
  bool PlainBool(std::string_view key);
  /// As PlainBool, or nullopt if the key is absent.
  std::optional<bool> OptionalPlainBool(std::string_view key);
  /// A plain list of exactly `count` finite numbers in `range`.
  std::vector<double> NumberList(
      std::string_view key, std::size_t count, const Interval& range = Interval::Any());
  /// A nested mapping.
  MapReader Sub(std::string_view key);
  /// As Sub, or nullopt if the key is absent.
  std::optional<MapReader> OptionalSub(std::string_view key);
  /// A list of mappings, between min_count and max_count of them; element i is `key[i]`.
  std::vector<MapReader> List(std::string_view key, std::size_t min_count, std::size_t max_count);
  /// A table: a nested mapping with one `source` and optional `note` for all its columns,
  /// recorded as the provenance of `key`.  Read its columns with Column().
  MapReader Table(std::string_view key);
  /// A column of a Table(): a plain list of finite numbers in `range`, as long as the
  /// table's first column read (at least 2 entries when `order` asks for monotonic ones).
  std::vector<double> Column(std::string_view key, const Interval& range = Interval::Any(),
      std::string_view why = {}, Order order = Order::kAny);

  /// True if the mapping has the key (whether or not it was read).
  bool Has(std::string_view key) const;
  /// Every key of the mapping, in file order.
  std::vector<std::string> Keys() const;
  /// Throws InputError for `key` (its line and value if present, else this mapping's line
  /// and "is missing") with `expected`; for checks that involve several keys.
  [[noreturn]] void Fail(std::string_view key, const std::string& expected) const;
  /// Throws InputError if the mapping has `old_key`, a key that was renamed to `new_key`
  /// (`meaning` says what it holds, e.g. "the speed through the water"): old files are
  /// refused by name, not read with another meaning.
  void RefuseRenamed(std::string_view old_key, std::string_view new_key, std::string_view meaning) const;
  /// Throws InputError for the first key in file order that no accessor asked for.
  void Finish() const;

  /// Dotted path of this mapping from the root; empty at the root.
  const std::string& path() const;
  /// 1-based line of this mapping's key in its parent; 0 at the root.
  int line() const;
  /// The file this mapping was read from.
  const std::string& file() const;
  /// Provenance of every quantity and table read so far from the whole file.
  const ProvenanceMap& provenance() const;

 private:
  friend MapReader OpenYamlMap(const std::filesystem::path& file);
  struct Impl;
  explicit MapReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Reads and parses a YAML file whose top level is a mapping.  Throws InputError for a
/// missing or unreadable file (line 0), a YAML syntax error (with its line), a top level
/// that is not a mapping, or a duplicate top-level key.
MapReader OpenYamlMap(const std::filesystem::path& file);

}  // namespace simauv
