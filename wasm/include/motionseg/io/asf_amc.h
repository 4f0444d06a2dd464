// The Acclaim ASF (skeleton) and AMC (motion) readers.
#pragma once
#include <memory>
#include <string>
#include <string_view>

#include "motionseg/model/motion.h"

namespace motionseg {

// ASF skeleton, kept opaque so several AMC files can share one parse.
struct AsfSkeleton;
struct AsfHandle {
  std::shared_ptr<const AsfSkeleton> skeleton;
};
// Acclaim conventions: a bone's local rotation is C * M * C^-1 (C from `axis`, its order naming
// the axis applied first; M from the AMC values in `dof` order, first listed applied first);
// Joint::tip = unit direction * length, Joint::offset = the parent bone's tip (0 for the
// root's children); root translation = `position` + TX TY TZ. Joints: "root" then the bones
// depth-first in :hierarchy order. AMC frames must be numbered 1, 2, 3, ...; a bone missing
// from a frame is at rest (all its dof values 0); an unknown bone is an error; the `l` (length)
// dof is read and ignored. fps is 120 (CMU/HDM05) unless a "# Sampling rate: N" comment says
// otherwise. Names that are not valid UTF-8 are read as Latin-1 (also in BVH).
AsfHandle parseAsf(std::string_view text, const std::string& fileName);
Motion parseAmc(const AsfHandle& asf, std::string_view text, const std::string& fileName);

}  // namespace motionseg
