// Wrap surfaces as drawn: each shape's mesh lies on the exact surface, and in an
// image of a model built here (one object of each shape, turned and moved in its
// segment) the surfaces' colour is where each shape is and not beside it, goes with
// its segment when that is hidden, and the muscle's line is what
// muscle_path_polyline() says.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>
#include <cmath>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/Scene.h"
#include "reconsim/render/WrapGeometry.h"
#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

WrapObject object(const char* name, WrapShape shape, int segment, const Eigen::Vector3d& at,
                  const Eigen::Vector3d& rotation = Eigen::Vector3d::Zero()) {
  WrapObject w;
  w.name = name;
  w.shape = shape;
  w.segment = segment;
  w.translation = at;
  w.xyz_body_rotation = rotation;
  return w;
}

// The signed distance-like residual of a point to the object's exact surface.
double surface_residual(const WrapObject& w, const Eigen::Vector3d& x) {
  switch (w.shape) {
    case WrapShape::Sphere: return x.norm() - w.radius;
    case WrapShape::Cylinder: {
      const double side = std::hypot(x.x(), x.y()) - w.radius;
      const double cap = std::abs(x.z()) - 0.5 * w.length;
      // On the side (within the length) or on a cap (within the radius).
      if (std::abs(side) < 1e-12) return std::max(0.0, cap);
      if (std::abs(cap) < 1e-12) return std::max(0.0, side);
      return std::min(std::abs(side), std::abs(cap)) + 1.0;
    }
    case WrapShape::Ellipsoid: return x.cwiseQuotient(w.dimensions).norm() - 1.0;
    case WrapShape::Torus:
      return std::hypot(std::hypot(x.x(), x.y()) - w.outer_radius, x.z()) - w.inner_radius;
  }
  return 1.0;
}

TEST(WrapSurface, EveryVertexLiesOnTheShapeAndItsNormalPointsOut) {
  std::vector<WrapObject> shapes;
  shapes.push_back(object("s", WrapShape::Sphere, 0, {0, 0, 0}));
  shapes.back().radius = 0.03;
  shapes.push_back(object("c", WrapShape::Cylinder, 0, {0, 0, 0}));
  shapes.back().radius = 0.016;
  shapes.back().length = 0.05;
  shapes.push_back(object("e", WrapShape::Ellipsoid, 0, {0, 0, 0}));
  shapes.back().dimensions = {0.035, 0.02, 0.012};
  shapes.push_back(object("t", WrapShape::Torus, 0, {0, 0, 0}));
  shapes.back().outer_radius = 0.05;
  shapes.back().inner_radius = 0.012;
  for (const WrapObject& w : shapes) {
    SCOPED_TRACE(to_string(w.shape));
    vtkSmartPointer<vtkPolyData> mesh = render::wrap_surface(w, 24);
    ASSERT_GE(mesh->GetNumberOfPoints(), 4 * 24);
    ASSERT_GE(mesh->GetNumberOfPolys(), 4 * 24);
    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    ASSERT_NE(normals, nullptr);
    double extent[3] = {0, 0, 0};
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
      Eigen::Vector3d x;
      mesh->GetPoint(i, x.data());
      EXPECT_NEAR(surface_residual(w, x), 0.0, 1e-12) << x.transpose();
      Eigen::Vector3d n;
      normals->GetTuple(i, n.data());
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      // Outward: a small step along the normal leaves the solid.
      const Eigen::Vector3d out = x + 1e-4 * n;
      const double r = surface_residual(w, out);
      // (The cylinder's residual is zero on the side's and the caps' planes.)
      if (w.shape != WrapShape::Cylinder) {
        EXPECT_GT(r, 0.0) << x.transpose();
      }
      for (int a = 0; a < 3; ++a) extent[a] = std::max(extent[a], std::abs(x[a]));
    }
    // Every triangle faces outward too (its winding agrees with its normals).
    vtkCellArray* polys = mesh->GetPolys();
    polys->InitTraversal();
    vtkNew<vtkIdList> ids;
    int against = 0;
    while (polys->GetNextCell(ids)) {
      Eigen::Vector3d p[3], n = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        mesh->GetPoint(ids->GetId(k), p[k].data());
        Eigen::Vector3d nk;
        normals->GetTuple(ids->GetId(k), nk.data());
        n += nk;
      }
      const Eigen::Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]);
      if (face.norm() > 1e-15 && face.dot(n) < 0) ++against;
    }
    EXPECT_EQ(against, 0);
    // Its size is the object's, along each of its axes.
    switch (w.shape) {
      case WrapShape::Sphere:
        EXPECT_NEAR(extent[2], w.radius, 1e-12);
        break;
      case WrapShape::Cylinder:
        EXPECT_NEAR(extent[2], 0.5 * w.length, 1e-12);
        EXPECT_NEAR(extent[0], w.radius, 1e-12);
        break;
      case WrapShape::Ellipsoid:
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(extent[a], w.dimensions[a], 1e-12);
        break;
      case WrapShape::Torus:
        EXPECT_NEAR(extent[0], w.outer_radius + w.inner_radius, 1e-12);
        EXPECT_NEAR(extent[2], w.inner_radius, 1e-12);
        break;
    }
  }
}

TEST(WrapSurface, PlacedBySegmentTranslationAndBodyFixedXyzRotation) {
  WrapObject w = object("c", WrapShape::Cylinder, 1, {0.1, -0.2, 0.3}, {0.3, -0.5, 1.1});
  State state;
  state.segment_to_root.resize(2);
  state.segment_to_root[1].rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  state.segment_to_root[1].translation = {0.5, 0.6, -0.7};
  const RigidTransform t = render::wrap_to_root(w, state);
  // Body-fixed x, then y, then z: Rx(a) Ry(b) Rz(c), applied to wrap-frame points.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const Eigen::Vector3d p(0.01, 0.02, 0.03);
  const Eigen::Vector3d expected = state.segment_to_root[1].apply(r * p + w.translation);
  EXPECT_LT((t.apply(p) - expected).norm(), 1e-15);
}

// Two segments: "ground" (the root) and "arm", joined at a fixed offset, with one
// wrap object of each shape (two on each) and one muscle between them.
Model wrap_model() {
  Model model;
  model.segments = {{"ground", {}}, {"arm", {}}};
  Coordinate q;
  q.name = "q";
  q.range_min = -kPi;
  q.range_max = kPi;
  model.coordinates.push_back(q);
  model.functions.push_back(
      {"identity", ScalarFunction(FunctionKind::NaturalCubicSpline, {-10.0, 10.0}, {-10.0, 10.0})});
  Joint joint;
  joint.name = "fixed";
  joint.parent = 0;
  joint.child = 1;
  joint.dofs[kTx].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kTy].terms = {DofTerm::make_constant(-0.25)};
  joint.dofs[kTz].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kR1].terms = {DofTerm::make_function(0, 0)};  // about x: turns the arm
  joint.dofs[kR2].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kR3].terms = {DofTerm::make_constant(0.0)};
  model.joints.push_back(joint);

  // Seen from the front (+x), the objects sit in the y-z plane, 0.3 m apart.
  model.wrap_objects.push_back(object("ball", WrapShape::Sphere, 0, {0, 0.1, -0.15}));
  model.wrap_objects.back().radius = 0.06;
  // A cylinder standing upright: its z axis turned onto y by -90 degrees about x.
  model.wrap_objects.push_back(
      object("post", WrapShape::Cylinder, 0, {0, 0.1, 0.15}, {-kPi / 2, 0, 0}));
  model.wrap_objects.back().radius = 0.03;
  model.wrap_objects.back().length = 0.16;
  model.wrap_objects.push_back(object("egg", WrapShape::Ellipsoid, 1, {0, 0.1, -0.15}));
  model.wrap_objects.back().dimensions = {0.03, 0.08, 0.04};
  // A ring facing the camera: its z axis turned onto x by 90 degrees about y.
  model.wrap_objects.push_back(
      object("ring", WrapShape::Torus, 1, {0, 0.1, 0.15}, {0, kPi / 2, 0}));
  model.wrap_objects.back().outer_radius = 0.07;
  model.wrap_objects.back().inner_radius = 0.02;

  Muscle m;
  m.name = "M";
  for (const auto& [segment, y] : {std::pair{0, 0.2}, std::pair{1, 0.05}}) {
    PathPoint p;
    p.segment = segment;
    p.position = {0.0, y, 0.0};
    m.points.push_back(p);
  }
  m.wraps.push_back({0, WrapMethod::Hybrid, -1, -1});
  model.muscles.push_back(m);
  return model;
}

// A scene of the model in an off-screen window with the camera fixed once, so that
// images with and without the wraps are pixel for pixel comparable.
struct WrapScene {
  Model model = wrap_model();
  render::RenderOptions options = small_options();
  State state;
  std::unique_ptr<render::ModelScene> scene;
  vtkSmartPointer<vtkRenderWindow> window;

  WrapScene() {
    options.width = 400;
    options.height = 300;
    options.show_floor = false;
    options.show_points = false;
    state = render::evaluated_state(model, State(model));
    scene = std::make_unique<render::ModelScene>(model, "", options);
    scene->update(model, state);
    window = render::make_offscreen_window(scene->renderer(), options.width, options.height);
    scene->set_view(render::View::Anterior);
  }
  Image draw(const std::string& name) {
    scene->set_options(options);
    scene->update(model, state);
    const std::string path = render_output_dir() + "/" + name + ".png";
    render::write_png(window, path);
    return read_png(path);
  }
  // Where a point of object k's own frame is drawn (pixels, row 0 at the bottom).
  std::pair<int, int> pixel(int k, const Eigen::Vector3d& local) {
    const Eigen::Vector3d x = render::wrap_to_root(model.wrap_objects[k], state).apply(local);
    vtkRenderer* r = scene->renderer();
    r->SetWorldPoint(x.x(), x.y(), x.z(), 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    return {static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1]))};
  }
};

// The wraps' cyan over the dark background: green and blue well above red.
bool wrap_coloured(const Image& image, std::pair<int, int> at) {
  const auto [x, y] = at;
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return false;
  const std::array<int, 3> c = image.at(x, y);
  return c[1] > c[0] + 45 && c[2] > c[0] + 45;
}

TEST(WrapDrawing, EachShapeIsDrawnWhereItIsInItsSizeAndNotBeside) {
  WrapScene s;
  const Image shown = s.draw("wraps_shown");
  const WrapObject& ball = s.model.wrap_objects[0];
  const WrapObject& post = s.model.wrap_objects[1];
  const WrapObject& egg = s.model.wrap_objects[2];
  const WrapObject& ring = s.model.wrap_objects[3];
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // The sphere: inside its radius sideways, not beyond.
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(0, {0, 0, 0})));
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(0, 0.8 * ball.radius * z)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(0, 1.25 * ball.radius * z)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(0, 1.25 * ball.radius * y)));
  // The cylinder: along its own z (upright on the screen) to its ends, and as wide
  // as its radius.
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(1, 0.4 * post.length * z)));
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(1, -0.4 * post.length * z)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(1, 0.65 * post.length * z)));
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(1, 0.7 * post.radius * y)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(1, 1.4 * post.radius * y)));
  // The ellipsoid: each of its two semi-axes across the screen.
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(2, 0.85 * egg.dimensions[1] * y)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(2, 1.15 * egg.dimensions[1] * y)));
  EXPECT_TRUE(wrap_coloured(shown, s.pixel(2, 0.8 * egg.dimensions[2] * z)));
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(2, 1.25 * egg.dimensions[2] * z)));
  // The torus: its tube round the ring, and its hole empty.
  EXPECT_FALSE(wrap_coloured(shown, s.pixel(3, {0, 0, 0})));
  for (const Eigen::Vector3d& d : {x, y, Eigen::Vector3d(-x), Eigen::Vector3d(-y)}) {
    EXPECT_TRUE(wrap_coloured(shown, s.pixel(3, ring.outer_radius * d)));
    EXPECT_FALSE(wrap_coloured(shown, s.pixel(3, (ring.outer_radius + 1.5 * ring.inner_radius) * d)));
  }
}

TEST(WrapDrawing, HiddenPerSegmentAllOrByTheModel) {
  WrapScene s;
  const std::pair<int, int> centre[4] = {s.pixel(0, {0, 0, 0}), s.pixel(1, {0, 0, 0}),
                                         s.pixel(2, {0, 0, 0}),
                                         s.pixel(3, {0, s.model.wrap_objects[3].outer_radius, 0})};
  auto coloured = [&](const Image& image) {
    std::vector<bool> c;
    for (const auto& at : centre) c.push_back(wrap_coloured(image, at));
    return c;
  };
  EXPECT_EQ(coloured(s.draw("wraps_all")), (std::vector<bool>{true, true, true, true}));
  s.options.hide_wraps = {"arm"};
  EXPECT_EQ(coloured(s.draw("wraps_arm_hidden")), (std::vector<bool>{true, true, false, false}));
  EXPECT_FALSE(s.scene->wrap_actor(2)->GetVisibility());
  EXPECT_TRUE(s.scene->wrap_actor(1)->GetVisibility());
  s.options.hide_wraps = {"ground", "arm"};
  EXPECT_EQ(coloured(s.draw("wraps_both_hidden")), (std::vector<bool>(4, false)));
  s.options.hide_wraps.clear();
  s.options.show_wraps = false;
  EXPECT_EQ(coloured(s.draw("wraps_off")), (std::vector<bool>(4, false)));
  s.options.show_wraps = true;
  // The model's own display flag hides one; an inactive one is a gray cage, not cyan.
  s.model.wrap_objects[1].visible = false;
  s.model.wrap_objects[2].active = false;
  EXPECT_EQ(coloured(s.draw("wraps_invisible_inactive")),
            (std::vector<bool>{true, false, false, true}));
  EXPECT_FALSE(s.scene->wrap_actor(1)->GetVisibility());
  ASSERT_TRUE(s.scene->wrap_actor(2)->GetVisibility());
  EXPECT_EQ(s.scene->wrap_actor(2)->GetProperty()->GetRepresentation(), VTK_WIREFRAME);
  EXPECT_EQ(s.scene->wrap_actor(0)->GetProperty()->GetRepresentation(), VTK_SURFACE);
  EXPECT_LT(s.scene->wrap_actor(0)->GetProperty()->GetOpacity(), 1.0);  // semi-transparent
}

TEST(WrapDrawing, AnEditedObjectIsDrawnAnewAndMovesWithItsSegment) {
  WrapScene s;
  const WrapObject ball = s.model.wrap_objects[0];
  const std::pair<int, int> beyond = s.pixel(0, 1.5 * ball.radius * Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(wrap_coloured(s.draw("ball_small"), beyond));
  s.model.wrap_objects[0].radius = 2 * ball.radius;
  EXPECT_TRUE(wrap_coloured(s.draw("ball_large"), beyond));
  // The arm turned by q about x: the ellipsoid on it goes with it.
  const std::pair<int, int> before = s.pixel(2, {0, 0, 0});
  s.state.q[0] = kPi / 2;
  evaluate_pose(s.model, s.state);
  const std::pair<int, int> after = s.pixel(2, {0, 0, 0});
  EXPECT_GT(std::abs(after.second - before.second) + std::abs(after.first - before.first), 10);
  const Image turned = s.draw("arm_turned");
  EXPECT_TRUE(wrap_coloured(turned, after));
}

TEST(WrapDrawing, TheMuscleLineIsThePolylineOfTheWrappedPath) {
  WrapScene s;
  s.draw("wrapped_path");
  std::vector<Eigen::Vector3d> expected;
  muscle_path_polyline(s.model, 0, s.state, expected);
  ASSERT_GE(expected.size(), 2u);
  vtkPolyData* path = vtkPolyData::SafeDownCast(s.scene->muscle_actor(0)->GetMapper()->GetInput());
  ASSERT_NE(path, nullptr);
  ASSERT_EQ(path->GetNumberOfLines(), 1);
  vtkNew<vtkIdList> ids;
  path->GetLines()->InitTraversal();
  path->GetLines()->GetNextCell(ids);
  ASSERT_EQ(static_cast<std::size_t>(ids->GetNumberOfIds()), expected.size());
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
    Eigen::Vector3d x;
    path->GetPoint(ids->GetId(i), x.data());
    EXPECT_LT((x - expected[i]).norm(), 1e-12) << "vertex " << i;
  }
  // Its ends are the path points, by their own indices.
  EXPECT_EQ(ids->GetId(0), 0);
  EXPECT_EQ(ids->GetId(ids->GetNumberOfIds() - 1), 1);
}

TEST(WrapDrawing, UnknownSegmentsToHideAreRefused) {
  render::RenderOptions options;
  options.hide_wraps = {"arm", "amr2"};
  const Model model = wrap_model();
  try {
    render::validate_options(options, &model);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("hide_wraps: unknown segment 'amr2'"),
              std::string::npos)
        << error.what();
  }
  options.hide_wraps = {"arm"};
  EXPECT_NO_THROW(render::validate_options(options, &model));
}

}  // namespace
}  // namespace reconsim::test
