// JointDrag: Ctrl + left drag turns the selected joint about the axis that
// faces the viewer, through the joint: like turning a dial under the cursor.
// The angle is the one the cursor sweeps around the joint's projected centre.
// The result is new Euler angles for setJointTransform, so the joint's
// translation and every other joint stay as they are. Pure math.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skeleton/model/Channels.h"

namespace skel::app {

// Signed angle (radians, counter-clockwise on screen positive) swept from
// `from` to `to` around `centre`, all in pixels with y down.
float sweptAngle(glm::vec2 centre, glm::vec2 from, glm::vec2 to);

// New rotation channel values (degrees, x y z, composed in the joint's own
// `channels` order) for a joint whose parent's world rotation is
// `parentWorld` and whose current values are `angles`, after turning it by
// `radians` about the view axis: the equivalent values nearest `angles`, so
// a drag never flips a joint through 360 degrees. `viewRotation` is the
// rotation part of the camera's model-view matrix (world to view).
glm::vec3 twistJoint(const glm::mat3& parentWorld, const ChannelList& channels,
                     const glm::vec3& angles, const glm::mat3& viewRotation, float radians);

}  // namespace skel::app
