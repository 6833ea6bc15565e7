#include "OsteotomyPreview.h"

#include <Eigen/Geometry>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/State.h"
#include "reconsim/surgery/Osteotomy.h"

namespace reconsim::osteotomy {

namespace {
constexpr int kMargin = 8;          // pixels
constexpr double kDotRadius = 2.5;  // pixels
}  // namespace

OsteotomyPreview::OsteotomyPreview(QWidget* parent) : QWidget(parent) {
  setToolTip(tr("The cut seen along the plane: gray stays, blue moves, orange is where it goes"));
}

QSize OsteotomyPreview::sizeHint() const {
  return {220, 160};
}

QSize OsteotomyPreview::minimumSizeHint() const {
  return {60, 60};
}

void OsteotomyPreview::clear() {
  marks_.clear();
  update();
}

int OsteotomyPreview::movingMarkCount() const {
  return static_cast<int>(
      std::count_if(marks_.begin(), marks_.end(), [](const Mark& m) { return m.moving; }));
}

void OsteotomyPreview::setOsteotomy(const Model& model, const Osteotomy& op) {
  const OsteotomyPlan plan = plan_osteotomy(model, op);
  const Eigen::Vector3d normal = op.normal.normalized();
  // Across the plane: the segment axis least aligned with the normal, made
  // perpendicular to it.
  Eigen::Index least = 0;
  normal.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d across =
      (Eigen::Vector3d::Unit(least) - normal * normal[least]).normalized();
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(op.angle, op.axis.normalized()).toRotationMatrix();
  auto view = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d d = x - op.point;
    return Eigen::Vector2d(across.dot(d), normal.dot(d));
  };
  marks_.clear();
  auto add = [&](const Eigen::Vector3d& x, bool moving, bool joint) {
    const Eigen::Vector3d moved =
        moving ? Eigen::Vector3d(rotation * (x - op.pivot) + op.pivot + op.translation) : x;
    marks_.push_back(Mark{view(x), view(moved), moving, joint});
  };
  const State state(model);
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.parent != plan.segment && joint.child != plan.segment) continue;
    const Eigen::Vector3d origin = joint.parent == plan.segment
                                       ? joint_transform(model, joint, state).translation
                                       : Eigen::Vector3d::Zero();
    const bool moving = std::find(plan.moving_joints.begin(), plan.moving_joints.end(), j) !=
                        plan.moving_joints.end();
    add(origin, moving, true);
  }
  for (const Muscle& muscle : model.muscles) {
    for (const PathPoint& point : muscle.points) {
      if (point.segment != plan.segment) continue;
      add(point.position, normal.dot(point.position - op.point) * plan.moving_side > 0.0, false);
    }
  }
  update();
}

void OsteotomyPreview::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  if (marks_.empty()) return;
  // One scale for both directions (the drawing keeps its proportions), the plane
  // through the middle.
  double extent = 1e-3;  // m: a bone with only points on the plane still draws
  for (const Mark& m : marks_) {
    extent = std::max({extent, m.at.cwiseAbs().maxCoeff(), m.moved.cwiseAbs().maxCoeff()});
  }
  const double half = std::max(1, std::min(width(), height()) / 2 - kMargin);
  const double scale = half / extent;
  const QPointF centre(width() / 2.0, height() / 2.0);
  auto pixel = [&](const Eigen::Vector2d& v) {
    return centre + QPointF(v.x() * scale, -v.y() * scale);
  };
  painter.setPen(QPen(palette().text().color(), 1.0, Qt::DashLine));
  painter.drawLine(QPointF(0, centre.y()), QPointF(width(), centre.y()));
  const QColor stays(140, 140, 140), moves(40, 90, 200), moved(230, 120, 20);
  for (const Mark& m : marks_) {
    auto draw = [&](const Eigen::Vector2d& at, const QColor& color) {
      painter.setPen(Qt::NoPen);
      painter.setBrush(color);
      const QPointF p = pixel(at);
      const double r = m.joint ? 2 * kDotRadius : kDotRadius;
      if (m.joint) {
        painter.drawRect(QRectF(p.x() - r, p.y() - r, 2 * r, 2 * r));
      } else {
        painter.drawEllipse(p, r, r);
      }
    };
    if (!m.moving) {
      draw(m.at, stays);
      continue;
    }
    draw(m.at, moves);
    if ((m.moved - m.at).norm() * scale > 0.5) {
      painter.setPen(QPen(moved, 1.0));
      painter.drawLine(pixel(m.at), pixel(m.moved));
    }
    draw(m.moved, moved);
  }
}

}  // namespace reconsim::osteotomy
