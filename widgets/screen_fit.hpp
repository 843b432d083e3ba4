#pragma once

class QWidget;

namespace capek::console {

// Shrinks a top-level window that is larger than the screen it is on (a size kept from a bigger
// screen, a default made for 1600×1000 on a 1280×800 one) to the screen's available area, and
// moves it inside: every edge, title bar and button stays in view; again once the window is shown
// (its frame is known then). The offscreen platform's nominal screen is no screen: nothing is
// fitted there.
void fit_to_screen(QWidget* window);

}  // namespace capek::console
