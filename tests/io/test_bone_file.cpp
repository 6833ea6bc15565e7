#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

// The dissertation's Appendix C example, with its remarks, completed into a valid mesh: the five
// printed vertices and five printed polygons, plus the vertices those polygons refer to.
const char* const kAppendixC =
    "14      5      (number of vertices, number of polygons)\n"
    "\n"
    "( X      Y      Z )\n"
    "0.0101  0.0443  -0.0139 (vertex list)\n"
    "0.0120  0.0339  -0.0165\n"
    "0.0110  0.0238  -0.0151\n"
    "0.0085  0.0164  -0.0117\n"
    "0.0069  0.0087  -0.0095\n"
    "0.0050  0.0010  -0.0080\n"
    "0.0140  0.0300  -0.0100\n"
    "0.0130  0.0200  -0.0090\n"
    "0.0100  0.0150  -0.0070\n"
    "0.0090  0.0080  -0.0060\n"
    "0.0070  0.0020  -0.0050\n"
    "0.0110  0.0120  -0.0040\n"
    "0.0100  0.0060  -0.0030\n"
    "0.0080  0.0000  -0.0020\n"
    "\n"
    "3      1 2 3      (polygon list)\n"
    "3      2 3 4\n"
    "4      3 4 7 8\n"
    "4      4 5 13 12\n"
    "4      5 6 14 13\n";

// A unit cube in SIMM's NORM_ASCII format: corner normals point outward.
const char* const kNormCube =
    "NORM_ASCII\n"
    "8 6\n"
    "0 1 0 1 0 1\n"
    "0 0 0 -0.57735 -0.57735 -0.57735\n"
    "1 0 0 0.57735 -0.57735 -0.57735\n"
    "1 1 0 0.57735 0.57735 -0.57735\n"
    "0 1 0 -0.57735 0.57735 -0.57735\n"
    "0 0 1 -0.57735 -0.57735 0.57735\n"
    "1 0 1 0.57735 -0.57735 0.57735\n"
    "1 1 1 0.57735 0.57735 0.57735\n"
    "0 1 1 -0.57735 0.57735 0.57735\n"
    "4 0 3 2 1\n"
    "4 4 5 6 7\n"
    "4 0 1 5 4\n"
    "4 2 3 7 6\n"
    "4 1 2 6 5\n"
    "4 0 4 7 3\n";

// A small Ascii1990 file whose lines are easy to count in the error tests below.
//   line 1: counts, lines 2-5: vertices, lines 6-7: polygons
const char* const kTetra =
    "4 2\n"
    "0.000 0.000 0.000\n"
    "1.000 0.000 0.000\n"
    "0.000 1.000 0.000\n"
    "0.000 0.000 1.000\n"
    "3 1 2 3\n"
    "3 1 2 4\n";

// kTetra with its (1-based) line `line` replaced by `content`.
std::string tetra_with(int line, const std::string& content) {
  std::istringstream in(kTetra);
  std::string text, current;
  for (int number = 1; std::getline(in, current); ++number) {
    text += (number == line ? content : current) + "\n";
  }
  return text;
}

BoneMesh cube_mesh() {
  return parse_bone_file(kNormCube, "cube.asc");
}

// A mesh with numbers that are hard to write exactly (for the round trips).
BoneMesh awkward_mesh(bool with_normals) {
  BoneMesh mesh;
  mesh.vertices = {{0.1, 1.0 / 3.0, -0.0},
                   {1e-300, -1e300, 2.5},
                   {-7.0, 0.30000000000000004, 123456789.125},
                   {std::nextafter(1.0, 2.0), -1.0 / 7.0, 5e-324}};
  if (with_normals) {
    mesh.normals = {
        {0.0, 0.0, 1.0}, {0.6, 0.8, 0.0}, {-1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}, {0.0, -1.0, 0.0}};
  }
  mesh.polygons = {{0, 1, 2}, {0, 2, 3, 1}, {3, 2, 1}};
  return mesh;
}

std::string written(const BoneMesh& mesh, BoneFileFormat format) {
  std::ostringstream out;
  write_bone_file(mesh, format, out);
  return out.str();
}

// The what() of the ParseError that parsing `text` throws ("" if none).
std::string parse_error(const std::string& text, const std::string& file = "bone.asc") {
  try {
    parse_bone_file(text, file);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

// Checks that parsing fails at `location` ("file:line" or "file:line:col") with a message that
// contains `message`.
void expect_error(const std::string& text, const std::string& location,
                  const std::string& message) {
  const std::string what = parse_error(text);
  EXPECT_EQ(what.rfind(location + ": error: ", 0), 0u) << "got: " << what;
  EXPECT_NE(what.find(message), std::string::npos) << "got: " << what;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A fresh directory per test, removed afterwards.
class BoneFileOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() /
           ("reconsim_bone_file_test_" + std::to_string(random()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Reading valid files

TEST(BoneFileRead, AppendixCExample) {
  const BoneMesh mesh = parse_bone_file(kAppendixC, "r_femur.dat");
  ASSERT_EQ(mesh.vertices.size(), 14u);
  ASSERT_EQ(mesh.polygons.size(), 5u);
  EXPECT_TRUE(mesh.normals.empty());
  EXPECT_EQ(mesh.vertices[0], Eigen::Vector3d(0.0101, 0.0443, -0.0139));
  EXPECT_EQ(mesh.vertices[4], Eigen::Vector3d(0.0069, 0.0087, -0.0095));
  EXPECT_EQ(mesh.vertices[13], Eigen::Vector3d(0.0080, 0.0000, -0.0020));
  // "The first polygon ... has three vertices, which are the first three vertices."
  EXPECT_EQ(mesh.polygons[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(mesh.polygons[2], (std::vector<int>{2, 3, 6, 7}));
  EXPECT_EQ(mesh.polygons[4], (std::vector<int>{4, 5, 13, 12}));
}

TEST(BoneFileRead, NormAsciiCube) {
  const BoneMesh mesh = cube_mesh();
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.normals.size(), 8u);
  ASSERT_EQ(mesh.polygons.size(), 6u);
  EXPECT_EQ(mesh.vertices[6], Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(mesh.normals[6], Eigen::Vector3d(0.57735, 0.57735, 0.57735));
  EXPECT_EQ(mesh.polygons[0], (std::vector<int>{0, 3, 2, 1}));  // 0-based as written
  EXPECT_EQ(mesh.polygons[5], (std::vector<int>{0, 4, 7, 3}));
}

TEST(BoneFileRead, LineEndingsByteOrderMarkAndSpacing) {
  const BoneMesh expected = parse_bone_file(kTetra, "t");
  std::string crlf, cr;
  for (const char* c = kTetra; *c; ++c) {
    crlf += *c == '\n' ? std::string("\r\n") : std::string(1, *c);
    cr += *c == '\n' ? '\r' : *c;
  }
  EXPECT_EQ(parse_bone_file(crlf, "t"), expected);
  EXPECT_EQ(parse_bone_file(cr, "t"), expected);
  EXPECT_EQ(parse_bone_file("\xEF\xBB\xBF" + std::string(kTetra), "t"), expected);
  EXPECT_EQ(parse_bone_file("  4\t2  \n\n0 0 0\n+1 0 0\n0 1.0 0\n0 0 1e0\n3 1 2 3\n3 1 2 4", "t"),
            expected);  // no final line end
  // Line numbers count CRLF as one line end.
  std::string bad = crlf;
  bad.replace(bad.find("0.000 1.000"), 11, "0.000 x");
  const std::string what = parse_error(bad, "crlf.asc");
  EXPECT_EQ(what.rfind("crlf.asc:4:7: error:", 0), 0u) << what;
}

TEST(BoneFileRead, EmptyMeshIsValid) {
  const BoneMesh mesh = parse_bone_file("0 0\n", "empty_mesh.asc");
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_TRUE(mesh.polygons.empty());
  const BoneMesh norm = parse_bone_file("NORM_ASCII\n0 0\n0 0 0 0 0 0\n", "empty_mesh.asc");
  EXPECT_TRUE(norm.vertices.empty());
}

// ---------------------------------------------------------------------------------------------
// Writing

TEST(BoneFileWrite, RoundTripAscii1990) {
  const BoneMesh mesh = awkward_mesh(false);
  const std::string text = written(mesh, BoneFileFormat::Ascii1990);
  EXPECT_EQ(parse_bone_file(text, "rt.asc"), mesh);
  const BoneMesh appendix = parse_bone_file(kAppendixC, "r_femur.dat");
  EXPECT_EQ(parse_bone_file(written(appendix, BoneFileFormat::Ascii1990), "rt.asc"), appendix);
}

TEST(BoneFileWrite, RoundTripNormAscii) {
  const BoneMesh mesh = awkward_mesh(true);
  const std::string text = written(mesh, BoneFileFormat::NormAscii);
  EXPECT_EQ(parse_bone_file(text, "rt.asc"), mesh);
  EXPECT_EQ(parse_bone_file(written(cube_mesh(), BoneFileFormat::NormAscii), "rt.asc"),
            cube_mesh());
}

TEST(BoneFileWrite, ExactBytes) {
  BoneMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1.5, 0, 0}, {0, 0.1, -2}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.polygons = {{0, 1, 2}};
  EXPECT_EQ(written(mesh, BoneFileFormat::Ascii1990),
            "3 1\n"
            "0 0 0\n"
            "1.5 0 0\n"
            "0 0.1 -2\n"
            "3 1 2 3\n");
  EXPECT_EQ(written(mesh, BoneFileFormat::NormAscii),
            "NORM_ASCII\n"
            "3 1\n"
            "0 1.5 0 0.1 -2 0\n"
            "0 0 0 0 0 1\n"
            "1.5 0 0 0 0 1\n"
            "0 0.1 -2 0 0 1\n"
            "3 0 1 2\n");
}

TEST(BoneFileWrite, IdenticalBytesWhenWrittenTwice) {
  for (BoneFileFormat format : {BoneFileFormat::Ascii1990, BoneFileFormat::NormAscii}) {
    const BoneMesh mesh = awkward_mesh(true);
    const std::string first = written(mesh, format);
    EXPECT_EQ(written(mesh, format), first);
    // And reading back then writing again reproduces the bytes.
    EXPECT_EQ(written(parse_bone_file(first, "again.asc"), format), first);
  }
}

TEST(BoneFileWrite, NormAsciiComputesNormalsWhenMissing) {
  BoneMesh mesh = cube_mesh();
  mesh.normals.clear();
  const BoneMesh back = parse_bone_file(written(mesh, BoneFileFormat::NormAscii), "n.asc");
  ASSERT_EQ(back.normals.size(), 8u);
  const Eigen::Vector3d center(0.5, 0.5, 0.5);
  for (std::size_t v = 0; v < 8; ++v) {
    const Eigen::Vector3d outward = (back.vertices[v] - center).normalized();
    EXPECT_NEAR((back.normals[v] - outward).norm(), 0.0, 1e-12) << v;
  }
}

TEST(BoneFileWrite, RejectsMeshesThatCannotBeWritten) {
  BoneMesh mesh = awkward_mesh(true);
  mesh.polygons.push_back({0, 1});
  EXPECT_THROW(written(mesh, BoneFileFormat::Ascii1990), std::invalid_argument);
  mesh = awkward_mesh(true);
  mesh.polygons.push_back({0, 1, 4});
  EXPECT_THROW(written(mesh, BoneFileFormat::NormAscii), std::invalid_argument);
  mesh = awkward_mesh(true);
  mesh.polygons.push_back({0, -1, 2});
  EXPECT_THROW(written(mesh, BoneFileFormat::NormAscii), std::invalid_argument);
  mesh = awkward_mesh(true);
  mesh.normals.pop_back();
  EXPECT_THROW(written(mesh, BoneFileFormat::NormAscii), std::invalid_argument);
  mesh = awkward_mesh(false);
  mesh.vertices[1].y() = std::numeric_limits<double>::quiet_NaN();
  std::ostringstream out;
  EXPECT_THROW(write_bone_file(mesh, BoneFileFormat::Ascii1990, out), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());  // nothing half-written
}

// ---------------------------------------------------------------------------------------------
// Files on disk

TEST_F(BoneFileOnDisk, WriteThenReadDetectsFormat) {
  const fs::path ascii = dir_ / "tetra.asc";
  const fs::path norm = dir_ / "cube.asc";
  write_bone_file(parse_bone_file(kTetra, "t"), BoneFileFormat::Ascii1990, ascii.string());
  write_bone_file(cube_mesh(), BoneFileFormat::NormAscii, norm.string());
  EXPECT_EQ(read_bone_file(ascii.string()), parse_bone_file(kTetra, "t"));
  EXPECT_EQ(read_bone_file(norm.string()), cube_mesh());
  EXPECT_EQ(read_text(ascii), written(parse_bone_file(kTetra, "t"), BoneFileFormat::Ascii1990));
  EXPECT_EQ(read_text(ascii), "4 2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 2 4\n");
  EXPECT_FALSE(test::temporary_left_for(ascii));
}

TEST_F(BoneFileOnDisk, OverwriteReplacesTheFile) {
  const fs::path path = dir_ / "bone.asc";
  write_text(path, "old content");
  write_bone_file(cube_mesh(), BoneFileFormat::NormAscii, path.string());
  EXPECT_EQ(read_bone_file(path.string()), cube_mesh());
  EXPECT_FALSE(test::temporary_left_for(path));
}

TEST_F(BoneFileOnDisk, FailedWriteKeepsExistingFile) {
  const fs::path path = dir_ / "bone.asc";
  write_text(path, kTetra);

  // An invalid mesh fails before anything is written.
  BoneMesh bad = cube_mesh();
  bad.polygons[0][0] = 99;
  EXPECT_THROW(write_bone_file(bad, BoneFileFormat::NormAscii, path.string()),
               std::invalid_argument);
  EXPECT_EQ(read_text(path), kTetra);
  EXPECT_FALSE(test::temporary_left_for(path));

  // A directory that does not exist.
  EXPECT_THROW(write_bone_file(cube_mesh(), BoneFileFormat::NormAscii,
                               (dir_ / "missing" / "bone.asc").string()),
               std::runtime_error);
  EXPECT_EQ(read_text(path), kTetra);
}

TEST_F(BoneFileOnDisk, FailedRenameLeavesNoTemporary) {
  // The target is a non-empty directory: the rename fails, the directory and its content survive.
  const fs::path target = dir_ / "target";
  fs::create_directory(target);
  write_text(target / "keep.txt", "keep");
  EXPECT_THROW(write_bone_file(cube_mesh(), BoneFileFormat::NormAscii, target.string()),
               std::runtime_error);
  EXPECT_EQ(read_text(target / "keep.txt"), "keep");
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "target") << "left behind: " << entry.path();
  }
}

TEST_F(BoneFileOnDisk, AUsersDotTmpFileIsNeverTouched) {
  const fs::path path = dir_ / "bone.asc";
  write_text(dir_ / "bone.asc.tmp", "mine");
  write_bone_file(cube_mesh(), BoneFileFormat::NormAscii, path.string());
  EXPECT_EQ(read_bone_file(path.string()), cube_mesh());
  EXPECT_EQ(read_text(dir_ / "bone.asc.tmp"), "mine");
}

TEST_F(BoneFileOnDisk, ReadErrorsNameTheFile) {
  const fs::path missing = dir_ / "missing.asc";
  try {
    read_bone_file(missing.string());
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, missing.string());
    EXPECT_EQ(e.where().line, 0);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_bone_file(dir_.string()), ParseError);

  const fs::path broken = dir_ / "broken.asc";
  write_text(broken, tetra_with(3, "1.000 0.000"));
  try {
    read_bone_file(broken.string());
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, broken.string());
    EXPECT_EQ(e.where().line, 3);
  }
}

// ---------------------------------------------------------------------------------------------
// Errors: each names the file and the 1-based line (and column when it is one token).

TEST(BoneFileErrors, EmptyOrNotABoneFile) {
  expect_error("", "bone.asc:1", "the bone file is empty");
  expect_error("\n\n  \n(only a remark)\n", "bone.asc:4", "the bone file is empty");
  expect_error("solid cube\nfacet normal 0 0 1\n", "bone.asc:1:1", "not a SIMM bone file");
  expect_error("norm_ascii\n8 6\n", "bone.asc:1:1", "not a SIMM bone file");
}

TEST(BoneFileErrors, BinaryJunk) {
  const std::string elf_header = std::string("\x7f") + "ELF" + std::string("\x02\x01\x01\x00", 4);
  expect_error(elf_header, "bone.asc:1:1", "binary data (byte 0x7F)");
  expect_error(std::string("4 2\n0 0 0\n1 0\x00 0\n", 17), "bone.asc:3:4",
               "binary data (byte 0x00)");
  std::string junk;
  std::mt19937 random(7);
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>(random() & 0xFF);
  EXPECT_NE(parse_error(junk), "");
}

TEST(BoneFileErrors, BadNumbers) {
  expect_error(tetra_with(4, "0.000 abc 0.000"), "bone.asc:4:7",
               "vertex 3: expected a number, found 'abc'");
  expect_error(tetra_with(3, "1.000 0.000 nan"), "bone.asc:3:13", "'nan' is not a finite number");
  expect_error(tetra_with(5, "-inf 0.000 1.000"), "bone.asc:5:1", "not a finite number");
  expect_error(tetra_with(5, "0.000 0.000 1e999"), "bone.asc:5:13", "out of the range");
  expect_error(tetra_with(5, "0.000 0.000 1.0.0"), "bone.asc:5:13", "expected a number");
  expect_error(tetra_with(7, "3 1 2.5 4"), "bone.asc:7:5",
               "polygon 2 vertex index: expected a whole number, found '2.5'");
  expect_error(tetra_with(1, "4 x"), "bone.asc:1:3",
               "the number of polygons: expected a whole number");
  expect_error("NORM_ASCII\n1 0\n0 0 0 0 0 0\n0 0 0 0 0 zz\n", "bone.asc:4:11", "vertex 1");
  expect_error("NORM_ASCII\n1 0\n0 0 0 0 0 nan\n0 0 0 0 0 1\n", "bone.asc:3:11", "bounding box");
}

TEST(BoneFileErrors, WrongNumberOfValuesOnALine) {
  expect_error(tetra_with(3, "1.000 0.000"), "bone.asc:3:1",
               "vertex 2: expected 3 numbers (x y z), found 2");
  expect_error(tetra_with(3, "1.000 0.000 0.000 7"), "bone.asc:3:19", "found 4");
  expect_error(tetra_with(1, "4 2 9"), "bone.asc:1:5", "expected 2 numbers");
  expect_error(tetra_with(1, "4"), "bone.asc:1:1", "expected 2 numbers");
  expect_error("NORM_ASCII 8 6\n", "bone.asc:1:12", "after NORM_ASCII");
  expect_error("NORM_ASCII\n", "bone.asc:1", "ends before the vertex and polygon counts");
  expect_error("NORM_ASCII\n1 0\n", "bone.asc:2", "ends before the bounding box");
  expect_error("NORM_ASCII\n1 0\n0 1 0 1 0\n0 0 0 0 0 1\n", "bone.asc:3:1",
               "expected the bounding box as 6 numbers");
  expect_error("NORM_ASCII\n1 0\n0 0 0 0 0 0\n0.000 0.000 0.000\n", "bone.asc:4:1",
               "expected 6 numbers (x y z nx ny nz), found 3");
  expect_error(tetra_with(6, "4 1 2 3"), "bone.asc:6:1",
               "polygon 1 declares 4 vertices but lists 3");
  expect_error(tetra_with(6, "3 1 2 3 4"), "bone.asc:6:9",
               "polygon 1 declares 3 vertices but lists 4");
  expect_error(tetra_with(7, "1000000000000 1 2 4"), "bone.asc:7:1",
               "declares 1000000000000 vertices but lists 3");
}

TEST(BoneFileErrors, TruncatedFile) {
  // Vertices missing. The records are long enough that the counts could fit the file's size, so
  // it is the end of the file that reports the problem.
  const std::string long_zero = "0.000000000000000000000000000000";
  std::string text = "4 2\n";
  for (int i = 0; i < 3; ++i) text += long_zero + " " + long_zero + " " + long_zero + "\n";
  expect_error(text, "bone.asc:4", "the file ends after 3 of 4 vertices");
  expect_error(text, "bone.asc:4", "line 1 declares 4 vertices and 2 polygons");
  // Polygons missing.
  text = "4 2\n";
  for (int i = 0; i < 4; ++i) text += long_zero + " " + long_zero + " " + long_zero + "\n";
  text += "3 1 2 3\n";
  expect_error(text, "bone.asc:6", "the file ends after 1 of 2 polygons");
  // A vertex count one too large with the shortest records: the first polygon is read as a
  // vertex, and the message says so.
  expect_error("NORM_ASCII\n4 1\n0 1 0 1 0 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n",
               "bone.asc:7:1",
               "vertex 4: expected 6 numbers (x y z nx ny nz), found 4; it looks like a polygon: "
               "does the file have fewer than the 4 vertices declared on line 2?");
  // Every prefix of a valid file is either valid or a ParseError.
  const std::string cube = kNormCube;
  for (std::size_t length = 0; length < cube.size(); ++length) {
    try {
      parse_bone_file(cube.substr(0, length), "prefix.asc");
    } catch (const ParseError&) {
    }
  }
}

TEST(BoneFileErrors, PolygonProblems) {
  expect_error(tetra_with(7, "2 1 2"), "bone.asc:7:1",
               "polygon 2 has 2 vertices; a polygon needs at least 3");
  expect_error(tetra_with(7, "-3 1 2 3"), "bone.asc:7:1", "needs at least 3");
  // 1-based indices in the 1990 format: 0 and 5 are out of range for 4 vertices.
  expect_error(tetra_with(6, "3 0 1 2"), "bone.asc:6:3",
               "polygon 1: vertex index 0 is out of range (1 to 4)");
  expect_error(tetra_with(7, "3 1 2 5"), "bone.asc:7:7", "vertex index 5 is out of range (1 to 4)");
  expect_error(tetra_with(7, "3 1 -2 4"), "bone.asc:7:5", "vertex index -2 is out of range");
  // 0-based in NORM_ASCII: 8 is out of range for 8 vertices.
  std::string cube = kNormCube;
  cube.replace(cube.find("4 0 4 7 3"), 9, "4 0 4 8 3");
  expect_error(cube, "bone.asc:17:7", "vertex index 8 is out of range (0 to 7)");
  expect_error("0 1\n3 1 2 3\n", "bone.asc:2:3", "the file has no vertices");
  expect_error(tetra_with(7, "3 1 2 -99999999999999999999"), "bone.asc:7:7", "too large");
}

TEST(BoneFileErrors, BadCounts) {
  expect_error("-4 2\n", "bone.asc:1:1", "the number of vertices must not be negative");
  expect_error("4 -2\n", "bone.asc:1:3", "the number of polygons must not be negative");
  expect_error("2000000000 5\n0 0 0\n", "bone.asc:1",
               "declares 2000000000 vertices and 5 polygons, more than the rest of the file "
               "(6 bytes) could hold");
  expect_error("1000000000000 5\n0 0 0\n", "bone.asc:1:1", "too many vertices");
  expect_error("3 1000000000000000000\n0 0 0\n0 0 0\n0 0 0\n3 1 2 3\n", "bone.asc:1", "could hold");
  expect_error("NORM_ASCII\n99999999999 0\n0 0 0 0 0 0\n", "bone.asc:2:1", "too many vertices");
  expect_error("4 99999999999999999999\n", "bone.asc:1:3", "too large");
}

TEST(BoneFileErrors, TrailingGarbage) {
  expect_error(std::string(kTetra) + "3 1 3 4\n", "bone.asc:8:1",
               "unexpected '3' after the last polygon (line 1 declares 4 vertices and 2 polygons)");
  expect_error(std::string(kTetra) + "\n\n   end\n", "bone.asc:10:4", "unexpected 'end'");
  // Trailing remarks and blank lines are fine.
  EXPECT_EQ(parse_error(std::string(kTetra) + "\n(end of file)\n\n"), "");
}

TEST(BoneFileErrors, Remarks) {
  expect_error("4 2 (number of vertices\n", "bone.asc:1:5", "not closed");
  expect_error(tetra_with(3, "1.000 0.000 0.000)"), "bone.asc:3:13",
               "expected a number, found '0.000)'");
  // A remark between numbers is fine.
  EXPECT_EQ(parse_bone_file(tetra_with(1, "4 (vertices) 2 (polygons)") + "(more remarks)\n", "t"),
            parse_bone_file(kTetra, "t"));
  EXPECT_EQ(parse_bone_file(tetra_with(7, "3 1 (a remark) 2 4"), "t"),
            parse_bone_file(kTetra, "t"));
}

TEST(BoneFileErrors, LongJunkTokenIsShortenedInMessage) {
  const std::string junk(100000, 'x');
  const std::string what = parse_error(tetra_with(2, "0 0 " + junk));
  EXPECT_LT(what.size(), 200u) << what;
  EXPECT_NE(what.find("bone.asc:2:5"), std::string::npos) << what;
}

// Random damage to valid files never crashes and only ever throws ParseError (run under ASan).
TEST(BoneFileErrors, RandomMutationsOnlyThrowParseError) {
  const std::string sources[] = {kAppendixC, kNormCube, kTetra};
  const char alphabet[] = "0123456789 .-+e\n\r()xNORM_ASCII\t";
  std::mt19937 random(12345);
  int parsed = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text = sources[round % 3];
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 4) {
        case 0:
          text[at] = alphabet[random() % (sizeof(alphabet) - 1)];
          break;
        case 1:
          text.erase(at, 1 + random() % 8);
          break;
        case 2:
          text.insert(at, 1, alphabet[random() % (sizeof(alphabet) - 1)]);
          break;
        default:
          text[at] = static_cast<char>(random() & 0xFF);
          break;
      }
    }
    try {
      const BoneMesh mesh = parse_bone_file(text, "fuzz.asc");
      ++parsed;
      for (const auto& polygon : mesh.polygons) {
        for (int index : polygon) {
          ASSERT_GE(index, 0);
          ASSERT_LT(index, static_cast<int>(mesh.vertices.size()));
        }
      }
    } catch (const ParseError&) {
    }
  }
  EXPECT_GT(parsed, 0);  // some edits (e.g. inside remarks or spacing) leave a valid file
}

}  // namespace
}  // namespace reconsim
