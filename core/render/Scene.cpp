#include "reconsim/render/Scene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "reconsim/io/ParseError.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/render/BoneGeometry.h"
#include "reconsim/render/GeometrySearch.h"
#include "reconsim/render/Highlight.h"
#include "reconsim/render/WrapGeometry.h"

namespace reconsim::render {

namespace {

constexpr double kPointRadius = 0.004;  // m: path point spheres
constexpr double kHighlightPointRadius = 0.007;
constexpr double kMarkerRadius = 0.006;  // m: marker spheres
// Markers are landmarks, not attachments: a lime green that no muscle group, color
// scale or highlight uses.
constexpr double kMarkerColor[3] = {0.55, 1.00, 0.10};
constexpr double kFrameLength = 0.07;      // m: segment frame axes
constexpr double kJointAxisLength = 0.12;  // m: joint rotation axes
constexpr double kFloorSpacing = 0.05;     // m: floor grid
// Wrap surfaces: OpenSim's cyan, half transparent, so the bone and the path behind
// show through; an inactive one (skipped by every path) as a faint gray wireframe.
constexpr double kWrapColor[3] = {0.10, 0.85, 0.95};
constexpr double kWrapOpacity = 0.45;
constexpr double kInactiveWrapColor[3] = {0.62, 0.64, 0.66};
constexpr double kInactiveWrapOpacity = 0.5;
// A drawn path vertex this close to a path point is that point (metres).
constexpr double kSamePoint = 1e-9;

unsigned char to_byte(double c) {
  return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

void set_matrix(vtkMatrix4x4* m, const RigidTransform& t) {
  // One DeepCopy: one modification, where SetElement would make sixteen.
  double e[16];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e[4 * r + c] = t.rotation(r, c);
    e[4 * r + 3] = t.translation(r);
  }
  e[12] = e[13] = e[14] = 0.0;
  e[15] = 1.0;
  m->DeepCopy(e);
}

}  // namespace

struct ModelScene::Impl {
  RenderOptions options;
  View view = View::Fitted;
  ColorMode color_mode = ColorMode::Group;
  std::vector<HighlightEntry> highlight;
  std::vector<std::string> warnings;

  vtkNew<vtkRenderer> renderer;

  // Bones: one actor per bone file, sharing its segment's matrix.
  std::vector<vtkSmartPointer<vtkMatrix4x4>> segment_matrices;
  std::vector<vtkSmartPointer<vtkActor>> bone_actors;

  // Muscles: one polyline per muscle, as muscle_path_polyline() draws it (WrapPath.h):
  // through its active points and along the arcs of the wraps it touches. The
  // vtkPoints hold every path point first (inactive ones too, so that their indices
  // are the points'), then the arcs' points; the lines cell is rebuilt only when the
  // drawn vertices change.
  struct MusclePaths {
    vtkSmartPointer<vtkPolyData> data;
    vtkSmartPointer<vtkActor> actor;
    std::vector<char> active;  // per path point
    std::vector<vtkIdType> line;  // the lines cell as last built
    std::size_t point_count = 0;
  };
  std::vector<MusclePaths> muscles;
  // Scratch for update_muscles (no allocation per pose once grown).
  std::vector<Eigen::Vector3d> path_root, polyline, arc_points;
  std::vector<vtkIdType> line_ids;

  // Wrap surfaces: one actor per object, its mesh made in the wrap frame and placed
  // by its own matrix (segment placement times the object's frame).
  struct DrawnWrap {
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkMatrix4x4> matrix;
  };
  std::vector<DrawnWrap> wraps;
  std::vector<WrapObject> drawn_wrap_objects;  // as the meshes were made
  std::vector<char> hidden_segment;  // per segment: its wraps hidden (hide_wraps)

  // Path points: one glyph set for all muscles; masked when inactive or hidden.
  vtkSmartPointer<vtkPolyData> point_data;
  vtkSmartPointer<vtkActor> point_actor;
  std::vector<int> point_offset;  // first point of each muscle in point_data

  // Markers: every segment's visible (not hidden) markers as one set of spheres in the
  // root frame, moved with the pose like the path points. A handful of points: glyphed
  // by a filter into a plain surface, so no other actor has their kind of mapper.
  struct DrawnMarker {
    int segment = -1;
    Eigen::Vector3d position;  // in the segment's frame
    bool operator==(const DrawnMarker& o) const {
      return segment == o.segment && position == o.position;
    }
  };
  std::vector<DrawnMarker> drawn_markers;
  vtkSmartPointer<vtkPolyData> marker_centres;
  vtkSmartPointer<vtkActor> marker_actor;

  vtkSmartPointer<vtkActor> frames_actor;  // all segments' frames, in the root frame
  vtkSmartPointer<vtkPolyData> frames_data;
  vtkSmartPointer<vtkActor> joint_axes_actor;
  vtkSmartPointer<vtkPolyData> joint_axes_data;
  vtkSmartPointer<vtkActor> floor_actor;
  bool floor_placed = false;
  // The color scale of the quantity modes (hidden for group colors).
  vtkSmartPointer<vtkScalarBarActor> legend;
  vtkSmartPointer<vtkLookupTable> legend_colors;

  void build_bones(const Model& model, const std::string& model_folder);
  void add_bone_actor(vtkPolyData* surface, int segment, const Eigen::Vector3d& scale);
  void build_muscles(const Model& model);
  void build_wraps(const Model& model);
  void update_wraps(const Model& model, const State& state);
  void build_frames(const Model& model);
  void build_markers(const Model& model);
  void update_markers(const Model& model, const State& state);
  void build_legend();
  void apply_options();
  void place_floor();
  void update_muscles(const Model& model, const State& state);
  bool compute_bounds(double bounds[6]) const;  // false when there is nothing
  // Seen from below, the floor would lie over the model: it is left out then.
  void update_floor_visibility() {
    floor_actor->SetVisibility(options.show_floor && floor_placed && view != View::Inferior);
  }
  bool highlight_dirty = true;
};

ModelScene::ModelScene(const Model& model, const std::string& model_folder,
                       const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate_options(options, &model);
  Impl& s = *impl_;
  s.options = options;
  s.renderer->SetBackground(0.13, 0.15, 0.19);
  s.renderer->SetBackground2(0.36, 0.40, 0.47);
  s.renderer->GradientBackgroundOn();
  vtkNew<vtkLightKit> lights;
  lights->AddLightsToRenderer(s.renderer);

  s.build_bones(model, model_folder);
  s.build_muscles(model);
  s.build_wraps(model);
  s.build_frames(model);
  s.build_markers(model);
  s.build_legend();
  set_options(options);
}

ModelScene::~ModelScene() = default;

void ModelScene::Impl::build_bones(const Model& model, const std::string& model_folder) {
  const std::vector<std::string> folders =
      geometry_search_path(model_folder, model.bone_path, options.geometry_path);
  segment_matrices.resize(model.segments.size());
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    segment_matrices[s] = vtkSmartPointer<vtkMatrix4x4>::New();
    const Segment& segment = model.segments[s];
    for (std::size_t b = 0; b < segment.bone_files.size(); ++b) {
      const std::string& bone = segment.bone_files[b];
      const Eigen::Vector3d scale = segment.bone_scale(b);
      vtkSmartPointer<vtkPolyData> surface;
      // An osteotomy's fragments are in the model until it is saved.
      if (const auto made = model.made_bones.find(bone); made != model.made_bones.end()) {
        surface = to_poly_data(*made->second);
        add_bone_actor(surface, static_cast<int>(s), scale);
        continue;
      }
      const std::string path = find_geometry_file(folders, bone);
      if (path.empty()) {
        std::string searched;
        for (const std::string& f : folders) searched += (searched.empty() ? "" : ", ") + f;
        warnings.push_back("warning: segment " + segment.name + ": bone file '" + bone +
                           "' not found (searched " + searched + "); drawn without it");
        continue;
      }
      try {
        surface = read_cached_geometry(path);
      } catch (const ParseError& error) {
        warnings.push_back(error.where().to_string() + ": warning: " + error.message() +
                           "; segment " + segment.name + " drawn without it");
        continue;
      } catch (const std::exception& error) {
        warnings.push_back(path + ": warning: " + error.what() + "; segment " + segment.name +
                           " drawn without it");
        continue;
      }
      add_bone_actor(surface, static_cast<int>(s), scale);
    }
  }
}

void ModelScene::Impl::add_bone_actor(vtkPolyData* surface, int segment,
                                      const Eigen::Vector3d& scale) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();  // some VTP files carry arrays that are not colors
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserMatrix(segment_matrices[segment]);
  // The bone's scale factors, in the segment's frame: VTK applies the actor's own
  // scale (about its origin, 0 0 0) before the user matrix.
  actor->SetScale(scale.x(), scale.y(), scale.z());
  vtkProperty* p = actor->GetProperty();
  p->SetColor(kBoneColor.r, kBoneColor.g, kBoneColor.b);
  p->SetSpecular(0.15);
  p->SetSpecularPower(20);
  p->SetDiffuse(0.85);
  p->SetAmbient(0.12);
  renderer->AddActor(actor);
  bone_actors.push_back(actor);
}

void ModelScene::Impl::build_muscles(const Model& model) {
  // A rebuild (an edited model) keeps what the caller hid, muscle by muscle.
  std::vector<int> visible;
  for (MusclePaths& m : muscles) {
    visible.push_back(m.actor->GetVisibility());
    renderer->RemoveActor(m.actor);
  }
  if (point_actor) renderer->RemoveActor(point_actor);
  muscles.assign(model.muscles.size(), {});
  point_offset.assign(model.muscles.size() + 1, 0);
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    MusclePaths& m = muscles[i];
    m.point_count = model.muscles[i].points.size();
    m.data = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(m.point_count));
    for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k) points->SetPoint(k, 0, 0, 0);
    m.data->SetPoints(points);
    vtkNew<vtkCellArray> lines;
    m.data->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(m.data);
    mapper->ScalarVisibilityOff();
    m.actor = vtkSmartPointer<vtkActor>::New();
    m.actor->SetMapper(mapper);
    vtkProperty* p = m.actor->GetProperty();
    if (i < visible.size()) m.actor->SetVisibility(visible[i]);
    p->SetRenderLinesAsTubes(true);  // shaded like tubes, but points stay in place
    p->SetAmbient(0.25);
    p->SetDiffuse(0.8);
    point_offset[i + 1] = point_offset[i] + static_cast<int>(m.point_count);
  }
  // Added last to first: where two muscles share a path (the 1990 model's SOLSTIF
  // repeats SOL's, with a stiffer tendon) the one drawn last wins the depth tie,
  // and that should be the earlier, original muscle.
  for (auto m = muscles.rbegin(); m != muscles.rend(); ++m) renderer->AddActor(m->actor);

  const vtkIdType total = point_offset.back();
  point_data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  for (vtkIdType k = 0; k < total; ++k) points->SetPoint(k, 0, 0, 0);
  point_data->SetPoints(points);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(total);
  colors->Fill(128);
  point_data->GetPointData()->SetScalars(colors);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("mask");
  mask->SetNumberOfTuples(total);
  mask->Fill(0);
  point_data->GetPointData()->AddArray(mask);
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("scale");
  scale->SetNumberOfTuples(total);
  scale->Fill(kPointRadius);
  point_data->GetPointData()->AddArray(scale);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(point_data);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleArray("scale");
  glyphs->SetScaleModeToScaleByMagnitude();
  glyphs->SetScaleFactor(1.0);
  glyphs->SetMasking(true);
  glyphs->SetMaskArray("mask");
  glyphs->SetColorModeToDirectScalars();
  glyphs->ScalarVisibilityOn();
  glyphs->OrientOff();
  point_actor = vtkSmartPointer<vtkActor>::New();
  point_actor->SetMapper(glyphs);
  renderer->AddActor(point_actor);
}

void ModelScene::Impl::build_wraps(const Model& model) {
  for (DrawnWrap& w : wraps) renderer->RemoveActor(w.actor);
  wraps.clear();
  drawn_wrap_objects = model.wrap_objects;
  for (const WrapObject& object : model.wrap_objects) {
    DrawnWrap w;
    w.matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    // An inactive object's wireframe: fewer facets, so it reads as a cage.
    mapper->SetInputData(wrap_surface(object, object.active ? 48 : 20));
    mapper->ScalarVisibilityOff();
    w.actor = vtkSmartPointer<vtkActor>::New();
    w.actor->SetMapper(mapper);
    w.actor->SetUserMatrix(w.matrix);
    w.actor->PickableOff();
    vtkProperty* p = w.actor->GetProperty();
    if (object.active) {
      p->SetColor(kWrapColor[0], kWrapColor[1], kWrapColor[2]);
      p->SetOpacity(kWrapOpacity);
      p->SetSpecular(0.3);
      p->SetSpecularPower(30);
      p->SetAmbient(0.15);
    } else {
      p->SetColor(kInactiveWrapColor[0], kInactiveWrapColor[1], kInactiveWrapColor[2]);
      p->SetOpacity(kInactiveWrapOpacity);
      p->SetRepresentationToWireframe();
      p->SetLineWidth(1);
      p->LightingOff();
    }
    renderer->AddActor(w.actor);
    wraps.push_back(w);
  }
  // Translucent surfaces over each other and over the paths: sorted per pixel.
  renderer->SetUseDepthPeeling(!wraps.empty());
  renderer->SetMaximumNumberOfPeels(6);
  renderer->SetOcclusionRatio(0.0);
}

void ModelScene::Impl::update_wraps(const Model& model, const State& state) {
  // An edit of a wrap (its size, shape, activity or the set) makes its mesh anew;
  // a move of its segment or of its frame only moves its matrix.
  if (model.wrap_objects.size() != drawn_wrap_objects.size()) {
    build_wraps(model);
  } else {
    for (std::size_t k = 0; k < model.wrap_objects.size(); ++k) {
      const WrapObject& now = model.wrap_objects[k];
      const WrapObject& drawn = drawn_wrap_objects[k];
      if (now.shape != drawn.shape || now.radius != drawn.radius || now.length != drawn.length ||
          now.dimensions != drawn.dimensions || now.inner_radius != drawn.inner_radius ||
          now.outer_radius != drawn.outer_radius || now.active != drawn.active) {
        build_wraps(model);
        break;
      }
    }
  }
  hidden_segment.assign(model.segments.size(), 0);
  for (const std::string& name : options.hide_wraps) {
    const int segment = model.find_segment(name);
    if (segment >= 0) hidden_segment[segment] = 1;
  }
  for (std::size_t k = 0; k < wraps.size(); ++k) {
    const WrapObject& object = model.wrap_objects[k];
    const bool on_hidden_segment = object.segment >= 0 &&
                                   static_cast<std::size_t>(object.segment) < hidden_segment.size() &&
                                   hidden_segment[object.segment];
    wraps[k].actor->SetVisibility(options.show_wraps && object.visible && !on_hidden_segment);
    set_matrix(wraps[k].matrix, wrap_to_root(object, state));
    wraps[k].actor->Modified();
  }
}

void ModelScene::Impl::build_frames(const Model& model) {
  // Frames: three colored lines per segment (X red, Y green, Z blue), in the
  // root frame, rewritten by update().
  const vtkIdType segments = static_cast<vtkIdType>(model.segments.size());
  frames_data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> frame_points;
  frame_points->SetDataTypeToDouble();
  frame_points->SetNumberOfPoints(segments * 4);
  for (vtkIdType k = 0; k < segments * 4; ++k) frame_points->SetPoint(k, 0, 0, 0);
  vtkNew<vtkCellArray> frame_lines;
  vtkNew<vtkUnsignedCharArray> frame_colors;
  frame_colors->SetNumberOfComponents(3);
  for (vtkIdType s = 0; s < segments; ++s) {
    for (int axis = 0; axis < 3; ++axis) {
      const vtkIdType line[2] = {4 * s, 4 * s + 1 + axis};
      frame_lines->InsertNextCell(2, line);
      const unsigned char color[3] = {static_cast<unsigned char>(axis == 0 ? 230 : 40),
                                      static_cast<unsigned char>(axis == 1 ? 210 : 40),
                                      static_cast<unsigned char>(axis == 2 ? 255 : 40)};
      frame_colors->InsertNextTypedTuple(color);
    }
  }
  frames_data->SetPoints(frame_points);
  frames_data->SetLines(frame_lines);
  frames_data->GetCellData()->SetScalars(frame_colors);
  vtkNew<vtkPolyDataMapper> frame_mapper;
  frame_mapper->SetInputData(frames_data);
  frame_mapper->SetColorModeToDirectScalars();
  frames_actor = vtkSmartPointer<vtkActor>::New();
  frames_actor->SetMapper(frame_mapper);
  frames_actor->GetProperty()->SetLineWidth(3);
  frames_actor->GetProperty()->LightingOff();
  renderer->AddActor(frames_actor);

  // Joint axes: a line through the child's origin along each rotation axis that
  // a coordinate drives.
  joint_axes_data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> axis_points;
  axis_points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> axis_lines;
  vtkIdType n = 0;
  for (const Joint& joint : model.joints) {
    for (int r = 0; r < 3; ++r) {
      const Dof& dof = joint.dofs[kR1 + r];
      const bool driven = std::any_of(dof.terms.begin(), dof.terms.end(), [](const DofTerm& t) {
        return t.kind == DofTerm::Kind::Function;
      });
      if (!driven) continue;
      axis_points->InsertNextPoint(0, 0, 0);
      axis_points->InsertNextPoint(0, 0, 0);
      const vtkIdType line[2] = {n, n + 1};
      axis_lines->InsertNextCell(2, line);
      n += 2;
    }
  }
  joint_axes_data->SetPoints(axis_points);
  joint_axes_data->SetLines(axis_lines);
  vtkNew<vtkPolyDataMapper> axis_mapper;
  axis_mapper->SetInputData(joint_axes_data);
  joint_axes_actor = vtkSmartPointer<vtkActor>::New();
  joint_axes_actor->SetMapper(axis_mapper);
  joint_axes_actor->GetProperty()->SetColor(0.95, 0.3, 0.95);
  joint_axes_actor->GetProperty()->SetLineWidth(3);
  joint_axes_actor->GetProperty()->LightingOff();
  renderer->AddActor(joint_axes_actor);

  floor_actor = vtkSmartPointer<vtkActor>::New();
  floor_actor->SetMapper(vtkNew<vtkPolyDataMapper>());
  floor_actor->GetProperty()->SetColor(0.55, 0.58, 0.62);
  floor_actor->GetProperty()->LightingOff();
  floor_actor->GetProperty()->SetLineWidth(1);
  floor_actor->PickableOff();
  renderer->AddActor(floor_actor);
}

void ModelScene::Impl::build_markers(const Model& model) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(kMarkerRadius);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  marker_centres = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  marker_centres->SetPoints(points);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(marker_centres);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  marker_actor = vtkSmartPointer<vtkActor>::New();
  marker_actor->SetMapper(mapper);
  marker_actor->GetProperty()->SetColor(kMarkerColor[0], kMarkerColor[1], kMarkerColor[2]);
  marker_actor->GetProperty()->SetAmbient(0.3);
  marker_actor->PickableOff();
  renderer->AddActor(marker_actor);
  drawn_markers.clear();
  update_markers(model, State());
}

void ModelScene::Impl::update_markers(const Model& model, const State& state) {
  std::vector<DrawnMarker> markers;
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    for (const Marker& marker : model.segments[s].markers) {
      if (!marker.hidden) markers.push_back({static_cast<int>(s), marker.position});
    }
  }
  vtkPoints* points = marker_centres->GetPoints();
  // An edit (an osteotomy moves markers to its fragment) changes the set.
  if (markers != drawn_markers) {
    drawn_markers = std::move(markers);
    points->SetNumberOfPoints(static_cast<vtkIdType>(drawn_markers.size()));
  }
  for (std::size_t k = 0; k < drawn_markers.size(); ++k) {
    const DrawnMarker& m = drawn_markers[k];
    const bool placed = static_cast<std::size_t>(m.segment) < state.segment_to_root.size();
    const Eigen::Vector3d x =
        placed ? state.segment_to_root[m.segment].apply(m.position) : m.position;
    points->SetPoint(static_cast<vtkIdType>(k), x.data());
  }
  points->Modified();
  marker_centres->Modified();
}

void ModelScene::Impl::build_legend() {
  legend_colors = vtkSmartPointer<vtkLookupTable>::New();
  legend_colors->SetNumberOfTableValues(64);
  for (int i = 0; i < 64; ++i) {
    const Rgb c = cool_warm(i / 63.0);
    legend_colors->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  legend = vtkSmartPointer<vtkScalarBarActor>::New();
  legend->SetLookupTable(legend_colors);
  legend->SetOrientationToVertical();
  legend->SetNumberOfLabels(3);
  legend->SetLabelFormat("%.1f");
  legend->SetPosition(0.8, 0.1);
  legend->SetWidth(0.17);
  legend->SetHeight(0.55);
  legend->SetBarRatio(0.2);
  legend->SetTextPositionToPrecedeScalarBar();
  legend->UnconstrainedFontSizeOn();  // sized by apply_options from the image height
  for (vtkTextProperty* text : {legend->GetLabelTextProperty(), legend->GetTitleTextProperty()}) {
    text->SetColor(0.92, 0.92, 0.92);
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
    text->SetFontFamilyToArial();
  }
  renderer->AddViewProp(legend);
}

void ModelScene::set_options(const RenderOptions& options) {
  validate_options(options);
  Impl& s = *impl_;
  s.options.view = options.view;
  s.options.width = options.width;
  s.options.height = options.height;
  s.options.color_by = options.color_by;
  s.options.highlight = options.highlight;
  s.options.wireframe = options.wireframe;
  s.options.show_bones = options.show_bones;
  s.options.show_points = options.show_points;
  s.options.show_frames = options.show_frames;
  s.options.show_joint_axes = options.show_joint_axes;
  s.options.show_floor = options.show_floor;
  s.options.show_wraps = options.show_wraps;
  s.options.hide_wraps = options.hide_wraps;
  s.view = parse_view(options.view);
  s.color_mode = parse_color_mode(options.color_by);
  s.highlight_dirty = true;
  s.apply_options();
}

const RenderOptions& ModelScene::options() const {
  return impl_->options;
}

void ModelScene::Impl::apply_options() {
  for (vtkActor* actor : bone_actors) {
    actor->SetVisibility(options.show_bones);
    vtkProperty* p = actor->GetProperty();
    if (options.wireframe) {
      p->SetRepresentationToWireframe();
      p->SetColor(0.80, 0.78, 0.70);
      p->SetLineWidth(1);
    } else {
      p->SetRepresentationToSurface();
      p->SetColor(kBoneColor.r, kBoneColor.g, kBoneColor.b);
    }
  }
  point_actor->SetVisibility(options.show_points);
  marker_actor->SetVisibility(options.show_points);
  frames_actor->SetVisibility(options.show_frames);
  joint_axes_actor->SetVisibility(options.show_joint_axes);
  update_floor_visibility();

  // The legend shows the scale the colors stand for: force as a fraction of the
  // muscle's maximum isometric force, fiber length as a multiple of the optimal.
  legend->SetVisibility(color_mode != ColorMode::Group);
  const int font_size = std::max(9, static_cast<int>(std::lround(options.height / 32.0)));
  legend->GetLabelTextProperty()->SetFontSize(font_size);
  legend->GetTitleTextProperty()->SetFontSize(font_size);
  switch (color_mode) {
    case ColorMode::Force:
      legend_colors->SetTableRange(0.0, 1.0);
      legend->SetTitle("force");
      break;
    case ColorMode::Activation:
      legend_colors->SetTableRange(0.0, 1.0);
      legend->SetTitle("activation");
      break;
    case ColorMode::FiberLength:
      legend_colors->SetTableRange(0.5, 1.5);
      legend->SetTitle("fiber length");
      break;
    case ColorMode::Group:
      break;
  }
  legend_colors->Build();
}

void ModelScene::update(const Model& model, const State& state) {
  Impl& s = *impl_;
  bool same_structure = s.muscles.size() == model.muscles.size();
  for (std::size_t m = 0; same_structure && m < model.muscles.size(); ++m) {
    same_structure = s.muscles[m].point_count == model.muscles[m].points.size();
  }
  // Highlights are checked against the model here (the options come without it),
  // once per change of the options or of the muscles' points.
  if (s.highlight_dirty || !same_structure) {
    s.highlight = parse_highlight(model, s.options.highlight);
    s.highlight_dirty = false;
  }
  const std::size_t segments = std::min(model.segments.size(), s.segment_matrices.size());
  for (std::size_t i = 0; i < segments && i < state.segment_to_root.size(); ++i) {
    set_matrix(s.segment_matrices[i], state.segment_to_root[i]);
  }
  // The actors cache their composite matrix by their own modification time.
  for (vtkActor* actor : s.bone_actors) actor->Modified();
  s.update_markers(model, state);

  if (!same_structure) s.build_muscles(model);
  s.update_muscles(model, state);
  s.update_wraps(model, state);

  // Frames and joint axes.
  if (s.options.show_frames) {
    vtkPoints* points = s.frames_data->GetPoints();
    for (std::size_t i = 0; i < segments && i < state.segment_to_root.size(); ++i) {
      const RigidTransform& t = state.segment_to_root[i];
      const vtkIdType base = static_cast<vtkIdType>(4 * i);
      points->SetPoint(base, t.translation.data());
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d end = t.translation + kFrameLength * t.rotation.col(axis);
        points->SetPoint(base + 1 + axis, end.data());
      }
    }
    points->Modified();
  }
  if (s.options.show_joint_axes) {
    vtkPoints* points = s.joint_axes_data->GetPoints();
    vtkIdType n = 0;
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const Joint& joint = model.joints[j];
      int w = -1;
      for (std::size_t k = 0; k < state.walk.size(); ++k) {
        if (state.walk[k].joint == static_cast<int>(j)) w = static_cast<int>(k);
      }
      for (int r = 0; r < 3; ++r) {
        const Dof& dof = joint.dofs[kR1 + r];
        const bool driven = std::any_of(dof.terms.begin(), dof.terms.end(), [](const DofTerm& t) {
          return t.kind == DofTerm::Kind::Function;
        });
        if (!driven) continue;
        if (n + 1 >= points->GetNumberOfPoints()) break;
        Eigen::Vector3d axis = joint.axes[r];
        Eigen::Vector3d origin = Eigen::Vector3d::Zero();
        if (w >= 0 && joint.parent >= 0 && joint.child >= 0 &&
            static_cast<std::size_t>(joint.parent) < state.segment_to_root.size()) {
          // The axis as it stands at its step: turned by the steps before it.
          const RigidTransform& parent = state.segment_to_root[joint.parent];
          Eigen::Matrix3d before = Eigen::Matrix3d::Identity();
          for (int step = 0; step < 4; ++step) {
            const JointStep kind = joint.order[step];
            if (kind == static_cast<JointStep>(static_cast<int>(JointStep::Rotation1) + r)) {
              if (step > 0) before = state.joint_frames[w].after[step - 1].rotation;
              break;
            }
          }
          axis = parent.rotation * before * axis;
          origin = state.segment_to_root[joint.child].translation;
        }
        const Eigen::Vector3d a = origin - 0.5 * kJointAxisLength * axis;
        const Eigen::Vector3d b = origin + 0.5 * kJointAxisLength * axis;
        points->SetPoint(n, a.data());
        points->SetPoint(n + 1, b.data());
        n += 2;
      }
    }
    points->Modified();
  }
  if (!s.floor_placed) s.place_floor();
}

void ModelScene::Impl::update_muscles(const Model& model, const State& state) {
  const double line_width = std::clamp(options.height / 160.0, 2.0, 16.0);
  vtkPoints* glyph_points = point_data->GetPoints();
  auto* colors = vtkUnsignedCharArray::SafeDownCast(point_data->GetPointData()->GetScalars());
  auto* mask = vtkUnsignedCharArray::SafeDownCast(point_data->GetPointData()->GetArray("mask"));
  auto* scale = vtkDoubleArray::SafeDownCast(point_data->GetPointData()->GetArray("scale"));

  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const Muscle& muscle = model.muscles[i];
    MusclePaths& m = muscles[i];
    const std::size_t n = muscle.points.size();
    m.active.resize(n);
    path_root.resize(n);
    bool all_placed = true;
    for (std::size_t k = 0; k < n; ++k) {
      const PathPoint& point = muscle.points[k];
      const bool valid = point.segment >= 0 &&
                         static_cast<std::size_t>(point.segment) < state.segment_to_root.size();
      all_placed &= valid;
      path_root[k] = valid ? point_in_root(point, state) : point.position;
      glyph_points->SetPoint(point_offset[i] + static_cast<vtkIdType>(k), path_root[k].data());
      m.active[k] = valid && is_point_active(point, state) ? 1 : 0;
    }
    // The drawn path. A point on a segment the state does not place (an edit being
    // previewed) leaves it straight through the points that are placed.
    polyline.clear();
    if (all_placed) {
      muscle_path_polyline(model, static_cast<int>(i), state, polyline);
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        if (m.active[k]) polyline.push_back(path_root[k]);
      }
    }
    // Each vertex that is the next active path point takes that point's index; the
    // others (the arcs) follow the path points.
    line_ids.clear();
    arc_points.clear();
    std::size_t next = 0;
    for (const Eigen::Vector3d& x : polyline) {
      std::size_t k = next;
      while (k < n && !m.active[k]) ++k;
      if (k < n && (x - path_root[k]).norm() <= kSamePoint) {
        line_ids.push_back(static_cast<vtkIdType>(k));
        next = k + 1;
      } else {
        line_ids.push_back(static_cast<vtkIdType>(n + arc_points.size()));
        arc_points.push_back(x);
      }
    }
    vtkPoints* points = m.data->GetPoints();
    const vtkIdType total = static_cast<vtkIdType>(n + arc_points.size());
    if (points->GetNumberOfPoints() != total) points->SetNumberOfPoints(total);
    for (std::size_t k = 0; k < n; ++k) {
      points->SetPoint(static_cast<vtkIdType>(k), path_root[k].data());
    }
    for (std::size_t k = 0; k < arc_points.size(); ++k) {
      points->SetPoint(static_cast<vtkIdType>(n + k), arc_points[k].data());
    }
    points->Modified();
    if (line_ids != m.line) {
      vtkNew<vtkCellArray> lines;
      if (line_ids.size() >= 2) {
        lines->InsertNextCell(static_cast<vtkIdType>(line_ids.size()), line_ids.data());
      }
      m.data->SetLines(lines);
      m.line = line_ids;
    }

    bool highlighted = false;
    for (const HighlightEntry& h : highlight)
      highlighted |= h.muscle == static_cast<int>(i) && h.point < 0;
    const Rgb color = highlighted ? kHighlightColor : muscle_color(color_mode, model, state, i);
    vtkProperty* p = m.actor->GetProperty();
    p->SetColor(color.r, color.g, color.b);
    p->SetLineWidth(static_cast<float>(highlighted ? 2.0 * line_width : line_width));

    // Points: darker than their path so that they read as attachments.
    const Rgb point_color = muscle_color(color_mode, model, state, i);
    for (std::size_t k = 0; k < muscle.points.size(); ++k) {
      const vtkIdType id = point_offset[i] + static_cast<vtkIdType>(k);
      bool point_highlighted = highlighted;
      for (const HighlightEntry& h : highlight) {
        point_highlighted |= h.muscle == static_cast<int>(i) && h.point == static_cast<int>(k);
      }
      const Rgb c = point_highlighted
                        ? kHighlightColor
                        : Rgb{0.7 * point_color.r, 0.7 * point_color.g, 0.7 * point_color.b};
      const unsigned char rgb[3] = {to_byte(c.r), to_byte(c.g), to_byte(c.b)};
      colors->SetTypedTuple(id, rgb);
      // A muscle hidden by the caller (muscle_actor()->SetVisibility) hides its points too.
      mask->SetValue(id, m.active[k] && m.actor->GetVisibility());
      scale->SetValue(id, point_highlighted ? kHighlightPointRadius : kPointRadius);
    }
  }
  glyph_points->Modified();
  colors->Modified();
  mask->Modified();
  scale->Modified();
}

void ModelScene::Impl::place_floor() {
  // The floor sits just under the lowest bone or path point of the first pose,
  // and stays there (a foot lifted by knee flexion leaves the floor).
  double bounds[6];
  if (!compute_bounds(bounds)) return;  // nothing to stand on
  const double y = bounds[2] - 0.01;
  const double cx = 0.5 * (bounds[0] + bounds[1]);
  const double cz = 0.5 * (bounds[4] + bounds[5]);
  const double half =
      kFloorSpacing *
      std::ceil(0.6 * std::max(bounds[1] - bounds[0], bounds[5] - bounds[4]) / kFloorSpacing + 2);
  const double x0 = kFloorSpacing * std::round(cx / kFloorSpacing);
  const double z0 = kFloorSpacing * std::round(cz / kFloorSpacing);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const int n = static_cast<int>(std::lround(half / kFloorSpacing));
  for (int i = -n; i <= n; ++i) {
    const double x = x0 + i * kFloorSpacing;
    const double z = z0 + i * kFloorSpacing;
    const vtkIdType a = points->InsertNextPoint(x, y, z0 - half);
    const vtkIdType b = points->InsertNextPoint(x, y, z0 + half);
    const vtkIdType c = points->InsertNextPoint(x0 - half, y, z);
    const vtkIdType d = points->InsertNextPoint(x0 + half, y, z);
    const vtkIdType l1[2] = {a, b};
    const vtkIdType l2[2] = {c, d};
    lines->InsertNextCell(2, l1);
    lines->InsertNextCell(2, l2);
  }
  vtkNew<vtkPolyData> grid;
  grid->SetPoints(points);
  grid->SetLines(lines);
  vtkPolyDataMapper::SafeDownCast(floor_actor->GetMapper())->SetInputData(grid);
  floor_placed = true;
  update_floor_visibility();
}

void ModelScene::set_view(View view) {
  impl_->view = view;
  impl_->update_floor_visibility();
  double bounds[6];
  model_bounds(bounds);
  apply_view(impl_->renderer, view, bounds);
}

void ModelScene::model_bounds(double bounds[6]) const {
  if (!impl_->compute_bounds(bounds)) {
    for (int i = 0; i < 3; ++i) {
      bounds[2 * i] = -0.5;
      bounds[2 * i + 1] = 0.5;
    }
  }
}

bool ModelScene::Impl::compute_bounds(double bounds[6]) const {
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  auto add = [&](const double* box) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], box[2 * i]);
      hi[i] = std::max(hi[i], box[2 * i + 1]);
    }
  };
  for (vtkActor* actor : bone_actors) {
    if (actor->GetVisibility()) add(actor->GetBounds());
  }
  // Every path point (inactive ones too, so the camera does not jump as they come
  // and go), the drawn paths and the wraps shown.
  if (point_data && point_data->GetNumberOfPoints() > 0) {
    point_data->ComputeBounds();
    add(point_data->GetBounds());
  }
  for (const MusclePaths& m : muscles) {
    if (m.data->GetNumberOfPoints() > 0) {
      m.data->ComputeBounds();
      add(m.data->GetBounds());
    }
  }
  for (const DrawnWrap& w : wraps) {
    if (w.actor->GetVisibility()) add(w.actor->GetBounds());
  }
  if (lo[0] > hi[0]) return false;
  for (int i = 0; i < 3; ++i) {
    bounds[2 * i] = lo[i];
    bounds[2 * i + 1] = hi[i];
  }
  return true;
}

void ModelScene::set_antialiasing(bool on) {
  impl_->renderer->SetUseFXAA(on);
}

vtkRenderer* ModelScene::renderer() const {
  return impl_->renderer;
}
const std::vector<std::string>& ModelScene::warnings() const {
  return impl_->warnings;
}
int ModelScene::loaded_bone_count() const {
  return static_cast<int>(impl_->bone_actors.size());
}
vtkActor* ModelScene::muscle_actor(int muscle) const {
  if (muscle < 0 || static_cast<std::size_t>(muscle) >= impl_->muscles.size()) return nullptr;
  return impl_->muscles[muscle].actor;
}

vtkActor* ModelScene::wrap_actor(int object) const {
  if (object < 0 || static_cast<std::size_t>(object) >= impl_->wraps.size()) return nullptr;
  return impl_->wraps[object].actor;
}

}  // namespace reconsim::render
