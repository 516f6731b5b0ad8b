// Channel lists written out in tests.
#pragma once

#include <initializer_list>

#include "skeleton/model/Channels.h"

namespace skeltest {

// The channels in this order.
inline skel::ChannelList channelList(std::initializer_list<skel::Channel> list) {
    skel::ChannelList c;
    for (const skel::Channel ch : list) {
        c.list[c.count++] = ch;
    }
    return c;
}

// Rotation channels about these axes (0 x, 1 y, 2 z), in this order.
template <class Axes>
skel::ChannelList rotationChannels(const Axes& axes) {
    skel::ChannelList c;
    for (const int a : axes) {
        c.list[c.count++] =
            static_cast<skel::Channel>(static_cast<int>(skel::Channel::kXrotation) + a);
    }
    return c;
}

}  // namespace skeltest
