#pragma once
#include <QOpenGLWidget>
#include <QPoint>
#include <vector>

#include "model/forward_kinematics.hpp"
#include "record/sample.hpp"
#include "sim/cell_settings.hpp"

namespace capek::console {

class ControllerFacade;

// The cell in 3D (legacy OpenGL, enough for a schematic): the arm drawn from FK of the measured
// joints, the tool and brush, the shoe on its stand, the external force as an arrow at the
// flange, the commanded arm as a translucent ghost with the reference point. Left drag orbits,
// right or middle drag pans, the wheel zooms. FK runs when new data arrives, never in paintGL.
class ArmView : public QOpenGLWidget {
  Q_OBJECT
 public:
  ArmView(ControllerFacade* facade, const CellSettings& cell, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {420, 420}; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void refresh();
  void drawArm(const std::vector<Eigen::Vector3d>& points, float alpha);
  void drawTool(const Pose& flange, float alpha);
  void drawScene();

  ControllerFacade* facade_;
  CellSettings cell_;
  std::vector<Eigen::Vector3d> measured_, commanded_;
  Pose flange_ = Pose::Identity(), flange_commanded_ = Pose::Identity();
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero(), reference_ = Eigen::Vector3d::Zero();
  double yaw_deg_ = -50, pitch_deg_ = 20, distance_m_ = 1.7;
  Eigen::Vector3d target_{0.35, 0, 0.4};
  QPoint last_mouse_;
  double last_t_ = -1;
};

}  // namespace capek::console
