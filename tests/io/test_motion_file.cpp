// OpenSim motions (.mot, .sto) and the coordinate mapping that plays them through a model
// (section 7.3): the walk of ../shared/data reads with its counts and
// values, both header dialects and both separators read, a written storage reads back
// bit for bit, every defect is one ParseError at its line, and the mapping's text, signs
// and unit conversion are what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "common/TestPaths.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using test::lower_limb;

std::string walk_path() {
  return test::shared_data_dir() + "/opensim-models/subject01_walk1_ik.mot";
}

#define SKIP_WITHOUT_WALK() \
  if (!fs::exists(walk_path())) GTEST_SKIP() << "no " << walk_path()

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_bit_equal(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.time_label, b.time_label);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.in_degrees, b.in_degrees);
  ASSERT_EQ(a.time.size(), b.time.size());
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t f = 0; f < a.time.size(); ++f) {
    EXPECT_TRUE(same_bits(a.time[f], b.time[f])) << "time of frame " << f;
    ASSERT_EQ(a.rows[f].size(), b.rows[f].size());
    for (std::size_t c = 0; c < a.rows[f].size(); ++c) {
      EXPECT_TRUE(same_bits(a.rows[f][c], b.rows[f][c])) << "frame " << f << " column " << c;
    }
  }
}

// --------------------------------------------------------------------------------- reading

TEST(MotionFile, ReadsTheWalk) {
  SKIP_WITHOUT_WALK();
  const Motion walk = read_motion(walk_path());
  EXPECT_EQ(walk.frame_count(), 211u);
  EXPECT_EQ(walk.names.size() + 1, 24u);  // nColumns counts time
  EXPECT_TRUE(walk.in_degrees);
  EXPECT_EQ(walk.time_label, "time");
  ASSERT_GE(walk.header.size(), 2u);
  EXPECT_EQ(walk.header[0], "Coordinates");
  EXPECT_EQ(walk.header[1], "version=1");
  EXPECT_EQ(walk.names.front(), "pelvis_tilt");
  EXPECT_EQ(walk.names.back(), "lumbar_rotation");
  EXPECT_EQ(walk.time.front(), 0.5);
  EXPECT_EQ(walk.time.back(), 4.0);
  // The first row as printed.
  EXPECT_EQ(walk.rows[0][walk.find_column("pelvis_tilt")], 4.76281529);
  EXPECT_EQ(walk.rows[0][walk.find_column("pelvis_tx")], 0.58952689);
  EXPECT_EQ(walk.rows[0][walk.find_column("hip_flexion_r")], 19.18693645);
  EXPECT_EQ(walk.rows[0][walk.find_column("knee_angle_r")], -19.85408256);
  EXPECT_EQ(walk.rows[0][walk.find_column("ankle_angle_r")], 1.70327087);
  EXPECT_EQ(walk.rows[0][walk.find_column("mtp_angle_r")], 0.0);
  EXPECT_EQ(walk.find_column("time"), -1);
  EXPECT_EQ(walk.find_column("no_such_column"), -1);
}

TEST(MotionFile, ReadsTheOldHeaderNamesAndSpaceSeparatedColumns) {
  const std::string text =
      "walk\n"
      "datacolumns 3\n"
      "datarows=2\n"
      "range 0 1\n"
      "endheader\n"
      "   time   knee_angle ankle_angle\n"
      "  0.0  -10   5.5\n"
      "\n"
      "  0.5\t-20 \t +6.25\n";
  const Motion m = parse_motion(text, "old.mot");
  EXPECT_EQ(m.header, (std::vector<std::string>{"walk", "range 0 1"}));
  EXPECT_FALSE(m.in_degrees);  // absent means radians
  EXPECT_EQ(m.names, (std::vector<std::string>{"knee_angle", "ankle_angle"}));
  EXPECT_EQ(m.time, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(m.rows[0], (std::vector<double>{-10, 5.5}));
  EXPECT_EQ(m.rows[1], (std::vector<double>{-20, 6.25}));
}

TEST(MotionFile, TimeMayBeAnyColumnAndLineEndsMayBeWindowsOrMac) {
  const std::string crlf =
      "m\r\nnRows=2\r\nnColumns=3\r\ninDegrees=yes\r\nendheader\r\na\tTime\tb c\r\n"
      "1\t0\t2\r\n3\t0.1\t4\r\n";
  const Motion m = parse_motion(crlf, "crlf.sto");
  EXPECT_TRUE(m.in_degrees);
  EXPECT_EQ(m.time_label, "Time");
  EXPECT_EQ(m.names, (std::vector<std::string>{"a", "b c"}));  // tabs: a label may hold a space
  EXPECT_EQ(m.time, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(m.rows[1], (std::vector<double>{3, 4}));

  std::string cr = crlf;
  for (std::size_t i; (i = cr.find("\r\n")) != std::string::npos;) cr.erase(i + 1, 1);
  expect_bit_equal(parse_motion(cr, "cr.sto"), m);
}

// ------------------------------------------------------------------------------ round trip

TEST(MotionFile, WrittenStorageReadsBackBitForBit) {
  Motion m;
  m.header = {"awkward numbers", "version=1", "", "a comment line"};
  m.names = {"a", "b"};
  m.time = {0.0, 0.1, 0.30000000000000004, 1e-300 + 1};
  m.rows = {{-0.0, 0.1 + 0.2},
            {1e-308, -1.7976931348623157e308},
            {4.9406564584124654e-324, 1.0 / 3.0},
            {123456789.123456789, -2.5e-7}};
  m.in_degrees = true;
  const std::string text = format_sto(m);
  EXPECT_NE(text.find("nRows=4\nnColumns=3\ninDegrees=yes\n"), std::string::npos) << text;
  EXPECT_EQ(text.rfind("awkward numbers\nversion=1\nnRows=4", 0), 0u) << text;
  const Motion back = parse_motion(text, "back.sto");
  expect_bit_equal(back, m);
  EXPECT_TRUE(std::signbit(back.rows[0][0]));  // -0 stays -0
  EXPECT_EQ(format_sto(back), text);           // and the text is the same again

  // An empty header gets a name and version line, which then read back.
  Motion bare = m;
  bare.header.clear();
  const Motion bare_back = parse_motion(format_sto(bare), "bare.sto");
  EXPECT_EQ(bare_back.header, (std::vector<std::string>{"motion", "version=1"}));
}

TEST(MotionFile, TheWalkWrittenAndReadIsTheSameWalk) {
  SKIP_WITHOUT_WALK();
  const Motion walk = read_motion(walk_path());
  const fs::path dir = test::fresh_test_dir("motion_file");
  const std::string path = (dir / "walk.sto").string();
  write_sto(walk, path);
  EXPECT_FALSE(test::temporary_left_for(path));
  const Motion back = read_motion(path);
  expect_bit_equal(back, walk);
  // Written twice, the same bytes.
  write_sto(back, (dir / "again.sto").string());
  std::ifstream a(path), b(dir / "again.sto");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));
  fs::remove_all(dir);
}

TEST(MotionFile, WriteRefusesWhatCouldNotBeRead) {
  Motion m;
  m.names = {"a"};
  m.time = {0.0, 1.0};
  m.rows = {{1.0}, {std::numeric_limits<double>::quiet_NaN()}};
  EXPECT_THROW(format_sto(m), std::invalid_argument);
  m.rows[1][0] = 2.0;
  m.time[1] = 0.0;  // not increasing
  EXPECT_THROW(format_sto(m), std::invalid_argument);
  m.time[1] = 1.0;
  m.rows[1].push_back(3.0);  // a row longer than the labels
  EXPECT_THROW(format_sto(m), std::invalid_argument);
  m.rows[1].pop_back();
  m.header = {"name", "nRows=7"};  // would be read as a count
  EXPECT_THROW(format_sto(m), std::invalid_argument);
  m.header = {"name"};
  m.names = {"a\tb"};
  EXPECT_THROW(format_sto(m), std::invalid_argument);
  m.names = {"a"};
  EXPECT_NO_THROW(format_sto(m));
  const fs::path dir = test::fresh_test_dir("motion_file");
  EXPECT_THROW(write_sto(m, (dir / "no_such_folder" / "m.sto").string()), std::runtime_error);
  fs::remove_all(dir);
}

// ------------------------------------------------------------------------------- bad input

struct BadMotion {
  const char* what;
  std::string text;
  int line;
  int column;  // 0: not checked
  const char* message;
};

TEST(MotionFile, EveryDefectIsOneParseErrorAtItsLine) {
  const std::string head =
      "bad\nversion=1\ninDegrees=yes\nendheader\ntime\ta\tb\n";  // labels: line 5
  const std::vector<BadMotion> cases = {
      {"too many values", head + "0\t1\t2\n0.1\t1\t2\t3\n", 7, 9, "has 4 values but there are 3"},
      {"too few values", head + "0\t1\t2\n0.1\t1\n", 7, 6, "has 2 values but there are 3"},
      {"NaN", head + "0\t1\t2\n0.1\t1\t2\n0.2\tnan\t2\n", 8, 5, "'nan' is not a finite number"},
      {"NaN in capitals", head + "0\t1\tNaN\n", 6, 5, "not a finite number"},
      {"infinity", head + "0\t-inf\t2\n", 6, 3, "not a finite number"},
      {"text", head + "0\t1\t2x\n", 6, 5, "expected a number, found '2x'"},
      {"missing endheader", "bad\nnRows=1\ntime\ta\n0\t1\n", 4, 0, "before the line 'endheader'"},
      {"empty file", "", 0, 0, "before the line 'endheader'"},
      {"no labels", "bad\nendheader\n\n", 3, 0, "no column labels"},
      {"no time column", "bad\nendheader\n\nt\ta\n0\t1\n", 4, 1, "no time column"},
      {"repeated label", "bad\nendheader\ntime\ta\ta\n", 3, 8, "'a' is labelled twice"},
      {"time stands still", head + "0\t1\t2\n0.1\t1\t2\n0.1\t1\t2\n", 8, 1, "does not increase"},
      {"time goes back", head + "0\t1\t2\n-1\t1\t2\n", 7, 1, "does not increase"},
      {"nRows disagrees", "bad\nnRows=3\nendheader\ntime a\n0 1\n0.1 2\n", 2, 7,
       "says 3 rows but the file has 2"},
      {"nColumns disagrees", "bad\nnColumns=4\nendheader\ntime a\n0 1\n", 2, 10,
       "says 4 columns but the labels on line 4 name 2"},
      {"datarows not a number", "bad\ndatarows many\nendheader\ntime a\n", 2, 10,
       "expected the number of rows"},
      {"inDegrees neither", "bad\ninDegrees=maybe\nendheader\ntime a\n", 2, 11,
       "inDegrees must be yes or no"},
      {"empty label", "bad\nendheader\ntime\t\ta\n", 3, 6, "empty column label"},
  };
  for (const BadMotion& c : cases) {
    SCOPED_TRACE(c.what);
    try {
      parse_motion(c.text, "bad.mot");
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, "bad.mot");
      EXPECT_EQ(e.where().line, c.line) << e.what();
      if (c.column) {
        EXPECT_EQ(e.where().column, c.column) << e.what();
      }
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      const std::string prefix = "bad.mot" + (c.line ? ":" + std::to_string(c.line) : "");
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
}

// Every one-character change and every truncation of a valid motion either reads or gives a
// ParseError inside the text: never another exception, never a crash (the sanitizer build
// runs this too).
TEST(MotionFile, DamagedTextGivesOnlyParseErrors) {
  const std::string good =
      "walk\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nendheader\n"
      "time\tknee_angle_r\tankle_angle_r\n0\t-1.5\t2e-3\n0.1\t-2\t3\n0.2\t-2.5\t4\n";
  const int lines = 11;
  const char replacements[] = {'\t', ' ', '\n', '\r', 'x', '-', '=', '.', 'e', '9', '\0'};
  int errors = 0, reads = 0;
  auto attempt = [&](const std::string& text) {
    try {
      const Motion m = parse_motion(text, "damaged.mot");
      EXPECT_EQ(m.rows.size(), m.time.size());
      for (const std::vector<double>& row : m.rows) EXPECT_EQ(row.size(), m.names.size());
      ++reads;
    } catch (const ParseError& e) {
      EXPECT_LE(e.where().line, lines + 1) << e.what();
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ParseError: " << e.what() << "\n" << text;
    }
  };
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (char c : replacements) {
      std::string damaged = good;
      damaged[i] = c;
      attempt(damaged);
    }
    attempt(good.substr(0, i));
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(reads, 0);
}

TEST(MotionFile, AMissingFileIsAParseErrorNamingIt) {
  try {
    read_motion("/no/such/walk.mot");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, "/no/such/walk.mot");
    EXPECT_NE(e.message().find("cannot open"), std::string::npos);
  }
}

// ------------------------------------------------------------------------------ the mapping

TEST(CoordinateMapping, TextReadsAndWritesBack) {
  const std::string text =
      "# a comment line\n"
      "identity off\n"
      "knee_angle_r -> knee_angle scale -1 offset 2.5   # trailing remark\n"
      "\n"
      "  hip_flexion_r->hip_flexion\n"
      "pelvis_tx -> ignore\n"
      "lumbar_bending -> hip_rotation optional scale 0.1\r\n"
      "column with spaces -> ankle_angle offset -1e-3\n";
  const CoordinateMapping m = parse_coordinate_mapping(text, "map.txt");
  EXPECT_FALSE(m.identity_by_name);
  ASSERT_EQ(m.entries.size(), 5u);
  EXPECT_EQ(m.entries[0].column, "knee_angle_r");
  EXPECT_EQ(m.entries[0].coordinate, "knee_angle");
  EXPECT_EQ(m.entries[0].scale, -1.0);
  EXPECT_EQ(m.entries[0].offset, 2.5);
  EXPECT_EQ(m.entries[0].where.line, 3);
  EXPECT_EQ(m.entries[1].column, "hip_flexion_r");
  EXPECT_EQ(m.entries[1].where.column, 3);
  EXPECT_TRUE(m.entries[2].ignored());
  EXPECT_TRUE(m.entries[3].optional);
  EXPECT_EQ(m.entries[3].scale, 0.1);
  EXPECT_EQ(m.entries[4].column, "column with spaces");
  EXPECT_EQ(m.entries[4].offset, -1e-3);

  const std::string written = format_coordinate_mapping(m);
  const CoordinateMapping back = parse_coordinate_mapping(written, "written.txt");
  EXPECT_EQ(back.identity_by_name, m.identity_by_name);
  ASSERT_EQ(back.entries.size(), m.entries.size());
  for (std::size_t i = 0; i < m.entries.size(); ++i) {
    EXPECT_EQ(back.entries[i].column, m.entries[i].column);
    EXPECT_EQ(back.entries[i].coordinate, m.entries[i].coordinate);
    EXPECT_TRUE(same_bits(back.entries[i].scale, m.entries[i].scale));
    EXPECT_TRUE(same_bits(back.entries[i].offset, m.entries[i].offset));
    EXPECT_EQ(back.entries[i].optional, m.entries[i].optional);
  }
  EXPECT_EQ(format_coordinate_mapping(back), written);
}

TEST(CoordinateMapping, TheDefaultMapsTheRightLegWithTheToeFlipped) {
  const CoordinateMapping m = opensim_gait_to_lower_limb_1990();
  ASSERT_EQ(m.entries.size(), 7u);
  for (const CoordinateMapEntry& e : m.entries) {
    EXPECT_EQ(e.column, e.coordinate + "_r");
    EXPECT_GE(lower_limb().find_coordinate(e.coordinate), 0) << e.coordinate;
    EXPECT_EQ(e.scale, e.coordinate == "mtp_angle" ? -1.0 : 1.0) << e.coordinate;
    EXPECT_EQ(e.offset, 0.0);
  }
  // The user's starting text is the same mapping.
  const CoordinateMapping text =
      parse_coordinate_mapping(opensim_gait_to_lower_limb_1990_text(), "default.txt");
  EXPECT_EQ(format_coordinate_mapping(text), format_coordinate_mapping(m));
}

struct BadMapping {
  const char* what;
  std::string text;
  int line;
  int column;
  const char* message;
};

TEST(CoordinateMapping, EveryDefectIsOneParseErrorAtItsLine) {
  const std::vector<BadMapping> cases = {
      {"no arrow", "# x\nknee_angle_r knee_angle\n", 2, 1, "expected 'COLUMN -> COORDINATE'"},
      {"no column", "a -> b\n -> knee_angle\n", 2, 2, "no motion column"},
      {"no coordinate", "a ->   \n", 1, 8, "no coordinate after"},
      {"unknown word", "a -> b scale 2 flip\n", 1, 16, "unknown word 'flip'"},
      {"scale without number", "a -> b scale\n", 1, 13, "expected a number after 'scale'"},
      {"scale not a number", "a -> b scale two\n", 1, 14, "finite number for the scale"},
      {"offset NaN", "a -> b offset nan\n", 1, 15, "finite number for the offset"},
      {"scale zero", "a -> b scale 0\n", 1, 14, "a scale of 0"},
      {"scale twice", "a -> b scale 1 scale 2\n", 1, 16, "given twice"},
      {"ignore with scale", "a -> ignore scale 2\n", 1, 13, "ignored column takes no scale"},
      {"column twice", "a -> b\n\na -> c\n", 3, 1, "'a' is already mapped on line 1"},
      {"identity what", "identity maybe\n", 1, 1, "identity on"},
  };
  for (const BadMapping& c : cases) {
    SCOPED_TRACE(c.what);
    try {
      parse_coordinate_mapping(c.text, "map.txt");
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, "map.txt");
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_EQ(e.where().column, c.column) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
}

Motion small_motion(bool in_degrees) {
  Motion m;
  m.header = {"small", "version=1"};
  m.names = {"knee_angle_r", "ankle_angle", "hip_flexion_r", "pelvis_tx"};
  m.time = {0.0, 0.5, 1.0};
  m.rows = {{-30, 10, 20, 0.5}, {-60, -10, 40, 0.6}, {-90.5, 40, 200, 0.7}};
  m.in_degrees = in_degrees;
  return m;
}

TEST(CoordinateMapping, ResolvesByEntryAndByNameWithUnitsSignsAndOffsets) {
  const Model& model = lower_limb();
  const Motion motion = small_motion(true);
  const CoordinateMapping mapping = parse_coordinate_mapping(
      "knee_angle_r -> knee_angle scale -1 offset -100\n"
      "hip_flexion_r -> hip_flexion offset 5\n"
      "mtp_angle_r -> mtp_angle optional\n",
      "map.txt");
  const ResolvedMapping r = resolve_mapping(mapping, model, motion);
  ASSERT_EQ(r.maps.size(), 3u);  // two entries, then ankle_angle by its name
  EXPECT_EQ(r.maps[0].coordinate, model.find_coordinate("knee_angle"));
  EXPECT_EQ(r.maps[2].coordinate, model.find_coordinate("ankle_angle"));
  EXPECT_EQ(r.maps[2].column, motion.find_column("ankle_angle"));
  EXPECT_EQ(r.maps[2].scale, 1.0);
  EXPECT_EQ(r.unused, (std::vector<std::string>{"pelvis_tx"}));
  EXPECT_EQ(r.skipped, (std::vector<std::string>{"mtp_angle_r"}));

  State state(model);
  apply_motion_frame(model, motion, r, 0, state);
  // Degrees become radians before the sign; the offset is in degrees.
  EXPECT_DOUBLE_EQ(state.q[model.find_coordinate("knee_angle")], degrees_to_radians(30 - 100));
  EXPECT_DOUBLE_EQ(state.q[model.find_coordinate("hip_flexion")], degrees_to_radians(25));
  EXPECT_EQ(state.q[model.find_coordinate("ankle_angle")], from_file_units(10, kDegreesPerRadian));
  EXPECT_EQ(state.q[model.find_coordinate("subtalar_angle")], 0.0);  // not driven: untouched

  // Clamped coordinates stay in their ranges: knee 90.5 - 100 = -9.5 deg is inside, and
  // the hip's 205 degrees is held at 120.
  apply_motion_frame(model, motion, r, 2, state);
  EXPECT_DOUBLE_EQ(state.q[model.find_coordinate("knee_angle")], degrees_to_radians(-9.5));
  EXPECT_EQ(state.q[model.find_coordinate("hip_flexion")],
            model.coordinates[model.find_coordinate("hip_flexion")].range_max);

  // Between frames, linearly; outside the motion, its ends.
  apply_motion_time(model, motion, r, 0.25, state);
  EXPECT_DOUBLE_EQ(state.q[model.find_coordinate("ankle_angle")], degrees_to_radians(0));
  EXPECT_DOUBLE_EQ(state.q[model.find_coordinate("knee_angle")], degrees_to_radians(45 - 100));
  apply_motion_time(model, motion, r, -3.0, state);
  EXPECT_EQ(state.q[model.find_coordinate("ankle_angle")], from_file_units(10, kDegreesPerRadian));
  apply_motion_time(model, motion, r, 0.5, state);  // exactly a frame: that frame's values
  EXPECT_EQ(state.q[model.find_coordinate("ankle_angle")], from_file_units(-10, kDegreesPerRadian));

  // A motion in radians is taken as is.
  const Motion radians = small_motion(false);
  const ResolvedMapping rr = resolve_mapping(CoordinateMapping{}, model, radians);
  ASSERT_EQ(rr.maps.size(), 1u);
  apply_motion_frame(model, radians, rr, 0, state);
  EXPECT_EQ(state.q[model.find_coordinate("ankle_angle")],
            model.coordinates[model.find_coordinate("ankle_angle")].clamp(10.0));
  EXPECT_THROW(apply_motion_frame(model, radians, rr, 3, state), std::out_of_range);
}

TEST(CoordinateMapping, EntriesThatDoNotFitTheMotionOrModelFailAtTheirLine) {
  const Model& model = lower_limb();
  const Motion motion = small_motion(true);
  struct Case {
    const char* what;
    std::string text;
    int line;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"unknown column", "ankle_angle -> ankle_angle\n# x\nknee_angle_l -> knee_angle\n", 3,
       "the motion has no column 'knee_angle_l'"},
      {"unknown coordinate", "knee_angle_r -> knee_flexion\n", 1,
       "has no coordinate 'knee_flexion'"},
      {"coordinate twice", "knee_angle_r -> knee_angle\nhip_flexion_r -> knee_angle\n", 2,
       "'knee_angle' is already driven (line 1)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const CoordinateMapping mapping = parse_coordinate_mapping(c.text, "map.txt");
    try {
      resolve_mapping(mapping, model, motion);
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, "map.txt");
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
  // Identity off and nothing named: nothing is driven.
  EXPECT_THROW(resolve_mapping(parse_coordinate_mapping("identity off\n", "m"), model, motion),
               std::invalid_argument);
  // An entry wins over a column of the coordinate's own name.
  const ResolvedMapping r = resolve_mapping(
      parse_coordinate_mapping("knee_angle_r -> ankle_angle\n", "m"), model, motion);
  ASSERT_EQ(r.maps.size(), 1u);
  EXPECT_EQ(r.maps[0].column, motion.find_column("knee_angle_r"));
  EXPECT_EQ(r.unused, (std::vector<std::string>{"ankle_angle", "hip_flexion_r", "pelvis_tx"}));
}

TEST(CoordinateMapping, TheWalkDrivesTheShippedModelsRightLeg) {
  SKIP_WITHOUT_WALK();
  const Model& model = lower_limb();
  const Motion walk = read_motion(walk_path());
  const ResolvedMapping r = resolve_mapping(opensim_gait_to_lower_limb_1990(), model, walk);
  ASSERT_EQ(r.maps.size(), 7u);
  EXPECT_EQ(r.unused.size(), 23u - 7u);  // pelvis, left leg, lumbar
  for (const ResolvedMap& map : r.maps) EXPECT_EQ(map.file_units_per_si, kDegreesPerRadian);
  State state(model);
  apply_motion_frame(model, walk, r, 0, state);
  EXPECT_EQ(state.q[model.find_coordinate("knee_angle")],
            from_file_units(-19.85408256, kDegreesPerRadian));
  EXPECT_EQ(state.q[model.find_coordinate("hip_flexion")],
            from_file_units(19.18693645, kDegreesPerRadian));
}

}  // namespace
}  // namespace reconsim
