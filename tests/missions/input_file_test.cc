// Tests of missions/input_file.h: a folder or a missing file named as such, a UTF-8 BOM skipped
// by every CSV and JSON reader as yaml-cpp skips it in YAML.
#include "missions/input_file.h"

#include <gtest/gtest.h>

#include <string>

#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/json_fields.h"
#include "missions/mission_result_io.h"
#include "missions/quantity_reader.h"
#include "missions/study_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

using testing::ScratchFolder;
namespace fs = std::filesystem;

const std::string kBom = "\xEF\xBB\xBF";

template <typename Fn>
std::string ErrorOf(Fn read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(InputFile, ByteOrderMarkIsSkippedAndOnlyAtTheStart) {
  EXPECT_EQ(WithoutByteOrderMark(kBom + "t_s,rpm"), "t_s,rpm");
  EXPECT_EQ(WithoutByteOrderMark("t_s,rpm"), "t_s,rpm");
  EXPECT_EQ(WithoutByteOrderMark("\xEF\xBB"), "\xEF\xBB");  // a cut mark is not one
  ScratchFolder scratch;
  EXPECT_EQ(ReadInputText(scratch.Write("a.csv", kBom + "x\n" + kBom), "a CSV file"), "x\n" + kBom);
  EXPECT_EQ(ReadInputText(scratch.Write("b.csv", "\xEF\xBB"), "a CSV file"), "\xEF\xBB");
  EXPECT_EQ(ReadInputText(scratch.Write("c.csv", ""), "a CSV file"), "");
}

TEST(InputFile, CsvTableWithByteOrderMarkReadsTheFirstColumnByName) {
  ScratchFolder scratch;
  const CsvTable t = ReadCsvTable(scratch.Write("pilot.csv", kBom + "t_s,rpm\r\n0,224\r\n30,230\r\n"));
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0], "t_s");
  EXPECT_EQ(t.Find("t_s"), 0);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][0], 30.0);
  EXPECT_EQ(t.row_line[0], 2);  // the mark is not a line
}

TEST(InputFile, JsonWithByteOrderMarkIsRead) {
  ScratchFolder scratch;
  const JsonFields f = JsonFields::Read(scratch.Write("s.json", kBom + "{\"kind\": \"simulation\"}"));
  EXPECT_EQ(f.Text("kind"), "simulation");
}

TEST(InputFile, FolderGivenAsAFileIsNamedAsAFolder) {
  ScratchFolder scratch;
  const fs::path dir = scratch.dir() / "logs";
  fs::create_directories(dir);
  EXPECT_EQ(ErrorOf([&] { ReadCsvTable(dir); }),
      dir.string() + ": expected a readable CSV file, not a folder");
  EXPECT_EQ(ErrorOf([&] { JsonFields::Read(dir); }),
      dir.string() + ": expected a JSON file written by simauv, not a folder");
  EXPECT_EQ(ErrorOf([&] { ReadSimulationSummary(dir); }),
      dir.string() + ": expected a readable summary.json, not a folder");
  EXPECT_EQ(ErrorOf([&] { ReadStudy(dir); }),
      dir.string() + ": expected a readable study file (YAML), not a folder");
  EXPECT_EQ(ErrorOf([&] { OpenYamlMap(dir); }), dir.string() + ": expected a YAML file, not a folder");
}

TEST(InputFile, MissingFileSaysItDoesNotExist) {
  ScratchFolder scratch;
  const fs::path file = scratch.dir() / "none.csv";
  EXPECT_EQ(ErrorOf([&] { ReadCsvTable(file); }),
      file.string() + ": expected a readable CSV file (it does not exist)");
}

TEST(InputFile, Utf8ValidityFollowsRfc3629) {
  EXPECT_TRUE(IsValidUtf8("plain ASCII"));
  EXPECT_TRUE(IsValidUtf8("\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8C\x8A"));  // été € and a wave
  EXPECT_FALSE(IsValidUtf8("bad\xC3\x28"));       // a lead byte without its continuation
  EXPECT_FALSE(IsValidUtf8("\x80"));              // a stray continuation byte
  EXPECT_FALSE(IsValidUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xED\xA0\x80"));      // a UTF-16 surrogate
  EXPECT_FALSE(IsValidUtf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xE2\x82"));          // cut short at the end
}

TEST(InputFile, YamlTextThatIsNotUtf8IsRefusedWithItsKey) {
  ScratchFolder scratch;
  const fs::path file = scratch.Write("v.yaml", "name: bad\xC3\x28input\n");
  EXPECT_EQ(ErrorOf([&] {
    MapReader r = OpenYamlMap(file);
    r.String("name");
  }),
      file.string() +
          ":1: key 'name' = bad?(input: expected UTF-8 text (a byte that is not UTF-8 is shown as ?)");
}

}  // namespace
}  // namespace simauv
