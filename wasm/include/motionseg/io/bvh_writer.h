// The BVH writer.
#pragma once
#include <string>

#include "motionseg/model/motion.h"

namespace motionseg {

// BVH writer (synth, clips, bench --export): ZYX rotation channels in degrees, plus position
// channels on the root and on any joint that leaves its rest offset; four decimals, the same
// bytes on every platform. Throws InputError when the motion cannot be BVH (names, hierarchy).
std::string writeBvh(const Motion& motion);

}  // namespace motionseg
