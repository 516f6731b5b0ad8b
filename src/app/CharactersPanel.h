// CharactersPanel: the panel's Characters section, shown with several
// characters (Cast.h): per character its colour swatch (click to change
// it), its name (click to select it), visible and solo toggles, its
// placement on the ground and time offset, and Remove; and the layout
// buttons. It changes only the characters' scene properties; what asks
// for more (selecting, removing, a layout, the clock's span) comes back as
// a request the window carries out after the panel is built.
#pragma once

#include <functional>

#include "app/Cast.h"

namespace skel::app {

struct CastRequest {
    int select = -1;       // The character to select.
    int remove = -1;       // The character to remove (App::removeCharacter).
    int layout = -1;       // A layout button: skel::SceneLayout's value.
    bool retime = false;   // A time offset changed: Cast::retime.
    bool changed = false;  // A placement, flag or colour changed: Cast::sync.
};

// Builds the section inside the panel's window; `up` is the up axis (1: y,
// 2: z), the other two the ground the placement moves on. `trace` is called
// after the widgets the window tests find, with their names: "character-I"
// (the name of character I), "layout-overlay", "layout-row", "layout-grid".
CastRequest charactersSection(Cast& cast, int up, const std::function<void(const char*)>& trace);

}  // namespace skel::app
