// The BVH reader.
#pragma once
#include <string>
#include <string_view>

#include "motionseg/model/motion.h"

namespace motionseg {

// BVH. Channels in any order per joint; position channels replace the joint's OFFSET
// (as three.js's BVHLoader does); rotations compose in channel order (R = R1 * R2 * R3).
// Several ROOTs are refused.
// Also: angles in the file are degrees; a joint's tip is its first child's OFFSET, else its
// End Site; fps = 1 / Frame Time, snapped to the nearest integer when within 1e-4 relative
// (".0083333" gives 120); one frame per line, exactly as many values as channels.
Motion parseBvh(std::string_view text, const std::string& fileName);

}  // namespace motionseg
