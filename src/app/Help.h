// The viewer's keys and mouse actions, shown by 'h' and --help.
#pragma once

namespace skel::app {

inline constexpr const char* kControlsHelp =
    "Mouse (in the view):\n"
    "  left drag            rotate the model about its root joint\n"
    "  Shift + left drag    move the model in screen space\n"
    "  scroll wheel         scale the model (about its root joint)\n"
    "  left click           select the joint under the cursor (empty space: deselect)\n"
    "  Ctrl + left drag     turn the selected joint about the axis facing you\n"
    "  Alt + left drag      drag a joint and its limb follows (IK; panel: IK drag\n"
    "                       for a plain drag); scroll while dragging: a longer or\n"
    "                       shorter chain; Shift + scroll: turn the elbow's side\n"
    "  drop a file          open a .skel, .bvh, .gltf or .glb file, apply a .pose\n"
    "                       file, or load IK limits from a .limits file\n"
    "Keys (in the window):\n"
    "  Space  play or pause the motion\n"
    "  Left / Right   one frame back / on (with Shift: ten); Home / End: first / last\n"
    "  f      frame the figure (or its whole path: panel, View)\n"
    "  r      reset the view (a .skel figure: the assignment's camera)\n"
    "  g      show or hide the ground grid\n"
    "  1 3 7  front, side, top view (keypad too); 5 orthographic on or off\n"
    "  c      change a joint's angles: the terminal asks for a joint (index or\n"
    "         name) and angles X Y Z in degrees (R = Rz*Ry*Rx for .skel)\n"
    "  p      print the current pose to stdout in .pose format\n"
    "  s      save a screenshot PNG of the view (the path is printed)\n"
    "  v      record an MP4 of the view playing the clip, first to last frame (v again cancels)\n"
    "  0      reset the pose (every joint to rest; a clip: this frame)\n"
    "  k      key the pose at this frame (a figure without motion gets a clip)\n"
    "  m      mirror the pose left -> right; Shift+M right -> left; Ctrl+M swap sides\n"
    "  Ctrl+Z undo a pose change; Ctrl+Shift+Z or Ctrl+Y redo\n"
    "  Shift+H hide or show the panel\n"
    "  h      show or hide this help\n"
    "  Esc    quit (asks first when there are unsaved changes; so does opening a file)\n"
    "  Enter  while it asks: discard the changes and go on (Esc: cancel, nothing changes)\n";

}  // namespace skel::app
