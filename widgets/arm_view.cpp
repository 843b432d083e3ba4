#include "arm_view.hpp"

#include <GL/gl.h>

#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QFontMetrics>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "controller_facade.hpp"

namespace capek::console {
namespace {

void color(float r, float g, float b, float a) {
  glColor4f(r, g, b, a);
}

// A cylinder (or a cone, r1 = 0) from a to b.
void cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r0, double r1, int n = 14) {
  const Eigen::Vector3d axis = b - a;
  const double len = axis.norm();
  if (len < 1e-9) return;
  const Eigen::Vector3d z = axis / len;
  const Eigen::Vector3d x =
      (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double ang = 2 * M_PI * i / n;
    const Eigen::Vector3d d = std::cos(ang) * x + std::sin(ang) * y;
    glNormal3d(d.x(), d.y(), d.z());
    const Eigen::Vector3d p0 = a + r0 * d, p1 = b + r1 * d;
    glVertex3d(p0.x(), p0.y(), p0.z());
    glVertex3d(p1.x(), p1.y(), p1.z());
  }
  glEnd();
  // Caps.
  for (int end = 0; end < 2; ++end) {
    const double r = end ? r1 : r0;
    if (r <= 0) continue;
    const Eigen::Vector3d c = end ? b : a;
    const Eigen::Vector3d nz = end ? z : Eigen::Vector3d(-z);
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(nz.x(), nz.y(), nz.z());
    glVertex3d(c.x(), c.y(), c.z());
    for (int i = 0; i <= n; ++i) {
      const double ang = 2 * M_PI * i / n;
      const Eigen::Vector3d p = c + r * (std::cos(ang) * x + std::sin(ang) * y);
      glVertex3d(p.x(), p.y(), p.z());
    }
    glEnd();
  }
}

// An axis-aligned box in the current frame: centre c, half sizes h.
void box(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  static const double normals[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  auto corner = [&](int i) {
    return Eigen::Vector3d(c.x() + ((i & 4) ? h.x() : -h.x()), c.y() + ((i & 2) ? h.y() : -h.y()),
                           c.z() + ((i & 1) ? h.z() : -h.z()));
  };
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3dv(normals[f]);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = corner(faces[f][k]);
      glVertex3d(p.x(), p.y(), p.z());
    }
  }
  glEnd();
}

// An axis-aligned ellipsoid in the current frame: centre c, semi-axes h.
void ellipsoid(const Eigen::Vector3d& c, const Eigen::Vector3d& h, int rings = 12, int sectors = 20) {
  for (int i = 0; i < rings; ++i) {
    const double a0 = M_PI * (static_cast<double>(i) / rings - 0.5), a1 = M_PI * (static_cast<double>(i + 1) / rings - 0.5);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= sectors; ++j) {
      const double b = 2 * M_PI * j / sectors;
      for (const double a : {a1, a0}) {
        const Eigen::Vector3d u(std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a));
        const Eigen::Vector3d n = u.cwiseQuotient(h).normalized();  // the surface normal of the ellipsoid
        glNormal3d(n.x(), n.y(), n.z());
        const Eigen::Vector3d p = c + u.cwiseProduct(h);
        glVertex3d(p.x(), p.y(), p.z());
      }
    }
    glEnd();
  }
}

void multiply(const Pose& pose) {
  const Eigen::Matrix4d m = pose.matrix();
  glMultMatrixd(m.data());  // column-major, as OpenGL wants
}

std::vector<Eigen::Vector3d> arm_points(const KinematicState& k) {
  std::vector<Eigen::Vector3d> p;
  p.push_back(Eigen::Vector3d::Zero());
  for (int i = 1; i <= kJoints; ++i) {
    const Eigen::Vector3d o = k.frames[i].translation();
    if ((o - p.back()).norm() > 1e-4) p.push_back(o);
  }
  p.push_back(k.F);
  return p;
}

}  // namespace

ArmView::ArmView(ControllerFacade* facade, const CellSettings& cell, QWidget* parent)
    : QWidget(parent), facade_(facade), cell_(cell) {
  setObjectName(QStringLiteral("armView"));
  setMinimumSize(200, 200);
  QSurfaceFormat format;
  format.setDepthBufferSize(24);
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setProfile(QSurfaceFormat::CompatibilityProfile);  // legacy GL
  surface_.setFormat(format);
  surface_.create();
  context_.setFormat(format);
  gl_ok_ = surface_.isValid() && context_.create();
  connect(facade_, &ControllerFacade::updated, this, &ArmView::refresh);
  connect(facade_, &ControllerFacade::cellChanged, this,
          [this] { setCell(facade_->shown_cell(), facade_->shown_shoe_mesh()); });
}

ArmView::~ArmView() {
  if (gl_ok_ && context_.makeCurrent(&surface_)) {
    fbo_.reset();
    context_.doneCurrent();
  }
}

void ArmView::render() {
  if (!gl_ok_ || !isVisible() || width() < 2 || height() < 2) return;
  if (!context_.makeCurrent(&surface_)) return;
  const qreal dpr = devicePixelRatioF();
  const QSize size(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  if (!fbo_ || fbo_->size() != size) {
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(size, QOpenGLFramebufferObject::Depth);
  }
  fbo_->bind();
  if (!gl_initialised_) {
    initialize_gl();
    gl_initialised_ = true;
  }
  paint_gl(size.width(), size.height());
  glFinish();
  frame_ = fbo_->toImage();
  frame_.setDevicePixelRatio(dpr);
  fbo_->release();
  context_.doneCurrent();
  update();
}

void ArmView::drawAxesMarker(QPainter& p) const {
  // The base frame's axes as the camera turns them (the same rotations as paint_gl), in the lower
  // left corner: which way x, y and z point, whatever the view.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(pitch_deg_ * M_PI / 180, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(yaw_deg_ * M_PI / 180, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const QPointF origin(42, height() - 42);
  const double length = 28;
  const QColor colours[3] = {QColor(200, 30, 30), QColor(30, 150, 50), QColor(30, 70, 200)};
  const char* names[3] = {"x", "y", "z"};
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  // The axis pointing most away from the viewer first, so the nearer ones are drawn over it.
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return r(2, a) < r(2, b); });
  for (int i : order) {
    const QPointF tip = origin + length * QPointF(r(0, i), -r(1, i));
    p.setPen(QPen(colours[i], 2.5));
    p.drawLine(origin, tip);
    p.drawText(QRectF(origin + 1.35 * (tip - origin) - QPointF(8, 8), QSizeF(16, 16)), Qt::AlignCenter,
               QString::fromLatin1(names[i]));
  }
  p.restore();
}

void ArmView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (frame_.isNull()) {
    p.fillRect(rect(), QColor(237, 240, 245));
    p.drawText(rect(), Qt::AlignCenter, gl_ok_ ? QString() : tr("3D view: no OpenGL on this display"));
    return;
  }
  p.drawImage(QPoint(0, 0), frame_);
  drawAxesMarker(p);
  // The strokes' numbers, in order, beside where each starts on the shoe.
  if (!labels_.empty()) {
    QFont f = font();
    f.setBold(true);
    f.setPointSizeF(std::max(7.0, f.pointSizeF() * 0.85));
    p.setFont(f);
    p.setRenderHint(QPainter::Antialiasing);
    const QFontMetrics fm(f);
    for (const auto& [at, text] : labels_) {
      const double r = 0.5 * std::max(fm.horizontalAdvance(text) + 6, fm.height());
      const QRectF disc(at.x() - r, at.y() - r, 2 * r, 2 * r);
      p.setPen(QPen(QColor(10, 40, 140), 1));
      p.setBrush(QColor(255, 255, 255, 220));
      p.drawEllipse(disc);
      p.drawText(disc, Qt::AlignCenter, text);
    }
  }
}

void ArmView::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  render();
}

void ArmView::refresh() {
  if (!follows_loop_) return;
  const SampleHistory& h = facade_->history();
  if (h.size() == 0) return;
  const Sample& s = h.latest();
  // 10 Hz is smooth enough for a schematic, and with software OpenGL every frame costs.
  if (s.t_s == last_t_ || (s.t_s > last_t_ && s.t_s - last_t_ < 0.1)) return;
  last_t_ = s.t_s;
  showSample(s);
}

void ArmView::showSample(const Sample& s) {
  shown_q_ = s.q_rad;
  shown_qc_ = s.qc_rad;
  const RobotDescription& robot = RobotDescription::builtin();
  const KinematicState m = forward_kinematics(robot, s.q_rad);
  const KinematicState c = forward_kinematics(robot, s.qc_rad);
  measured_ = arm_points(m);
  commanded_ = arm_points(c);
  flange_ = m.flange;
  flange_commanded_ = c.flange;
  force_ = s.wrench_ctrl.head<3>();
  reference_ = s.reference_p_m;
  followTool();
  render();
}

void ArmView::followTool() {
  // Until the operator pans or zooms (or a cleaning turns the view to the shoe), the view keeps
  // the whole arm and its tool in sight: centred between the base and the tool, far enough back
  // for both (P2 reaches out of the default framing). Eased, so a move does not jerk the view.
  if (operator_framed_ || focused_on_shoe_) return;
  const Eigen::Vector3d base(0, 0, 0.34);
  const Eigen::Vector3d tool = flange_ * cell_.brush_centre_m;
  const Eigen::Vector3d centre = 0.5 * (base + tool) + Eigen::Vector3d(0, 0, 0.05);
  const double reach = std::max((tool - centre).norm(), (base - centre).norm()) + 0.25;
  const double distance = std::clamp(reach / std::tan(0.5 * 34 * M_PI / 180), 1.7, 4.0);
  const double ease = first_frame_ ? 1.0 : 0.3;
  first_frame_ = false;
  target_ += ease * (centre - target_);
  distance_m_ += ease * (distance - distance_m_);
}

void ArmView::setTargetPose(const std::optional<JointVector>& q) {
  target_points_.clear();
  if (q) {
    const KinematicState k = forward_kinematics(RobotDescription::builtin(), *q);
    target_points_ = arm_points(k);
    target_flange_ = k.flange;
  }
  render();
}

void ArmView::initialize_gl() {
  glClearColor(0.93f, 0.94f, 0.96f, 1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  const GLfloat ambient[] = {0.45f, 0.45f, 0.45f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);  // the normals are right; winding is not kept
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void ArmView::paint_gl(int w, int h) {
  glViewport(0, 0, w, std::max(h, 1));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(w) / std::max(1, h);
  const double near = 0.05, far = 50, f = near * std::tan(0.5 * 40 * M_PI / 180);
  glFrustum(-f * aspect, f * aspect, -f, f, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat light[] = {0.3f, 0.5f, 1.0f, 0};  // from the viewer, up and to the right
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslated(0, 0, -distance_m_);
  glRotated(pitch_deg_, 1, 0, 0);
  glRotated(-90, 1, 0, 0);  // z up
  glRotated(yaw_deg_, 0, 0, 1);
  glTranslated(-target_.x(), -target_.y(), -target_.z());
  drawScene();
  drawCleaning();
  if (!measured_.empty()) {
    drawArm(measured_, 1.0f);
    drawTool(flange_, 1.0f);
    // The external force at the flange, 1 cm per newton (capped), orange.
    const double len = std::min(0.4, 0.01 * force_.norm());
    if (len > 0.005) {
      const Eigen::Vector3d a = flange_.translation(), dir = force_.normalized();
      const Eigen::Vector3d tip = a + len * dir, neck = a + std::max(0.0, len - 0.04) * dir;
      color(1.0f, 0.5f, 0.0f, 1);
      cylinder(a, neck, 0.007, 0.007);
      cylinder(neck, tip, 0.02, 0.0);
    }
    // The ghost: the commanded arm and the reference point, translucent, drawn last.
    // Alpha stays 1 in the framebuffer: the image is read as premultiplied, and a blended alpha
    // below the colour would read as garbage colours.
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    drawArm(commanded_, 0.25f);
    if (incomingShoeShown()) drawShoe(*incoming_, 0.35f);
    if (!target_points_.empty()) {
      drawArm(target_points_, 0.45f, true);
      drawTool(target_flange_, 0.45f, true);
    }
    color(0.1f, 0.4f, 1.0f, 0.6f);
    box(reference_, Eigen::Vector3d(0.012, 0.012, 0.012));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
}

void ArmView::drawScene() {
  // The floor grid, 10 cm squares, unlit.
  glDisable(GL_LIGHTING);
  glLineWidth(1);
  glBegin(GL_LINES);
  glColor3f(0.75f, 0.77f, 0.8f);
  for (int i = -10; i <= 10; ++i) {
    glVertex3d(i * 0.1, -1, 0);
    glVertex3d(i * 0.1, 1, 0);
    glVertex3d(-1, i * 0.1, 0);
    glVertex3d(1, i * 0.1, 0);
  }
  glEnd();
  glEnable(GL_LIGHTING);
  // The robot's pedestal.
  color(0.35f, 0.35f, 0.38f, 1);
  cylinder(Eigen::Vector3d(0, 0, -0.001), Eigen::Vector3d(0, 0, 0.02), 0.12, 0.12, 24);
  if (cell_.shoe_present) drawShoe(cell_);
}

// The stand from the floor to the sole, then the shoe's parts in its own frame, where the shoe
// really stands (the cell's shift included): what the physics collides with.
void ArmView::drawShoe(const CellSettings& cell, float alpha) {
  const bool ghost = alpha < 1;
  const Pose pose = cell.actual_shoe_pose();
  const Eigen::Vector3d p = pose.translation();
  color(0.55f, 0.55f, 0.58f, alpha);
  glPushMatrix();
  glTranslated(p.x(), p.y(), 0);
  glRotated(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180 / M_PI, 0, 0, 1);  // turned with the shoe
  box(Eigen::Vector3d(0, 0, 0.5 * p.z()), Eigen::Vector3d(0.04, 0.04, 0.5 * p.z()));
  glPopMatrix();
  glPushMatrix();
  multiply(pose);
  for (const ShoePrimitive& part : cell.shoe_parts) {
    if (ghost)
      color(0.2f, 0.45f, 1.0f, alpha);  // as the target ghost: blue
    else if (part.region == ShoeRegion::Sole)
      color(0.25f, 0.16f, 0.1f, 1);
    else
      color(0.45f, 0.28f, 0.15f, 1);
    if (part.type == ShoePrimitive::Type::Box) {
      box(part.centre_m, part.half_size_m);
    } else {
      ellipsoid(part.centre_m, part.half_size_m);
    }
  }
  if (cell.shoe_parts.empty() && mesh_ && !ghost) {
    color(0.45f, 0.28f, 0.15f, 1);
    glBegin(GL_TRIANGLES);
    for (std::size_t t = 0; t < mesh_->triangles.size(); ++t) {
      const Eigen::Vector3d n = mesh_->normal(static_cast<int>(t));
      glNormal3d(n.x(), n.y(), n.z());
      for (const int v : mesh_->triangles[t]) {
        const Eigen::Vector3d& x = mesh_->vertices[static_cast<std::size_t>(v)];
        glVertex3d(x.x(), x.y(), x.z());
      }
    }
    glEnd();
  }
  glPopMatrix();
}

// The plan: each stroke's planned contacts as a line over the shoe (the one running now in yellow),
// a dot where the brush starts it (its approach); the numbers are drawn on the image (labels_).
// The coverage: each cell of the grid a point just outside the surface, green once brushed.
void ArmView::drawCleaning() {
  labels_.clear();
  GLdouble model[16], projection[16];
  GLint viewport[4];
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  glGetIntegerv(GL_VIEWPORT, viewport);
  const Eigen::Matrix4d mvp = Eigen::Map<const Eigen::Matrix4d>(projection) * Eigen::Map<const Eigen::Matrix4d>(model);
  const qreal dpr = devicePixelRatioF();
  auto to_widget = [&](const Eigen::Vector3d& x, QPointF* out) {
    const Eigen::Vector4d c = mvp * Eigen::Vector4d(x.x(), x.y(), x.z(), 1);
    if (c.w() <= 1e-9) return false;
    const double px = viewport[0] + (c.x() / c.w() + 1) * 0.5 * viewport[2];
    const double py = viewport[1] + (c.y() / c.w() + 1) * 0.5 * viewport[3];
    *out = QPointF(px / dpr, (viewport[3] - py) / dpr);
    return true;
  };
  glDisable(GL_LIGHTING);
  if (coverage_shown_) {
    const auto& cells = facade_->coverage_cells();
    const auto& brushed = facade_->coverage_brushed();
    const Pose shoe = facade_->coverage_shoe_pose();
    cells_drawn_ = static_cast<int>(cells.size());
    brushed_drawn_ = 0;
    glPointSize(3);
    glBegin(GL_POINTS);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool b = i < brushed.size() && brushed[i];
      brushed_drawn_ += b ? 1 : 0;
      if (b)
        glColor3f(0.1f, 0.75f, 0.2f);
      else
        glColor3f(0.85f, 0.15f, 0.12f);
      const Eigen::Vector3d x = shoe * (cells[i].centroid + 0.002 * cells[i].normal);
      glVertex3d(x.x(), x.y(), x.z());
    }
    glEnd();
  }
  if (plan_) {
    const int running = facade_->cleaning_busy() ? facade_->cleaning_progress().stroke : -1;
    for (std::size_t k = 0; k < plan_->strokes.size(); ++k) {
      const Stroke& st = plan_->strokes[k];
      const bool now = static_cast<int>(k) == running;
      // Twice: faint through whatever hides it (the far side, another shoe), then solid where seen.
      for (const bool hidden : {true, false}) {
        if (hidden) {
          glDisable(GL_DEPTH_TEST);
          glEnable(GL_BLEND);
          glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        }
        glLineWidth(now ? 4 : 2.5f);
        const float a = hidden ? 0.3f : 1.0f;
        if (now)
          glColor4f(1.0f, 0.8f, 0.0f, a);
        else
          glColor4f(0.1f, 0.35f, 0.95f, a);
        glBegin(GL_LINE_STRIP);
        for (std::size_t i = 0; i < st.contacts.size(); ++i) {
          const Eigen::Vector3d x = st.contacts[i] + 0.003 * st.normals[i];  // just off the surface
          glVertex3d(x.x(), x.y(), x.z());
        }
        glEnd();
        if (hidden) {
          glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
          glDisable(GL_BLEND);
          glEnable(GL_DEPTH_TEST);
        }
      }
      if (k < approach_points_.size()) {
        glPointSize(7);
        glBegin(GL_POINTS);
        glColor3f(0.0f, 0.6f, 0.85f);
        glVertex3d(approach_points_[k].x(), approach_points_[k].y(), approach_points_[k].z());
        glEnd();
        // A thin line from the approach point to where the stroke meets the shoe.
        if (!st.contacts.empty()) {
          glLineWidth(1);
          glBegin(GL_LINES);
          glVertex3d(approach_points_[k].x(), approach_points_[k].y(), approach_points_[k].z());
          glVertex3d(st.contacts.front().x(), st.contacts.front().y(), st.contacts.front().z());
          glEnd();
        }
      }
      QPointF at;
      // The number a third of the way along: the strokes that start side by side part there.
      const std::size_t mark = st.contacts.size() / 3;
      if (!st.contacts.empty() && to_widget(st.contacts[mark] + 0.01 * st.normals[mark], &at))
        labels_.emplace_back(at, QString::number(k + 1));
    }
    glLineWidth(1);
    glPointSize(1);
  }
  glEnable(GL_LIGHTING);
}

void ArmView::setIncomingShoe(const std::optional<CellSettings>& cell) {
  incoming_ = cell;
  render();
}

bool ArmView::incomingShoeShown() const {
  if (!incoming_ || !incoming_->shoe_present) return false;
  const CellSettings& a = *incoming_;
  const CellSettings& b = cell_;
  if (!b.shoe_present || !a.actual_shoe_pose().isApprox(b.actual_shoe_pose(), 1e-9) ||
      a.shoe_parts.size() != b.shoe_parts.size())
    return true;
  for (std::size_t i = 0; i < a.shoe_parts.size(); ++i)
    if (a.shoe_parts[i].type != b.shoe_parts[i].type || !a.shoe_parts[i].centre_m.isApprox(b.shoe_parts[i].centre_m) ||
        !a.shoe_parts[i].half_size_m.isApprox(b.shoe_parts[i].half_size_m))
      return true;
  return false;
}

void ArmView::setCell(const CellSettings& cell, std::shared_ptr<const TriangleMesh> mesh) {
  cell_ = cell;
  mesh_ = std::move(mesh);
  render();
}

void ArmView::setCleaningPlan(std::shared_ptr<const CleaningPlan> plan) {
  // A plan newly shown: the view turns to the shoe, near enough to read the strokes (once; the
  // operator's own orbit and zoom stay afterwards).
  if (plan && plan != plan_ && !focused_on_shoe_) {
    target_ = plan->shoe_pose.translation() + Eigen::Vector3d(0, 0, 0.06);
    distance_m_ = std::min(distance_m_, 1.05);
    pitch_deg_ = std::max(pitch_deg_, 35.0);
    focused_on_shoe_ = true;
  }
  plan_ = std::move(plan);
  approach_points_.clear();
  labels_.clear();
  if (plan_)
    for (const Stroke& st : plan_->strokes) {
      if (!st.approach || st.approach->size() == 0) continue;
      const KinematicState k = forward_kinematics(RobotDescription::builtin(), st.approach->front());
      approach_points_.push_back(k.flange * cell_.brush_centre_m);
    }
  render();
}

void ArmView::setCoverageShown(bool on) {
  coverage_shown_ = on;
  if (!on) cells_drawn_ = brushed_drawn_ = 0;
  render();
}

void ArmView::drawArm(const std::vector<Eigen::Vector3d>& points, float alpha, bool target) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (target)
      color(0.2f, 0.45f, 1.0f, alpha);  // the target: blue, unlike the arm and its commanded ghost
    else if (i % 2 == 0)
      color(0.95f, 0.55f, 0.1f, alpha);  // KUKA orange
    else
      color(0.85f, 0.85f, 0.85f, alpha);
    cylinder(points[i], points[i + 1], 0.06, 0.055);
  }
  color(0.3f, 0.3f, 0.3f, alpha);
  for (const auto& p : points) box(p, Eigen::Vector3d(0.035, 0.035, 0.035));
}

void ArmView::drawTool(const Pose& flange, float alpha, bool target) {
  // The extended flange to the brush motor, then the brush: a cylinder along the motor's axis.
  const Eigen::Vector3d centre = flange * cell_.brush_centre_m;
  const Eigen::Vector3d axis = flange.linear() * cell_.motor_axis();
  if (target)
    color(0.1f, 0.3f, 0.9f, alpha);
  else
    color(0.2f, 0.2f, 0.22f, alpha);
  cylinder(flange.translation(), centre, 0.03, 0.03);
  if (cell_.tool != ToolMount::Brush) return;
  if (target)
    color(0.15f, 0.35f, 0.95f, alpha);
  else
    color(0.1f, 0.45f, 0.2f, alpha);
  const double h = 0.5 * cell_.brush_length_m;
  cylinder(centre - h * axis, centre + h * axis, cell_.brush_radius_m, cell_.brush_radius_m, 20);
}

void ArmView::mousePressEvent(QMouseEvent* e) {
  last_mouse_ = e->pos();
}

void ArmView::mouseMoveEvent(QMouseEvent* e) {
  const QPoint d = e->pos() - last_mouse_;
  last_mouse_ = e->pos();
  if (e->buttons() & Qt::LeftButton) {
    yaw_deg_ += 0.4 * d.x();
    pitch_deg_ = std::clamp(pitch_deg_ + 0.4 * d.y(), -89.0, 89.0);
  } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // Pan in the view plane: screen right and up expressed in the world.
    const double yaw = yaw_deg_ * M_PI / 180, pitch = pitch_deg_ * M_PI / 180;
    const Eigen::Vector3d right(std::cos(yaw), -std::sin(yaw), 0);
    const Eigen::Vector3d up(std::sin(yaw) * std::sin(pitch), std::cos(yaw) * std::sin(pitch), std::cos(pitch));
    const double k = distance_m_ * 0.0015;
    target_ += k * (-d.x() * right + d.y() * up);
    operator_framed_ = true;
  }
  render();
}

void ArmView::wheelEvent(QWheelEvent* e) {
  distance_m_ = std::clamp(distance_m_ * std::pow(0.9, e->angleDelta().y() / 120.0), 0.3, 10.0);
  operator_framed_ = true;
  render();
}

}  // namespace capek::console
