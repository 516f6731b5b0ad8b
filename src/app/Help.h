// The viewer's keys and mouse actions, printed by 'h' and --help.
#pragma once

namespace skel::app {

inline constexpr const char* kControlsHelp =
    "Mouse:\n"
    "  left drag            rotate the model about its root joint\n"
    "  Shift + left drag    move the model in screen space\n"
    "  scroll wheel         scale the model (about its root joint)\n"
    "Keys (in the window):\n"
    "  c      change a joint's angles: the terminal asks for a joint index and\n"
    "         angles X Y Z in degrees (R = Rz*Ry*Rx); Enter applies them\n"
    "  p      print the current pose to stdout in .pose format\n"
    "  s      save a screenshot PNG of the window (the path is printed)\n"
    "  r      reset the view\n"
    "  0      reset the pose (every joint to rest)\n"
    "  h      print this help\n"
    "  Esc    quit\n";

}  // namespace skel::app
