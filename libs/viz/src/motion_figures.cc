#include "motid/viz/motion_figures.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/viz/image.h"
#include "motid/viz/plot.h"
#include "motid/viz/render.h"

namespace motid {

std::vector<std::string> WriteMotionFigures(const std::filesystem::path& dir, const Model& model,
                                            const VectorX& times, const MatrixX& q,
                                            const MatrixX& tau,
                                            const MotionFigureOptions& options) {
  std::vector<std::string> joint_plots;
  const Eigen::Index K = times.size();
  // Fig. 3: snapshots, the end-effector path and the targets.
  const int ee = options.end_effector_link >= 0 ? options.end_effector_link : model.num_links() - 1;
  const Vector3& ee_offset = options.end_effector_offset;
  const std::vector<Vector3>& targets = options.targets;
  std::vector<VectorX> all(K), snapshots;
  for (Eigen::Index k = 0; k < K; ++k) all[k] = q.row(k).transpose();
  const int n = options.num_snapshots;
  SnapshotOptions so;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(std::lround(double(i) * (K - 1) / (n - 1)));
    snapshots.push_back(all[static_cast<size_t>(k)]);
    so.times.push_back(times[k]);
  }
  std::vector<Vector3> path;
  Data data(model);
  for (Eigen::Index k = 0; k < K; k += std::max<Eigen::Index>(1, K / 400)) {
    ComputeForwardKinematics(model, all[k], &data);
    path.push_back(data.pose[ee].p + data.pose[ee].R * ee_offset);
  }
  BoundingBox box = LinkOriginsBox(model, snapshots);
  for (const Vector3& p : targets) box.Extend(p);
  const Camera camera = FrameBox(box, options.framing);
  so.render.draw_ground = false;
  so.render.title = "motion snapshots, end-effector path and targets";
  Image image;
  RenderMotionSnapshots(model, snapshots, path, targets, camera, so, &image);
  WritePng((dir / "snapshots.png").string(), image);

  // Fig. 4: the torques of the chosen joints, with their limits.
  std::vector<int> joints = options.torque_plot_joints;
  if (joints.empty())
    for (int i = 0; i < model.num_links() && joints.empty(); ++i)
      if (model.link(i).nv > 0) joints.push_back(i);
  std::vector<PlotPanel> panels;
  const std::vector<double> x(times.data(), times.data() + K);
  const char* axis[] = {"x", "y", "z", "4", "5", "6"};
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    PlotPanel panel;
    panel.options.title = link.joint_name + " torque";
    panel.options.x_label = "time [s]";
    panel.options.y_label = "torque [N m]";
    panel.options.width = 700;
    panel.options.height = 420;
    double limit = 0.0;
    for (int c = 0; c < link.nv; ++c) {
      PlotSeries series;
      series.label = link.nv == 1 ? "tau" : std::string("tau_") + axis[c];
      series.x = x;
      for (Eigen::Index k = 0; k < K; ++k) series.y.push_back(tau(k, link.idx_v + c));
      panel.series.push_back(std::move(series));
      if (options.torque_limits.size() == model.nv())
        limit = std::max(limit, options.torque_limits[link.idx_v + c]);
    }
    if (limit > 0.0) {
      panel.options.reference_lines.push_back({limit, "limit"});
      panel.options.reference_lines.push_back({-limit, "-limit"});
    }
    if (std::find(joints.begin(), joints.end(), i) != joints.end()) {
      joint_plots.push_back("torque_" + link.joint_name + ".png");
      WritePlot((dir / joint_plots.back()).string(), panel.series, panel.options);
    }
    panels.push_back(std::move(panel));
  }
  WritePlotGrid((dir / "torques.png").string(), panels, 2, "joint torques");
  return joint_plots;
}

}  // namespace motid
