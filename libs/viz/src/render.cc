#include "motid/viz/render.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "annotations.h"
#include "canvas.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "ticks.h"
#include "view.h"

namespace motid {
namespace {

using internal::Canvas;
using internal::Vec2;
using internal::View;

constexpr Color kTextColor{25, 25, 25};
constexpr Color kFrameColors[3] = {{220, 50, 50}, {40, 160, 60}, {40, 90, 220}};

Color Darker(Color c, double t) { return Mix(c, kColorBlack, t); }

// A 2-D shape after projection, drawn in order of decreasing depth.
struct Shape {
  enum class Kind { kSegment, kSphere, kDot, kCross, kRing };
  Kind kind = Kind::kSegment;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  double depth = 0.0;
  Color color;
  double size = 1.0;  // width of a segment, radius of a sphere, dot or ring, half-width of a cross
  bool dashed = false;
  double phase = 0.0;  // dash pattern offset at `a` [px]
  bool outlined = false;
};

// Collects shapes of one layer (e.g. one snapshot) and draws them far to near.
class Layer {
 public:
  // `intensity` blends every colour from the background (0) to itself (1); depth fading runs
  // from `fade_near` to `fade_far` [m].
  Layer(const View& view, const RenderOptions& o, double intensity, double fade_near,
        double fade_far)
      : view_(view), o_(o), intensity_(intensity), fade_near_(fade_near), fade_far_(fade_far) {}

  void AddSegment(const Vector3& p, const Vector3& q, Color color, double width, bool outlined,
                  bool dashed = false, double* phase = nullptr) {
    Vector3 a = view_.ToCamera(p), b = view_.ToCamera(q);
    const double near = view_.near();
    if (a.z() < near && b.z() < near) return;
    // Cut the part behind the near plane.
    if (a.z() < near) a = b + (near - b.z()) / (a.z() - b.z()) * (a - b);
    if (b.z() < near) b = a + (near - a.z()) / (b.z() - a.z()) * (b - a);
    Shape s;
    s.kind = Shape::Kind::kSegment;
    s.a = view_.ToPixel(a);
    s.b = view_.ToPixel(b);
    s.depth = 0.5 * (a.z() + b.z());
    s.color = color;
    s.size = width * Scale(s.depth);
    s.outlined = outlined;
    s.dashed = dashed;
    if (phase) {
      s.phase = *phase;
      *phase += (s.b - s.a).norm();
    }
    shapes_.push_back(s);
  }

  // `depth` overrides the sorting depth of the point (not its size) when given.
  void AddPoint(const Vector3& p, Shape::Kind kind, Color color, double size,
                std::optional<double> depth = std::nullopt) {
    const Vector3 c = view_.ToCamera(p);
    if (!c.allFinite() || c.z() < view_.near()) return;
    Shape s;
    s.kind = kind;
    s.a = view_.ToPixel(c);
    s.depth = depth ? *depth : c.z();
    s.color = color;
    s.size = size * Scale(c.z());
    shapes_.push_back(s);
  }

  /// Depth of a world point along the view axis [m].
  double Depth(const Vector3& p) const { return view_.ToCamera(p).z(); }

  void AddPoint(const Vector3& p, MarkerShape shape, Color color, double size) {
    const Shape::Kind kind = shape == MarkerShape::kDot    ? Shape::Kind::kDot
                             : shape == MarkerShape::kRing ? Shape::Kind::kRing
                                                           : Shape::Kind::kCross;
    AddPoint(p, kind, color, size);
  }

  void AddPath(const Path& path) {
    double phase = 0.0;
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      if (!path.points[k - 1].allFinite() || !path.points[k].allFinite()) continue;
      AddSegment(path.points[k - 1], path.points[k], path.color, path.width, false, path.dashed,
                 &phase);
    }
  }

  void Draw(Canvas* canvas) {
    std::stable_sort(shapes_.begin(), shapes_.end(),
                     [](const Shape& x, const Shape& y) { return x.depth > y.depth; });
    for (const Shape& s : shapes_) DrawShape(canvas, s);
  }

 private:
  // Perspective size factor, relative to the depth of the camera target.
  double Scale(double depth) const {
    return std::clamp(view_.target_depth() / std::max(depth, 1e-9), 0.6, 1.6);
  }

  Color Shade(Color c, double depth) const {
    c = Mix(o_.background, c, intensity_);
    if (o_.depth_fade > 0.0 && fade_far_ > fade_near_) {
      const double t = std::clamp((depth - fade_near_) / (fade_far_ - fade_near_), 0.0, 1.0);
      c = Mix(c, o_.background, o_.depth_fade * t);
    }
    return c;
  }

  void DrawShape(Canvas* canvas, const Shape& s) const {
    const Color c = Shade(s.color, s.depth);
    switch (s.kind) {
      case Shape::Kind::kSegment:
        if (s.outlined) canvas->Line(s.a, s.b, Darker(c, 0.35), s.size + 2.0);
        if (s.dashed) {
          canvas->DashedLine(s.a, s.b, c, s.size, 3.0 * s.size + 4.0, 2.0 * s.size + 3.0, s.phase);
        } else {
          canvas->Line(s.a, s.b, c, s.size);
        }
        break;
      case Shape::Kind::kSphere:
        // A ball with a darker rim, so that overlapping joints stay apart.
        canvas->FillCircle(s.a, s.size, Darker(c, 0.45));
        canvas->FillCircle(s.a, std::max(0.5, s.size - 1.3), c);
        break;
      case Shape::Kind::kDot:
        canvas->FillCircle(s.a, s.size + 1.0, Mix(c, kColorWhite, 0.85));
        canvas->FillCircle(s.a, s.size, c);
        break;
      case Shape::Kind::kCross: {
        const double h = s.size;
        const double w = std::max(1.5, 0.35 * h);
        canvas->Line(s.a + Vec2(-h, -h), s.a + Vec2(h, h), c, w);
        canvas->Line(s.a + Vec2(-h, h), s.a + Vec2(h, -h), c, w);
        break;
      }
      case Shape::Kind::kRing:
        canvas->Circle(s.a, s.size, c, std::max(1.5, 0.3 * s.size));
        canvas->FillCircle(s.a, std::max(1.0, 0.25 * s.size), c);
        break;
    }
  }

  const View& view_;
  const RenderOptions& o_;
  double intensity_, fade_near_, fade_far_;
  std::vector<Shape> shapes_;
};

void AddModel(const Model& model, const Data& data, const RenderOptions& o, Layer* layer) {
  // A joint is sorted just in front of the segments that meet at it, so that it caps their ends
  // (drawn strictly by depth, a segment towards the viewer would cut a ball into a crescent).
  std::vector<double> joint_depth(model.num_links());
  for (int i = 0; i < model.num_links(); ++i) joint_depth[i] = layer->Depth(data.pose[i].p);
  for (int i = 0; i < model.num_links(); ++i) {
    const int parent = model.parent(i);
    if (parent < 0) continue;
    const double d = layer->Depth(0.5 * (data.pose[i].p + data.pose[parent].p));
    joint_depth[i] = std::min(joint_depth[i], d);
    joint_depth[parent] = std::min(joint_depth[parent], d);
  }
  for (int i = 0; i < model.num_links(); ++i) {
    const Vector3& p = data.pose[i].p;
    const int parent = model.parent(i);
    if (o.draw_segments && parent >= 0 && (p - data.pose[parent].p).norm() > 1e-9)
      layer->AddSegment(data.pose[parent].p, p, o.segment_color, o.segment_width, true);
    const double depth = joint_depth[i] - 1e-9;
    if (o.draw_joints) {
      if (model.joint_type(i) != JointType::kFixed) {
        layer->AddPoint(p, Shape::Kind::kSphere, o.joint_color, o.joint_radius, depth);
      } else if (model.children(i).empty()) {
        layer->AddPoint(p, Shape::Kind::kSphere, Darker(o.segment_color, 0.2), 0.6 * o.joint_radius,
                        depth);
      }
    }
    if (o.draw_frames)
      for (int k = 0; k < 3; ++k)
        layer->AddSegment(p, p + o.frame_axis_length * data.pose[i].R.col(k), kFrameColors[k],
                          o.frame_width, false);
  }
}

void AddMarkers(const std::vector<Vector3>& model_markers,
                const std::vector<Vector3>& measured_markers, const RenderOptions& o,
                Layer* layer) {
  if (o.draw_marker_residuals)
    for (std::size_t k = 0; k < std::min(model_markers.size(), measured_markers.size()); ++k)
      if (model_markers[k].allFinite() && measured_markers[k].allFinite())
        layer->AddSegment(model_markers[k], measured_markers[k], o.residual_color, 1.2, false);
  for (const Vector3& m : model_markers)
    layer->AddPoint(m, Shape::Kind::kDot, o.model_marker_color, o.marker_size);
  for (const Vector3& m : measured_markers)
    layer->AddPoint(m, Shape::Kind::kCross, o.measured_marker_color, o.marker_size);
}

void AddPaths(const RenderOptions& o, Layer* layer) {
  for (const Path& path : o.paths) layer->AddPath(path);
}

// Point sets annotate the scene (targets, reference points): they go on a layer of their own above
// the model and the paths through them.
void AddPointSets(const RenderOptions& o, Layer* layer) {
  for (const PointSet& set : o.point_sets)
    for (const Vector3& p : set.points) layer->AddPoint(p, set.shape, set.color, set.size);
}

// A square grid on z = ground_height around the footprint of `box`, drawn under everything.
void DrawGround(const View& view, const BoundingBox& box, const RenderOptions& o, Canvas* canvas) {
  if (!o.draw_ground || box.empty()) return;
  const Vector3 size = box.max - box.min;
  const double extent = std::max({size.x(), size.y(), 0.5 * size.z(), 0.2});
  const double spacing =
      o.ground_spacing > 0.0 ? o.ground_spacing : internal::NiceStep(1.6 * extent, 8);
  const double pad = 0.3 * extent;
  const double x0 = std::floor((box.min.x() - pad) / spacing) * spacing;
  const double x1 = std::ceil((box.max.x() + pad) / spacing) * spacing;
  const double y0 = std::floor((box.min.y() - pad) / spacing) * spacing;
  const double y1 = std::ceil((box.max.y() + pad) / spacing) * spacing;
  if ((x1 - x0) / spacing > 400 || (y1 - y0) / spacing > 400) return;
  const double z = o.ground_height;
  auto line = [&](const Vector3& p, const Vector3& q) {
    Vector3 a = view.ToCamera(p), b = view.ToCamera(q);
    const double near = view.near();
    if (a.z() < near && b.z() < near) return;
    if (a.z() < near) a = b + (near - b.z()) / (a.z() - b.z()) * (a - b);
    if (b.z() < near) b = a + (near - a.z()) / (b.z() - a.z()) * (b - a);
    canvas->Line(view.ToPixel(a), view.ToPixel(b), o.ground_color, 1.0);
  };
  for (double x = x0; x <= x1 + 1e-9 * spacing; x += spacing)
    line(Vector3(x, y0, z), Vector3(x, y1, z));
  for (double y = y0; y <= y1 + 1e-9 * spacing; y += spacing)
    line(Vector3(x0, y, z), Vector3(x1, y, z));
}

void DrawText(const std::string& text, Canvas* canvas) {
  constexpr double kScale = 0.6, kStroke = 1.3;
  const internal::TextSize t = Canvas::MeasureText("Ag", kScale, kStroke);
  double baseline = 12.0 + t.ascent;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line); baseline += 1.5 * t.height())
    canvas->Text(line, {12.0, baseline}, kScale, kTextColor, kStroke);
}

void Check(const Camera& camera, const RenderOptions& o, const char* function) {
  std::string why;
  if (!camera.IsValid(&why)) throw Error(std::string(function) + ": " + why);
  if (!o.IsValid(&why)) throw Error(std::string(function) + ": " + why);
}

// Depth range over which colours fade: the scene's bounding sphere seen from the camera.
std::pair<double, double> FadeRange(const View& view, const BoundingBox& box) {
  if (box.empty()) return {0.0, 0.0};
  const double centre = view.ToCamera(box.center()).z();
  const double r = std::max(box.radius(), 1e-3);
  return {centre - r, centre + r};
}

// Length of the drawn world axes: a round fifth of the scene's size.
double AxisLength(const BoundingBox& box) {
  const double size = box.empty() ? 1.0 : std::max((box.max - box.min).norm(), 0.1);
  return internal::NiceStep(0.2 * size, 1);
}

bool HasFinite(const std::vector<Vector3>& points) {
  for (const Vector3& p : points)
    if (p.allFinite()) return true;
  return false;
}

}  // namespace

bool RenderOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& reason) {
    if (why) *why = "render options: " + reason;
    return false;
  };
  if (supersample < 1 || supersample > 4)
    return fail("supersample = " + std::to_string(supersample) + " is outside 1 - 4");
  const std::pair<const char*, double> sizes[] = {{"segment_width", segment_width},
                                                  {"joint_radius", joint_radius},
                                                  {"frame_axis_length", frame_axis_length},
                                                  {"frame_width", frame_width},
                                                  {"marker_size", marker_size},
                                                  {"ground_spacing", ground_spacing},
                                                  {"depth_fade", depth_fade}};
  for (const auto& [name, value] : sizes)
    if (!(value >= 0.0) || !std::isfinite(value))
      return fail(std::string(name) + " must be finite and >= 0");
  if (!std::isfinite(ground_height)) return fail("ground_height must be finite");
  for (std::size_t k = 0; k < paths.size(); ++k)
    if (!(paths[k].width > 0.0) || !std::isfinite(paths[k].width))
      return fail("paths[" + std::to_string(k) + "].width must be positive and finite");
  for (std::size_t k = 0; k < point_sets.size(); ++k)
    if (!(point_sets[k].size > 0.0) || !std::isfinite(point_sets[k].size))
      return fail("point_sets[" + std::to_string(k) + "].size must be positive and finite");
  return true;
}

void RenderModel(const Model& model, const Data& data,
                 const std::vector<Vector3>& model_markers_world,
                 const std::vector<Vector3>& measured_markers_world, const Camera& camera,
                 const RenderOptions& options, Image* out) {
  Check(camera, options, "RenderModel");
  if (data.num_links() != model.num_links())
    throw Error("RenderModel: the data has " + std::to_string(data.num_links()) +
                " links, the model '" + model.name() + "' has " +
                std::to_string(model.num_links()));
  if (options.draw_marker_residuals && !model_markers_world.empty() &&
      !measured_markers_world.empty() &&
      model_markers_world.size() != measured_markers_world.size())
    throw Error("RenderModel: " + std::to_string(model_markers_world.size()) +
                " model markers but " + std::to_string(measured_markers_world.size()) +
                " measured markers; residual lines pair them by index");

  const View view(camera);
  BoundingBox box = LinkOriginsBox(data);
  box.Extend(model_markers_world);
  box.Extend(measured_markers_world);
  const auto [fade_near, fade_far] = FadeRange(view, box);

  Canvas canvas(camera.width, camera.height, options.background, options.supersample);
  DrawGround(view, box, options, &canvas);
  Layer layer(view, options, 1.0, fade_near, fade_far);
  AddModel(model, data, options, &layer);
  AddMarkers(model_markers_world, measured_markers_world, options, &layer);
  AddPaths(options, &layer);
  layer.Draw(&canvas);
  Layer points(view, options, 1.0, fade_near, fade_far);
  AddPointSets(options, &points);
  points.Draw(&canvas);
  DrawText(options.text, &canvas);
  internal::DrawTitle(options.title, &canvas);
  if (options.draw_axes) internal::DrawWorldAxes(view, Vector3::Zero(), AxisLength(box), &canvas);
  if (options.draw_scale) internal::DrawScaleBar(view, &canvas);
  if (options.draw_legend)
    internal::DrawMarkerLegend(options, HasFinite(model_markers_world),
                               HasFinite(measured_markers_world), &canvas);
  *out = canvas.ToImage();
}

void RenderModel(const Model& model, const Data& data, const Camera& camera,
                 const RenderOptions& options, Image* out) {
  RenderModel(model, data, {}, {}, camera, options, out);
}

void RenderMotionSnapshots(const Model& model, const std::vector<VectorX>& q_snapshots,
                           const std::vector<Vector3>& end_effector_path,
                           const std::vector<Vector3>& targets, const Camera& camera,
                           const SnapshotOptions& options, Image* out) {
  const RenderOptions& o = options.render;
  Check(camera, o, "RenderMotionSnapshots");
  if (!(options.first_intensity >= 0.0 && options.first_intensity <= 1.0))
    throw Error("RenderMotionSnapshots: first_intensity must be in [0, 1]");
  if (!(options.path_width > 0.0) || !(options.target_size > 0.0) ||
      !std::isfinite(options.path_width) || !std::isfinite(options.target_size))
    throw Error("RenderMotionSnapshots: path_width and target_size must be positive and finite");
  if (!options.times.empty() && options.times.size() != q_snapshots.size())
    throw Error("RenderMotionSnapshots: " + std::to_string(options.times.size()) + " times for " +
                std::to_string(q_snapshots.size()) + " snapshots");
  for (double t : options.times)
    if (!std::isfinite(t)) throw Error("RenderMotionSnapshots: a snapshot time is not finite");

  const View view(camera);
  BoundingBox box = LinkOriginsBox(model, q_snapshots);  // checks the sizes of q
  box.Extend(end_effector_path);
  box.Extend(targets);
  const auto [fade_near, fade_far] = FadeRange(view, box);

  Canvas canvas(camera.width, camera.height, o.background, o.supersample);
  DrawGround(view, box, o, &canvas);
  Data data(model);
  const std::size_t n = q_snapshots.size();
  std::vector<Vector3> label_points;  // the highest link origin of each snapshot
  for (std::size_t k = 0; k < n; ++k) {
    ComputeForwardKinematics(model, q_snapshots[k], &data);
    Vector3 top = data.pose[0].p;
    for (int i = 1; i < model.num_links(); ++i)
      if (data.pose[i].p.z() > top.z()) top = data.pose[i].p;
    label_points.push_back(top);
    const double t = n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 1.0;
    Layer layer(view, o, options.first_intensity + (1.0 - options.first_intensity) * t, fade_near,
                fade_far);
    AddModel(model, data, o, &layer);
    layer.Draw(&canvas);
  }
  Layer paths(view, o, 1.0, fade_near, fade_far);
  paths.AddPath(Path{end_effector_path, options.path_color, options.path_width, false});
  AddPaths(o, &paths);
  paths.Draw(&canvas);
  Layer points(view, o, 1.0, fade_near, fade_far);
  for (const Vector3& p : targets)
    points.AddPoint(p, MarkerShape::kRing, options.target_color, options.target_size);
  AddPointSets(o, &points);
  points.Draw(&canvas);
  DrawText(o.text, &canvas);
  if (options.draw_axes) internal::DrawWorldAxes(view, Vector3::Zero(), AxisLength(box), &canvas);
  if (options.draw_scale) internal::DrawScaleBar(view, &canvas);
  // Time labels that do not overlap: the first and the last snapshot first, then the others in
  // time order where there is room.
  std::vector<PixelBox> taken;
  const std::size_t num_times = options.times.size();
  std::vector<std::size_t> label_order;
  if (num_times > 0) label_order = {0};
  if (num_times > 1) label_order.push_back(num_times - 1);
  for (std::size_t k = 1; k + 1 < num_times; ++k) label_order.push_back(k);
  for (const std::size_t k : label_order)
    internal::DrawPointLabel(view, label_points[k], internal::TimeLabel(options.times[k]),
                             {60, 60, 60}, &canvas, &taken);
  internal::DrawTitle(o.title, &canvas);
  *out = canvas.ToImage();
}

std::vector<Vector3> LinkOriginPath(const Model& model, const std::vector<VectorX>& q, int link) {
  if (link < 0 || link >= model.num_links())
    throw Error("LinkOriginPath: link " + std::to_string(link) + " is not a link of the model '" +
                model.name() + "' (" + std::to_string(model.num_links()) + " links)");
  Data data(model);
  std::vector<Vector3> path;
  path.reserve(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (q[k].size() != model.nq())
      throw Error("LinkOriginPath: configuration " + std::to_string(k) + " has " +
                  std::to_string(q[k].size()) + " coordinates, the model '" + model.name() +
                  "' has " + std::to_string(model.nq()));
    ComputeForwardKinematics(model, q[k], &data);
    path.push_back(data.pose[link].p);
  }
  return path;
}

}  // namespace motid
