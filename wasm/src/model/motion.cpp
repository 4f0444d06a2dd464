#include "motionseg/model/motion.h"

namespace motionseg {

// Exact, case-sensitive match: callers that want loose matching (key joints) normalise
// names themselves. A linear scan is enough for skeletons of at most kMaxJoints joints.
int Motion::findJoint(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return int(i);
  return -1;
}

}  // namespace motionseg
