// `reconsim motion` and `reconsim animate --motion` run as a user runs them: the
// walk's curves equal core/plot's, bit for bit, in CSV and .sto; bad mappings and motions
// give their file:line. A small motion written here covers what needs no ../shared/data.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/plot/MotionSeries.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string walk_path() {
  return test::shared_data_dir() + "/opensim-models/subject01_walk1_ik.mot";
}

// The seven right-leg columns the built-in mapping needs, one unused column, and a knee that
// hyperextends by 5 degrees in frame 4 (the 1990 knee stops at 0: clamped).
const char* const kSmallMotion =
    "small walk\n"
    "version=1\n"
    "nRows=5\n"
    "nColumns=9\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\thip_flexion_r\thip_adduction_r\thip_rotation_r\tknee_angle_r\tankle_angle_r\t"
    "subtalar_angle_r\tmtp_angle_r\tpelvis_tx\n"
    "0.00\t10\t0\t0\t-10\t0\t0\t0\t0.1\n"
    "0.01\t20\t2\t-3\t-40\t5\t1\t10\t0.2\n"
    "0.02\t30\t4\t-6\t-70\t10\t2\t20\t0.3\n"
    "0.03\t15\t2\t-3\t-20\t0\t1\t5\t0.4\n"
    "0.04\t0\t0\t0\t5\t-5\t0\t0\t0.5\n";

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

// The command's CSV: a header and rows of numbers (no quoted fields in these tests).
Table parse_csv(const std::string& text) {
  Table table;
  std::istringstream lines(text);
  std::string line;
  bool first = true;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    if (first) {
      table.header = fields;
      first = false;
      continue;
    }
    std::vector<double> row;
    for (const std::string& f : fields) row.push_back(std::strtod(f.c_str(), nullptr));
    table.rows.push_back(row);
  }
  return table;
}

std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& path) {
  const std::string bytes = slurp(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  auto big_endian = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {big_endian(16), big_endian(20)};
}

const Model& shipped_model() {
  static const LoadedModel loaded = load_model(test::shipped_model_dir());
  return loaded.model;
}

MotionSeries library_series(const Motion& motion, const CoordinateMapping& mapping,
                            const std::string& quantity,
                            const std::vector<std::string>& muscles = {}) {
  const Model& model = shipped_model();
  MotionSeriesSpec spec;
  spec.quantity = *parse_motion_quantity(quantity);
  spec.muscles = muscles;
  return compute_motion_series(model, State(model), motion, resolve_mapping(mapping, model, motion),
                               spec);
}

class MotionCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_motion_cli");
    std::ofstream(dir_ / "small.mot", std::ios::binary) << kSmallMotion;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs reconsim without a display (plots and frames start their own Xvfb).
  int run(const std::string& arguments) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = std::string("env -u DISPLAY '") + RECONSIM_EXECUTABLE + "' " +
                                arguments + " >'" + out.string() + "' 2>'" + err.string() +
                                "' </dev/null";
    const int raw = std::system(command.c_str());
    out_ = slurp(out);
    err_ = slurp(err);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::string path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  std::string model() const { return "'" + test::shipped_model_dir() + "'"; }

  void expect_equal_to_library(const Table& csv, const MotionSeries& series) {
    ASSERT_EQ(csv.header.size(), series.labels.size() + 1);
    EXPECT_EQ(csv.header[0], "time (s)");
    for (std::size_t c = 0; c < series.labels.size(); ++c) {
      EXPECT_EQ(csv.header[c + 1], series.labels[c]);
    }
    ASSERT_EQ(csv.rows.size(), series.time.size());
    for (std::size_t f = 0; f < series.time.size(); ++f) {
      ASSERT_EQ(csv.rows[f].size(), series.labels.size() + 1) << "row " << f;
      EXPECT_EQ(csv.rows[f][0], series.time[f]);
      // The CSV writes the shortest text that reads back bit-for-bit.
      for (std::size_t c = 0; c < series.labels.size(); ++c) {
        ASSERT_EQ(csv.rows[f][c + 1], series.values[c][f]) << series.labels[c] << " frame " << f;
      }
    }
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(MotionCommand, TheWalkGivesTheLibrarysLengthsAsCsvStoAndAPlotOfTheRequestedSize) {
  if (!fs::exists(walk_path())) GTEST_SKIP() << "no " << walk_path();
  ASSERT_EQ(run("motion " + model() + " '" + walk_path() +
                "' --quantity muscle_tendon_length --muscles all --csv " + path("walk.csv") + " --sto " +
                path("walk.sto") + " --plot " + path("walk.png") + " --width 640 --height 480"),
            0)
      << err_;
  const Motion walk = read_motion(walk_path());
  const MotionSeries series = library_series(walk, opensim_gait_to_lower_limb_1990(), "muscle_tendon_length");
  ASSERT_EQ(series.labels.size(), shipped_model().muscles.size());

  const Table csv = parse_csv(slurp(dir_ / "walk.csv"));
  EXPECT_EQ(csv.rows.size(), 211u);
  EXPECT_EQ(csv.header.size(), 1 + shipped_model().muscles.size());
  expect_equal_to_library(csv, series);

  const Motion stored = read_motion((dir_ / "walk.sto").string());
  EXPECT_FALSE(stored.in_degrees);
  EXPECT_EQ(stored.names, series.labels);
  EXPECT_EQ(stored.time, walk.time);
  for (std::size_t f = 0; f < stored.frame_count(); ++f) {
    for (std::size_t c = 0; c < series.labels.size(); ++c) {
      ASSERT_EQ(stored.rows[f][c], series.values[c][f]);
    }
  }
  EXPECT_EQ(png_size(dir_ / "walk.png"), std::make_pair(640u, 480u));

  // The walk hyperextends the knee past the 1990 model's stop, and its pelvis, left leg and
  // lumbar columns drive nothing: both are said, on stderr.
  EXPECT_NE(err_.find("knee_angle is outside its range"), std::string::npos) << err_;
  EXPECT_NE(err_.find("drive nothing"), std::string::npos) << err_;
  EXPECT_NE(err_.find("pelvis_tx"), std::string::npos) << err_;
}

TEST_F(MotionCommand, NamedMusclesAndANormalizedQuantityOnTheSmallMotion) {
  ASSERT_EQ(run("motion " + model() + " " + path("small.mot") +
                " --quantity muscle_tendon_length_normalized --muscles VASLAT,SOL --csv " + path("n.csv")),
            0)
      << err_;
  const Motion small = read_motion((dir_ / "small.mot").string());
  const MotionSeries series = library_series(small, opensim_gait_to_lower_limb_1990(),
                                             "muscle_tendon_length_normalized", {"VASLAT", "SOL"});
  const Table csv = parse_csv(slurp(dir_ / "n.csv"));
  expect_equal_to_library(csv, series);
  // The vasti lengthen as the knee flexes to 70 degrees in frame 2.
  EXPECT_GT(csv.rows[2][1], csv.rows[0][1]);
  EXPECT_NE(err_.find("knee_angle is outside its range in 1 of 5 frames"), std::string::npos)
      << err_;
  EXPECT_NE(err_.find("pelvis_tx"), std::string::npos) << err_;
}

TEST_F(MotionCommand, WithoutOutputsTheCsvGoesToStdoutAndAMotionAloneUsesTheShippedModel) {
  ASSERT_EQ(run("motion " + path("small.mot") + " --muscles SOL"), 0) << err_;
  const Motion small = read_motion((dir_ / "small.mot").string());
  expect_equal_to_library(parse_csv(out_), library_series(small, opensim_gait_to_lower_limb_1990(),
                                                          "muscle_tendon_length", {"SOL"}));
}

TEST_F(MotionCommand, AMotionNamingTheModelsCoordinatesIsPlayedByName) {
  // Columns named as the 1990 model's coordinates: no built-in mapping, identity by name.
  std::ofstream(dir_ / "own.mot", std::ios::binary) << "own\nnRows=3\nnColumns=3\ninDegrees=yes\n"
                                                       "endheader\ntime knee_angle ankle_angle\n"
                                                       "0 0 0\n0.5 -45 10\n1 -90 20\n";
  ASSERT_EQ(run("motion " + model() + " " + path("own.mot") + " --muscles VASLAT,MEDGAS --csv " +
                path("own.csv")),
            0)
      << err_;
  const Motion own = read_motion((dir_ / "own.mot").string());
  const MotionSeries series =
      library_series(own, CoordinateMapping{}, "muscle_tendon_length", {"VASLAT", "MEDGAS"});
  const Table csv = parse_csv(slurp(dir_ / "own.csv"));
  expect_equal_to_library(csv, series);
  EXPECT_GT(csv.rows[2][1], csv.rows[0][1] + 0.01);  // VASLAT stretched by 90 degrees of flexion
  EXPECT_EQ(err_.find("drive nothing"), std::string::npos) << err_;
}

TEST_F(MotionCommand, PrintMappingGivesTheBuiltInMappingAsEditableText) {
  ASSERT_EQ(run("motion --print-mapping"), 0) << err_;
  const CoordinateMapping printed = parse_coordinate_mapping(out_, "printed");
  const CoordinateMapping builtin = opensim_gait_to_lower_limb_1990();
  ASSERT_EQ(printed.entries.size(), builtin.entries.size());
  for (std::size_t i = 0; i < printed.entries.size(); ++i) {
    EXPECT_EQ(printed.entries[i].column, builtin.entries[i].column);
    EXPECT_EQ(printed.entries[i].coordinate, builtin.entries[i].coordinate);
    EXPECT_EQ(printed.entries[i].scale, builtin.entries[i].scale);
  }

  // The printed text, edited (the mtp sign flipped back), is a mapping the command takes.
  std::string edited = out_;
  const std::string flip = "mtp_angle_r -> mtp_angle scale -1";
  ASSERT_NE(edited.find(flip), std::string::npos);
  edited.replace(edited.find(flip), flip.size(), "mtp_angle_r -> mtp_angle");
  std::ofstream(dir_ / "edited.map") << edited;
  ASSERT_EQ(run("motion " + model() + " " + path("small.mot") + " --mapping " + path("edited.map") +
                " --muscles EXTDIG --csv " + path("e.csv")),
            0)
      << err_;
  const Motion small = read_motion((dir_ / "small.mot").string());
  const CoordinateMapping mapping = parse_coordinate_mapping(edited, "edited");
  const MotionSeries series = library_series(small, mapping, "muscle_tendon_length", {"EXTDIG"});
  expect_equal_to_library(parse_csv(slurp(dir_ / "e.csv")), series);
}

TEST_F(MotionCommand, AMappingOntoAnUnknownCoordinateOrColumnGivesItsLine) {
  std::ofstream(dir_ / "bad.map") << "# my mapping\n"
                                     "hip_flexion_r -> hip_flexion\n"
                                     "knee_angle_r -> knee_flexion\n";
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --mapping " + path("bad.map")),
            1);
  EXPECT_NE(err_.find("bad.map:3"), std::string::npos) << err_;
  EXPECT_NE(err_.find("knee_flexion"), std::string::npos) << err_;

  std::ofstream(dir_ / "missing.map") << "hip_flexion_r -> hip_flexion\n"
                                         "\n"
                                         "hip_flexion_l -> hip_adduction\n";
  EXPECT_EQ(
      run("motion " + model() + " " + path("small.mot") + " --mapping " + path("missing.map")), 1);
  EXPECT_NE(err_.find("missing.map:3"), std::string::npos) << err_;
  EXPECT_NE(err_.find("hip_flexion_l"), std::string::npos) << err_;

  std::ofstream(dir_ / "syntax.map") << "hip_flexion_r hip_flexion\n";
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --mapping " + path("syntax.map")),
            1);
  EXPECT_NE(err_.find("syntax.map:1"), std::string::npos) << err_;
}

TEST_F(MotionCommand, AMalformedMotionGivesFileAndLine) {
  std::string text = kSmallMotion;
  // Frame 3 (line 10) loses its last value.
  const std::string row = "0.02\t30\t4\t-6\t-70\t10\t2\t20\t0.3\n";
  text.replace(text.find(row), row.size(), "0.02\t30\t4\t-6\t-70\t10\t2\t20\n");
  std::ofstream(dir_ / "short.mot", std::ios::binary) << text;
  EXPECT_EQ(run("motion " + model() + " " + path("short.mot") + " --csv " + path("s.csv")), 1);
  EXPECT_NE(err_.find("short.mot:10"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "s.csv"));

  std::string nan = kSmallMotion;
  nan.replace(nan.find("\t-40\t"), 5, "\tnan\t");
  std::ofstream(dir_ / "nan.mot", std::ios::binary) << nan;
  EXPECT_EQ(run("motion " + model() + " " + path("nan.mot")), 1);
  EXPECT_NE(err_.find("nan.mot:9"), std::string::npos) << err_;

  EXPECT_EQ(run("motion " + model() + " " + path("absent.mot")), 1);
  EXPECT_NE(err_.find("absent.mot"), std::string::npos) << err_;
}

TEST_F(MotionCommand, UnknownMusclesAndQuantitiesAreRefusedByName) {
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --muscles SOL,NOPE"), 1);
  EXPECT_NE(err_.find("NOPE"), std::string::npos) << err_;
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --quantity mt_lenght"), 1);
  EXPECT_NE(err_.find("unknown quantity 'mt_lenght'"), std::string::npos) << err_;
  EXPECT_NE(err_.find("muscle_tendon_length_normalized"), std::string::npos) << err_;  // the list
  // The names before 0.5.0 say the new one.
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --quantity mt_length"), 1);
  EXPECT_NE(err_.find("quantity 'mt_length' is now 'muscle_tendon_length'"), std::string::npos)
      << err_;
  EXPECT_EQ(run("motion " + model() + " " + path("small.mot") + " --quantity moment_arm"), 1);
  EXPECT_NE(err_.find("coordinate"), std::string::npos) << err_;
}

TEST_F(MotionCommand, MomentArmsAlongTheMotionAboutANamedCoordinate) {
  ASSERT_EQ(run("motion " + model() + " " + path("small.mot") +
                " --quantity moment_arm --moment-coordinate knee_angle --muscles VASLAT,BIFEMSH"),
            0)
      << err_;
  const Motion small = read_motion((dir_ / "small.mot").string());
  const Model& m = shipped_model();
  MotionSeriesSpec spec;
  spec.quantity = *parse_motion_quantity("moment_arm");
  spec.muscles = {"VASLAT", "BIFEMSH"};
  spec.moment_coordinate = "knee_angle";
  const MotionSeries series = compute_motion_series(
      m, State(m), small, resolve_mapping(opensim_gait_to_lower_limb_1990(), m, small), spec);
  const Table csv = parse_csv(out_);
  expect_equal_to_library(csv, series);
  // An extensor and a flexor: moment arms of opposite signs about the knee.
  EXPECT_LT(csv.rows[1][1] * csv.rows[1][2], 0);
}

#ifdef RECONSIM_HAVE_RENDER
TEST_F(MotionCommand, AnimateAMotionWritesEveryNthFrame) {
  ASSERT_EQ(run("animate " + model() + " --motion " + path("small.mot") + " --every 2 --out " +
                path("frames") + " --width 96 --height 64 --no-show-floor"),
            0)
      << err_;
  // Frames 0, 2 and 4 of five.
  for (int k = 0; k < 3; ++k) {
    const fs::path frame = dir_ / "frames" / ("frame_000" + std::to_string(k) + ".png");
    EXPECT_EQ(png_size(frame), std::make_pair(96u, 64u)) << frame;
  }
  EXPECT_FALSE(fs::exists(dir_ / "frames" / "frame_0003.png"));
  EXPECT_NE(err_.find("knee_angle is outside its range"), std::string::npos) << err_;
  // Different poses draw different pictures.
  EXPECT_NE(slurp(dir_ / "frames" / "frame_0000.png"), slurp(dir_ / "frames" / "frame_0001.png"));

  // A sweep's options and a motion exclude each other; a sweep still needs its three.
  EXPECT_NE(run("animate " + model() + " --motion " + path("small.mot") +
                " --coordinate knee_angle --out " + path("x")),
            0);
  EXPECT_EQ(run("animate " + model() + " --coordinate knee_angle --from 0 --out " + path("x")), 1);
  EXPECT_NE(err_.find("--motion"), std::string::npos) << err_;
  EXPECT_EQ(run("animate " + model() + " --motion " + path("small.mot") + " --every 0 --out " +
                path("x")),
            1);
  EXPECT_NE(err_.find("--every"), std::string::npos) << err_;
}

TEST_F(MotionCommand, AnimateTheWalkEveryTwentiethFrame) {
  if (!fs::exists(walk_path())) GTEST_SKIP() << "no " << walk_path();
  ASSERT_EQ(run("animate " + model() + " --motion '" + walk_path() + "' --every 20 --out " +
                path("walk") + " --width 160 --height 120"),
            0)
      << err_;
  // 211 frames: 0, 20, ..., 200.
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "walk")) {
    EXPECT_EQ(entry.path().extension(), ".png");
    EXPECT_EQ(png_size(entry.path()), std::make_pair(160u, 120u)) << entry.path();
    ++frames;
  }
  EXPECT_EQ(frames, 11);
  EXPECT_TRUE(fs::exists(dir_ / "walk" / "frame_0010.png"));
}
#endif  // RECONSIM_HAVE_RENDER

}  // namespace
}  // namespace reconsim
