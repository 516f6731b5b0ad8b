// The viewer's keys and mouse actions, printed by 'h' and --help.
#pragma once

namespace skel::app {

inline constexpr const char* kControlsHelp =
    "Mouse:\n"
    "  left drag            rotate the model about its root joint\n"
    "  Shift + left drag    move the model in screen space\n"
    "  scroll wheel         scale the model (about its root joint)\n"
    "  left click           select the joint under the cursor (empty space: deselect)\n"
    "  Ctrl + left drag     turn the selected joint about the axis facing you\n"
    "  drop a file          load a .skel or .pose file\n"
    "Keys (in the window):\n"
    "  c      change a joint's angles: the terminal asks for a joint index and\n"
    "         angles X Y Z in degrees (R = Rz*Ry*Rx); Enter applies them\n"
    "  p      print the current pose to stdout in .pose format\n"
    "  s      save a screenshot PNG of the window (the path is printed)\n"
    "  r      reset the view\n"
    "  0      reset the pose (every joint to rest)\n"
    "  Ctrl+Z undo a pose change; Ctrl+Shift+Z or Ctrl+Y redo\n"
    "  Shift+H hide or show the panel\n"
    "  h      print this help\n"
    "  Esc    quit\n";

}  // namespace skel::app
