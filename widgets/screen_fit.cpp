#include "screen_fit.hpp"

#include <QGuiApplication>
#include <QPointer>
#include <QScreen>
#include <QTimer>
#include <QWidget>
#include <algorithm>

namespace capek::console {

namespace {
void fit_now(QWidget* window) {
  const QScreen* screen = window->screen();
  if (!screen || QGuiApplication::platformName() == QLatin1String("offscreen")) return;
  const QRect room = screen->availableGeometry();
  // The frame (title bar, borders) is outside width() and height() once the window is shown.
  const QRect frame = window->frameGeometry();
  const int chrome_w = std::max(0, frame.width() - window->width());
  const int chrome_h = std::max(0, frame.height() - window->height());
  const int w = std::min(window->width(), room.width() - chrome_w);
  const int h = std::min(window->height(), room.height() - chrome_h);
  if (w != window->width() || h != window->height()) window->resize(w, h);
  if (window->isVisible()) {
    const QRect now = window->frameGeometry();
    const int x = std::clamp(now.left(), room.left(), std::max(room.left(), room.right() - now.width() + 1));
    const int y = std::clamp(now.top(), room.top(), std::max(room.top(), room.bottom() - now.height() + 1));
    if (x != now.left() || y != now.top()) window->move(x, y);
  }
}
}  // namespace

void fit_to_screen(QWidget* window) {
  fit_now(window);
  // Once more when the event loop runs: a window not shown yet has no frame to allow for, and one
  // just shown gets its title bar from the window manager only then.
  QTimer::singleShot(0, window, [w = QPointer<QWidget>(window)] {
    if (w && w->isVisible()) fit_now(w);
  });
}

}  // namespace capek::console
