#include "app/KeyFocus.h"

namespace skel::app {

void KeyFocus::press(bool overUi) {
    m_deciding = overUi;
    if (!overUi) {
        m_viewFocused = true;
    }
}

void KeyFocus::passBuilt(bool sawPress, bool onWidget) {
    if (m_deciding && sawPress) {
        m_viewFocused = onWidget;
        m_deciding = false;
    }
}

}  // namespace skel::app
