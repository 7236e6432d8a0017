// MapReader: every accessor's error names the file, the line, the key path, the value as
// written and what was expected; NearestName's misspelling rules; duplicate keys.
#include "missions/quantity_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace simauv {
namespace {

namespace fs = std::filesystem;

// Writes `text` to a fresh file in the temporary folder and returns its path.
fs::path WriteYaml(const std::string& text) {
  static std::mt19937_64 random{std::random_device{}()};
  const fs::path dir =
      fs::temp_directory_path() / ("simauv_quantity_reader_" + std::to_string(random()));
  fs::create_directories(dir);
  const fs::path file = dir / "input.yaml";
  std::ofstream(file) << text;
  return file;
}

// Runs `read` on the file's top-level mapping and returns the InputError it must throw.
InputError ErrorOf(const fs::path& file, const std::function<void(MapReader&)>& read) {
  try {
    MapReader r = OpenYamlMap(file);
    read(r);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << file;
  return InputError("", 0, "", "", "");
}

// The five parts of the message, and what() quoting each of them.
void ExpectError(const InputError& e, const fs::path& file, int line, const std::string& key,
    const std::string& value, const std::string& expected_piece) {
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), line);
  EXPECT_EQ(e.key(), key);
  EXPECT_NE(e.value().find(value), std::string::npos)
      << "value '" << e.value() << "' lacks '" << value << "'";
  EXPECT_NE(e.expected().find(expected_piece), std::string::npos) << e.expected();
  const std::string what = e.what();
  EXPECT_NE(
      what.find(file.string() + ":" + std::to_string(line) + ": key '" + key + "'"), std::string::npos)
      << what;
  EXPECT_NE(what.find("expected " + e.expected()), std::string::npos) << what;
}

// One case per accessor: the file, what is read from it, and the error it must give.
struct ErrorCase {
  const char* claim;
  const char* yaml;
  std::function<void(MapReader&)> read;
  int line;
  const char* key;
  const char* value;
  const char* expected_piece;
};

TEST(MapReader, EveryAccessorsErrorNamesFileLineKeyValueAndExpectation) {
  const std::vector<ErrorCase> cases = {
      {"a number quantity out of range names the range",
          "name: x\nefficiency: {value: 1.5, source: paper}\n",
          [](MapReader& r) { r.Number("efficiency", 0.0, 1.0); }, 2, "efficiency", "1.5",
          "a number in [0, 1]"},
      {"a number given as text says so", "mass_kg: {value: heavy, source: paper}\n",
          [](MapReader& r) { r.Number("mass_kg", Interval::Positive()); }, 1, "mass_kg", "heavy",
          "not text"},
      {"a bare value where a quantity is expected", "mass_kg: 12\n",
          [](MapReader& r) { r.Number("mass_kg"); }, 1, "mass_kg", "12", "not a bare value"},
      {"an unknown source lists the sources", "mass_kg:\n  value: 12\n  source: folklore\n",
          [](MapReader& r) { r.Number("mass_kg"); }, 3, "mass_kg.source", "folklore", "paper"},
      {"an integer that is not whole", "blades: {value: 4.5, source: paper}\n",
          [](MapReader& r) { r.Integer("blades", 2, 7); }, 1, "blades", "4.5", "an integer in [2, 7]"},
      {"a Vector3 of two numbers", "a: 1\nposition_m: {value: [1, 2], source: paper}\n",
          [](MapReader& r) { r.Vector3("position_m"); }, 2, "position_m", "[1, 2]", "3"},
      {"a Matrix3 of two rows", "inertia: {value: [[1, 0, 0], [0, 1, 0]], source: paper}\n",
          [](MapReader& r) { r.Matrix3("inertia"); }, 1, "inertia", "[", "found 2 rows"},
      {"a choice outside its options lists them", "rotation: {value: sideways, source: paper}\n",
          [](MapReader& r) {
            r.Choice("rotation", {"right", "left"});
          },
          1, "rotation", "sideways", "one of right, left"},
      {"a string given as a mapping", "name:\n  first: x\n", [](MapReader& r) { r.String("name"); }, 1,
          "name", "first", "text"},
      {"a plain number out of range carries the reason", "\ndepth_m: -3\n",
          [](MapReader& r) { r.PlainNumber("depth_m", Interval::NonNegative(), "depth is down"); }, 2,
          "depth_m", "-3", "depth is down"},
      {"a plain bool given as a number", "compensate: 3\n",
          [](MapReader& r) { r.PlainBool("compensate"); }, 1, "compensate", "3", "true or false"},
      {"a number list of the wrong length", "xyz: [1, 2, 3, 4]\n",
          [](MapReader& r) { r.NumberList("xyz", 3); }, 1, "xyz", "[1, 2, 3, 4]", "3"},
      {"a sub-mapping given as a single value", "hull: 5\n", [](MapReader& r) { r.Sub("hull"); }, 1,
          "hull", "5", "a mapping of keys"},
      {"a list with too many elements counts them", "planes:\n  - {a: 1}\n  - {a: 2}\n  - {a: 3}\n",
          [](MapReader& r) { r.List("planes", 1, 2); }, 1, "planes", "", "found 3"},
      {"nested key paths are dotted and indexed",
          "planes:\n  - {area_m2: {value: 1, source: paper}}\n  - {area_m2: {value: -1, source: "
          "paper}}\n",
          [](MapReader& r) {
            for (MapReader& p : r.List("planes", 1, 4)) p.Number("area_m2", Interval::Positive());
          },
          3, "planes[1].area_m2", "-1", "a number > 0"},
      {"table columns of unequal length",
          "curve:\n  source: paper\n  stw_mps: [1, 2, 3]\n  rpm: [100, 200]\n",
          [](MapReader& r) {
            MapReader t = r.Table("curve");
            t.Column("stw_mps");
            t.Column("rpm");
          },
          4, "curve.rpm", "[100, 200]", "3"},
      {"an unknown key at Finish suggests the nearest asked-for key", "name: x\nmas_kg: 3\n",
          [](MapReader& r) {
            r.String("name");
            r.OptionalPlainNumber("mass_kg");
            r.Finish();
          },
          2, "mas_kg", "3", "did you mean 'mass_kg'?"},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.claim);
    const fs::path f = WriteYaml(c.yaml);
    ExpectError(ErrorOf(f, c.read), f, c.line, c.key, c.value, c.expected_piece);
  }
}

TEST(MapReader, MissingKeyPointsAtALikelyMisspelling) {
  const fs::path f = WriteYaml("name: x\nlenght_m: {value: 5, source: paper}\n");
  const InputError e = ErrorOf(f, [](MapReader& r) { r.Number("length_m"); });
  EXPECT_EQ(e.key(), "length_m");
  EXPECT_EQ(e.value(), "");
  EXPECT_NE(e.expected().find("'lenght_m' on line 2"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("key 'length_m' is missing"), std::string::npos) << e.what();
}

TEST(MapReader, DuplicateKeysAreRejectedWithTheFirstLine) {
  const fs::path f = WriteYaml("name: x\nmass_kg: 3\nother: 1\nmass_kg: 4\n");
  try {
    OpenYamlMap(f);
    ADD_FAILURE() << "duplicate key accepted";
  } catch (const InputError& e) {
    ExpectError(e, f, 4, "mass_kg", "4", "each key once (first given on line 2)");
  }
}

TEST(MapReader, DuplicateKeysInANestedMappingAreRejected) {
  const fs::path f = WriteYaml("hull:\n  a: 1\n  a: 2\n");
  EXPECT_THROW(
      {
        MapReader r = OpenYamlMap(f);
        r.Sub("hull");
      },
      InputError);
}

TEST(MapReader, MissingFileIsLineZero) {
  const fs::path f = fs::temp_directory_path() / "simauv_no_such_dir" / "none.yaml";
  try {
    OpenYamlMap(f);
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f.string());
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(NearestName, FindsSmallEditsIgnoringCase) {
  EXPECT_EQ(NearestName("mas_kg", {"mass_kg", "length_m"}), "mass_kg");
  EXPECT_EQ(NearestName("LENGTH_M", {"mass_kg", "length_m"}), "length_m");
  EXPECT_EQ(NearestName("sped", {"speed", "depth"}), "speed");
}

TEST(NearestName, AcceptsAMissingOrExtraUnitSuffix) {
  EXPECT_EQ(NearestName("mass", {"mass_kg", "length_m"}), "mass_kg");
  EXPECT_EQ(NearestName("capacity_kWh_total", {"capacity_kWh"}), "capacity_kWh");
}

TEST(NearestName, ReturnsEmptyForNothingAlike) {
  EXPECT_EQ(NearestName("propeller", {"mass_kg", "length_m"}), "");
  EXPECT_EQ(NearestName("x", {}), "");
}

TEST(NearestName, ShortNamesAllowOneEditOnly) {
  // length <= 3: at most one edit
  EXPECT_EQ(NearestName("rmp", {"rpm"}), "");  // a transposition is two edits
  EXPECT_EQ(NearestName("rpn", {"rpm"}), "rpm");
}

TEST(NearestName, PrefersTheCloserCandidate) {
  EXPECT_EQ(NearestName("speedd", {"stw_mps", "speed"}), "speed");
}

}  // namespace
}  // namespace simauv
