#pragma once
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPoint>
#include <QPointF>
#include <QWidget>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "clean/cleaning_plan.hpp"
#include "model/forward_kinematics.hpp"
#include "record/sample.hpp"
#include "sim/cell_settings.hpp"

class QOpenGLFramebufferObject;

class QPainter;

namespace capek::console {

class ControllerFacade;

// The cell in 3D (legacy OpenGL, enough for a schematic): the arm drawn from FK of the measured
// joints, the tool and brush, the shoe on its stand (the cell's shoe parts, boxes and ellipsoids,
// where the shoe really stands: CellSettings::actual_shoe_pose(); a scanned shoe as its mesh), the
// external force as an arrow at the flange, the commanded arm as a translucent ghost with the
// reference point. A cleaning plan is drawn over the shoe (each stroke's contacts as a polyline,
// numbered in order, its approach point), and a cleaning's coverage as the grid's cells, green
// where brushed, red where not. Left drag orbits, right or middle drag pans, the wheel zooms.
//
// Rendered with OpenGL into an offscreen framebuffer at 10 Hz and shown as an image, not as a
// QOpenGLWidget: one QOpenGLWidget makes Qt compose the whole window through OpenGL on every
// repaint of any widget, which with software OpenGL (llvmpipe, Xvfb) took a third of the CPU
// for the plots' redraws alone. FK runs when new data arrives; paintEvent only draws the image.
class ArmView : public QWidget {
  Q_OBJECT
 public:
  ArmView(ControllerFacade* facade, const CellSettings& cell, QWidget* parent = nullptr);
  ~ArmView() override;
  QSize sizeHint() const override { return {420, 420}; }
  bool hasOpenGL() const { return gl_ok_; }
  // A pose the arm is about to be asked to move to (the calibration's next one), drawn as a blue
  // ghost with its tool until cleared (nullopt), so the operator sees it before confirming.
  void setTargetPose(const std::optional<JointVector>& q);
  bool hasTargetPose() const { return !target_points_.empty(); }
  // The cell as drawn (its shoe); `mesh`: a scanned shoe's surface (shoe frame), drawn when the
  // cell has no shoe parts. The facade's cellChanged() sets it.
  void setCell(const CellSettings& cell, std::shared_ptr<const TriangleMesh> mesh = nullptr);
  const CellSettings& cell() const { return cell_; }
  // The shoe as the cell will have it once a cleaning starts (another shoe file, another shift),
  // drawn translucent where it will stand while it differs from the cell's; nullopt: none.
  void setIncomingShoe(const std::optional<CellSettings>& cell);
  bool incomingShoeShown() const;
  // A cleaning plan to draw (null: none).
  void setCleaningPlan(std::shared_ptr<const CleaningPlan> plan);
  int cleaningStrokesShown() const { return plan_ ? static_cast<int>(plan_->strokes.size()) : 0; }
  // The facade's coverage grid drawn on the shoe (its running or last cleaning's).
  void setCoverageShown(bool on);
  bool coverageShown() const { return coverage_shown_; }
  int coverageCellsDrawn() const { return cells_drawn_; }
  int brushedCellsDrawn() const { return brushed_drawn_; }
  // The replay's source (widgets/replay_window): the view stops following the loop and draws the
  // joints it is given, so a replay never shows itself as the live arm. The live view keeps its source.
  void setFollowsLoop(bool follows) { follows_loop_ = follows; }
  void showSample(const Sample& s);
  const JointVector& shownJoints() const { return shown_q_; }
  const JointVector& shownCommandedJoints() const { return shown_qc_; }  // the ghost's
  // The stroke numbers as last drawn, in widget coordinates (for tests and people).
  const std::vector<std::pair<QPointF, QString>>& labels() const { return labels_; }

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void refresh();
  void render();  // the scene into the framebuffer, then into frame_
  void drawAxesMarker(QPainter& p) const;  // the base frame's axes, in a corner
  void followTool();                       // frames the arm and its tool (until the operator does)
  void initialize_gl();
  void paint_gl(int w, int h);
  void drawArm(const std::vector<Eigen::Vector3d>& points, float alpha, bool target = false);
  void drawTool(const Pose& flange, float alpha, bool target = false);
  void drawScene();
  void drawShoe(const CellSettings& cell, float alpha = 1.0f);
  void drawCleaning();  // the plan and the coverage, after the scene

  ControllerFacade* facade_;
  CellSettings cell_;
  std::vector<Eigen::Vector3d> measured_, commanded_, target_points_;
  JointVector shown_qc_ = JointVector::Zero();
  Pose target_flange_ = Pose::Identity();
  Pose flange_ = Pose::Identity(), flange_commanded_ = Pose::Identity();
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero(), reference_ = Eigen::Vector3d::Zero();
  double yaw_deg_ = -50, pitch_deg_ = 20, distance_m_ = 1.7;
  bool operator_framed_ = false;  // the operator panned or zoomed: the view stays where they put it
  bool first_frame_ = true;
  Eigen::Vector3d target_{0.35, 0, 0.4};
  QPoint last_mouse_;
  QOpenGLContext context_;
  QOffscreenSurface surface_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  bool gl_ok_ = false, gl_initialised_ = false;
  QImage frame_;
  double last_t_ = -1;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::shared_ptr<const CleaningPlan> plan_;
  std::optional<CellSettings> incoming_;
  std::vector<Eigen::Vector3d> approach_points_;  // per stroke, the brush's centre where it starts
  bool coverage_shown_ = false, focused_on_shoe_ = false;
  int cells_drawn_ = 0, brushed_drawn_ = 0;
  std::vector<std::pair<QPointF, QString>> labels_;
  bool follows_loop_ = true;
  JointVector shown_q_ = JointVector::Zero();
};

}  // namespace capek::console
