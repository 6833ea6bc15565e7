// A small 2D drawing of a planned osteotomy, in the cut segment's frame seen along
// the plane: the plane is the horizontal line, the normal points up. The joint
// origins (squares) and muscle path points (dots) of the bone are gray on the side
// that stays and blue on the side that moves, where they are, and orange where the
// repositioning puts them. The bone surfaces are OsteotomyView3D's.
#pragma once

#include <Eigen/Core>
#include <QWidget>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::osteotomy {

class OsteotomyPreview : public QWidget {
  Q_OBJECT

 public:
  explicit OsteotomyPreview(QWidget* parent = nullptr);

  // Draws `op` on `model` (plan_osteotomy must accept it: it throws otherwise).
  void setOsteotomy(const Model& model, const Osteotomy& op);
  void clear();

  // For tests: how many marks are drawn on the moving side.
  Q_INVOKABLE int movingMarkCount() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Mark {
    Eigen::Vector2d at;     // in the view's plane (m): across the plane, along the normal
    Eigen::Vector2d moved;  // after the repositioning (== at when it stays)
    bool moving = false;
    bool joint = false;
  };
  std::vector<Mark> marks_;
};

}  // namespace reconsim::osteotomy
