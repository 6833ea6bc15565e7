// The surrogate bones of the shipped model: the committed files are the generator's output,
// every surface is a clean closed solid, and the bones sit where the model's joints and
// muscles say they are.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "MeshMeasures.h"
#include "SurrogateFixture.h"
#include "reconsim/geometry/BoneRecipes.h"
#include "reconsim/geometry/MeshTopology.h"
#include "reconsim/geometry/SegmentLandmarks.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using test::surrogate;
using test::surrogate_bones;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(SurrogateBones, CommittedFilesAreExactlyWhatTheGeneratorWrites) {
  const fs::path dir = test::fresh_test_dir("geometry_regenerate");
  const std::vector<std::string> written =
      write_surrogate_bones(surrogate_bones(), dir.string(), false);
  ASSERT_EQ(written.size(), 9u);
  for (const std::string& path : written) {
    const fs::path committed = fs::path(test::committed_bone_dir()) / fs::path(path).filename();
    ASSERT_TRUE(fs::exists(committed)) << committed << " is missing";
    EXPECT_TRUE(read_bytes(path) == read_bytes(committed))
        << committed << " differs from what the generator writes now; regenerate with "
        << "reconsim_make_bones --force " << test::committed_bone_dir();
  }
  fs::remove_all(dir);
}

TEST(SurrogateBones, EachOfTheModelsBoneFilesIsMadeInItsSegmentsFrame) {
  // The model names these 9 files (bones/<name>); the generator makes each in the frame of the
  // segment that names it.
  std::map<std::string, std::string> named;
  for (const Segment& segment : test::shipped_model().segments) {
    for (const std::string& file : segment.bone_files) {
      named[fs::path(file).filename().string()] = segment.name;
    }
  }
  ASSERT_EQ(test::committed_bones().size(), named.size());
  for (const SurrogateBone& bone : test::committed_bones()) {
    ASSERT_EQ(named.count(bone.name), 1u) << bone.name;
    EXPECT_EQ(named[bone.name], bone.segment) << bone.name;
  }
}

TEST(SurrogateBones, TheShippedModelFindsEveryBoneFile) {
  const LoadedModel loaded = load_model(test::shipped_joint_file());
  for (const std::string& warning : loaded.warnings) {
    EXPECT_EQ(warning.find("bone file"), std::string::npos) << warning;
  }
  for (const Segment& segment : loaded.model.segments) {
    for (const std::string& file : segment.bone_files) {
      const std::string path = find_bone_file(test::shipped_model_dir(), "", file);
      ASSERT_FALSE(path.empty()) << file;
      EXPECT_EQ(fs::path(path).extension(), ".asc");
      EXPECT_FALSE(read_bone_file(path).normals.empty()) << path;
    }
  }
}

TEST(SurrogateBones, EachSurfaceIsClosedManifoldAndFacesOutward) {
  for (const SurrogateBone& bone : test::committed_bones()) {
    SCOPED_TRACE(bone.name);
    const MeshTopology t = analyze_topology(bone.mesh);
    EXPECT_TRUE(t.closed_and_oriented()) << t.summary();
    EXPECT_EQ(t.boundary_edges, 0u);
    EXPECT_EQ(t.non_manifold_edges, 0u);
    EXPECT_EQ(t.degenerate_triangles, 0u);
    EXPECT_EQ(t.unused_vertices, 0u);
    EXPECT_EQ(t.components, 1u) << t.summary();
    EXPECT_GT(t.volume, 0.0) << "the triangles face inward";
    // The hemipelvis has one hole (the obturator foramen); every other bone is a sphere.
    EXPECT_EQ(t.euler_characteristic, bone.name == "r_pelvis" ? 0 : 2) << t.summary();
    // Vertex normals: unit length and on the outer side of the faces around them.
    ASSERT_EQ(bone.mesh.normals.size(), bone.mesh.vertices.size());
    std::vector<Eigen::Vector3d> face_sum(bone.mesh.vertices.size(), Eigen::Vector3d::Zero());
    for (const std::vector<int>& p : bone.mesh.polygons) {
      const Eigen::Vector3d n = (bone.mesh.vertices[p[1]] - bone.mesh.vertices[p[0]])
                                    .cross(bone.mesh.vertices[p[2]] - bone.mesh.vertices[p[0]]);
      for (int v : p) face_sum[v] += n;
    }
    int inward = 0;
    for (std::size_t v = 0; v < bone.mesh.normals.size(); ++v) {
      EXPECT_NEAR(bone.mesh.normals[v].norm(), 1.0, 1e-3) << "vertex " << v;
      if (bone.mesh.normals[v].dot(face_sum[v]) <= 0.0) ++inward;
    }
    EXPECT_EQ(inward, 0) << "vertex normals against their faces";
  }
}

TEST(SurrogateBones, FilesAreSmallNormAsciiWithNormalsAndReadBackEqual) {
  for (const SurrogateBone& bone : test::committed_bones()) {
    SCOPED_TRACE(bone.name);
    std::ostringstream text;
    write_bone_file(bone.mesh, BoneFileFormat::NormAscii, text);
    EXPECT_LT(text.str().size(), 512u * 1024u) << "keep bone files well under 1 MiB";
    EXPECT_EQ(text.str().rfind("NORM_ASCII\n", 0), 0u);
    EXPECT_GE(bone.mesh.polygons.size(), 1000u);
    EXPECT_LE(bone.mesh.polygons.size(), 6000u);
    EXPECT_EQ(parse_bone_file(text.str(), bone.name), bone.mesh);
    std::cout << "  " << bone.name << ": " << bone.mesh.vertices.size() << " vertices, "
              << bone.mesh.polygons.size() << " triangles, " << text.str().size() << " bytes\n";
  }
}

// Each joint centre, in the frame of the bone it belongs to, lies inside that bone or within
// the stated distance of its surface.
struct JointCheck {
  const char* bone;
  const char* other_segment;  // the joint between the bone's segment and this one
  double tolerance;           // metres
  const char* why;
};

TEST(SurrogateBones, JointCentresLieInOrOnTheirBones) {
  const JointCheck checks[] = {
      // The hip centre is the centre of the femoral head, inside the femur, and of the
      // acetabular socket, a hollow of the pelvis 2.45 cm in radius (head plus cartilage).
      {"r_femur", "pelvis", 0.0, "the femoral head's centre is inside the femur"},
      {"r_pelvis", "femur", 0.027, "the socket's radius plus 2.5 mm"},
      // The tibial frame's origin is the midpoint of the femoral epicondyles: inside the femur.
      {"r_femur", "tibia", 0.0, "the epicondyles' midpoint is inside the distal femur"},
      // The ankle centre (talus origin, between the malleoli's tips) is inside the talus; the
      // tibia's plafond and the medial malleolus are within 1 cm of it.
      {"r_talus", "tibia", 0.0, "the talus origin is inside the talus"},
      {"r_tibia", "talus", 0.01, "the plafond and malleolus are within 1 cm of the ankle centre"},
      {"r_fibula", "talus", 0.03, "the lateral malleolus is ~3 cm lateral of the ankle centre"},
      // Frame origins defined as points on a bone's surface: 2 mm, the smoothing's reach.
      {"r_pat", "tibia", 0.002, "the patella's origin is its distal tip"},
      {"r_foot", "talus", 0.002, "the calcaneal origin is a point on the heel's surface"},
      // The MTP joint centre is the centre of the 2nd metatarsal's head and the axis through the
      // bases of the phalanges: inside the foot, within 2 mm of the toes.
      {"r_foot", "toes", 0.0, "the MTP centre is inside the 2nd metatarsal head"},
      {"r_bofoot", "calcn", 0.002, "the phalanges' bases enclose the MTP axis"},
  };
  for (const JointCheck& c : checks) {
    const SurrogateBone& bone = surrogate(c.bone);
    const SegmentLandmarks landmarks = segment_landmarks(test::shipped_model(), bone.segment);
    const Eigen::Vector3d centre = landmarks.joint_with(c.other_segment).position;
    const double d = test::distance_to_solid(bone.mesh, centre);
    EXPECT_LE(d, c.tolerance) << c.bone << ", joint with " << c.other_segment << ": " << c.why;
    std::cout << "  " << c.bone << " / joint with " << c.other_segment << ": " << d * 1000
              << " mm (tolerance " << c.tolerance * 1000 << " mm)\n";
  }
}

TEST(SurrogateBones, MuscleAttachmentsLieOnOrNearTheirSegmentsBones) {
  // Muscle points are on the bone's surface (origins, insertions) or on tendons passing close
  // over it (via points), which lie a tendon's radius or a few mm of soft tissue away. Within
  // 1.5 cm of the segment's bones: at least 85% of each segment's points, and at least 85% of
  // those the generator assigns to each bone of a two-bone segment.
  constexpr double kNear = 0.015;
  constexpr double kFraction = 0.85;
  for (const std::string segment : {"pelvis", "femur", "tibia", "patella", "calcn", "toes"}) {
    const SegmentLandmarks landmarks = segment_landmarks(test::shipped_model(), segment);
    std::map<std::string, std::pair<int, int>> per_bone;  // near, all
    int near = 0;
    for (const AttachmentPoint& a : landmarks.attachments) {
      double nearest = 1e9;
      for (const SurrogateBone& bone : test::committed_bones()) {
        if (bone.segment == segment) {
          nearest = std::min(nearest, test::distance_to_solid(bone.mesh, a.position));
        }
      }
      const std::string own = bone_of_attachment(landmarks, a.position);
      const double to_own = test::distance_to_solid(surrogate(own).mesh, a.position);
      per_bone[own].second += 1;
      if (to_own <= kNear) per_bone[own].first += 1;
      if (nearest <= kNear) ++near;
      if (nearest > kNear) {
        std::cout << "  far: " << a.muscle << " point " << a.index_on_segment + 1 << " on "
                  << segment << ": " << nearest * 1000 << " mm\n";
      }
    }
    const int all = static_cast<int>(landmarks.attachments.size());
    ASSERT_GT(all, 0) << segment;
    EXPECT_GE(near, kFraction * all) << segment << ": " << near << " of " << all;
    std::cout << "  " << segment << ": " << near << " of " << all << " points within 15 mm\n";
    for (const auto& [bone, counts] : per_bone) {
      EXPECT_GE(counts.first, kFraction * counts.second) << bone;
      std::cout << "    " << bone << ": " << counts.first << " of " << counts.second << "\n";
    }
  }
}

TEST(SurrogateBones, DimensionsAreAnatomical) {
  // Adult ranges (Delp's model is of a 1.8 m male): femur 40-50 cm long; tibia 33-43 cm;
  // fibula about as long as the tibia; hemipelvis 18-25 cm high, 11-16 cm deep; sacrum 9-14 cm
  // wide ... as checked below, in metres.
  struct Range {
    const char* bone;
    int axis;  // 0 x (anterior), 1 y (superior), 2 z (lateral)
    double low;
    double high;
    const char* what;
  };
  const Range ranges[] = {
      {"r_femur", 1, 0.40, 0.50, "femur length"},
      {"r_femur", 2, 0.075, 0.11, "femur width (condyles, trochanter)"},
      {"r_tibia", 1, 0.33, 0.43, "tibia length"},
      {"r_tibia", 2, 0.06, 0.085, "tibial plateau width"},
      {"r_fibula", 1, 0.33, 0.42, "fibula length"},
      {"r_pelvis", 1, 0.18, 0.25, "hemipelvis height"},
      {"r_pelvis", 0, 0.11, 0.17, "hemipelvis depth"},
      {"sacrum", 2, 0.08, 0.12, "sacrum width"},
      {"sacrum", 1, 0.09, 0.14, "sacrum height"},
      {"r_pat", 1, 0.04, 0.06, "patella height"},
      {"r_pat", 2, 0.04, 0.055, "patella width"},
      {"r_talus", 0, 0.04, 0.065, "talus length"},
      {"r_foot", 0, 0.17, 0.22, "calcaneus to metatarsal heads"},
      {"r_bofoot", 0, 0.06, 0.12, "toes, front to back"},
  };
  for (const Range& r : ranges) {
    const double size = test::bounding_box(surrogate(r.bone).mesh).size()[r.axis];
    EXPECT_GE(size, r.low) << r.what;
    EXPECT_LE(size, r.high) << r.what;
    std::cout << "  " << r.what << ": " << size * 100 << " cm\n";
  }
  // Pelvic width: twice the hemipelvis' reach from the midline (the frame's z = 0).
  const double width = 2.0 * test::bounding_box(surrogate("r_pelvis").mesh).high.z();
  EXPECT_GE(width, 0.22);
  EXPECT_LE(width, 0.30);
  std::cout << "  pelvis width: " << width * 100 << " cm\n";
}

}  // namespace
}  // namespace reconsim
