// ClipOps: whole-clip operations (trim, reverse, resample), and the layout
// of a clip's rows that they and the layers (posing/Layer.h) read rows by.
//
// Each checks its arguments first and returns the reason it refuses, naming
// the value ("" when done); a refused operation changes nothing.
#pragma once

#include <string>
#include <vector>

#include "skeleton/model/Channels.h"
#include "skeleton/model/Clip.h"

class SkeletalModel;

namespace skel {

// Each joint's channels, in the order a clip's rows hold them (a joint's
// values start where the previous joint's end).
using ClipLayout = std::vector<ChannelList>;

// The model's joints' channels, in file order: the layout of model.clip().
ClipLayout clipLayout(const SkeletalModel& model);

// The sum of the layout's channel counts (a row's length).
int channelCount(const ClipLayout& layout);

// Keeps frames first..last (0-based, both included), as they are. Refused:
// first > last ("range 9:3 is reversed ..."), first < 0, last past the clip.
std::string trimClip(Clip& clip, int first, int last);

// The frames in the opposite order, each as it is (reversing twice gives
// the clip back exactly).
void reverseClip(Clip& clip);

// The clip sampled at `fps` frames a second from its first frame, as the
// viewer samples between frames (SkeletalModel::setTime): new frame k is the
// moment k / fps; between old frames a and a+1 at t, positions are
// interpolated linearly and rotations by interpolateRotation, written back
// by nearestRotationDegrees of frame a's values (t < 0.5) or a+1's. A moment
// within 1e-9 frames of an old frame copies that frame exactly, so
// resampling to the clip's own rate gives it back. The new clip runs to the
// last moment not after the old one's end (at least one frame); frameTime is
// 1 / fps. Refused: fps not above 0 or not finite ("rate 0 is not above 0
// frames a second"), a result past kMaxFrames, a clip not of the layout.
std::string resampleClip(const ClipLayout& layout, double fps, Clip& clip);

}  // namespace skel
