// Forward kinematics over the parents-first joint order of Motion: one pass, no recursion.
#include "motionseg/model/kinematics.h"

#include "model/fixed_order_math.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace motionseg {

void forwardKinematics(const Motion& motion, int frame, Pose& pose) {
  const std::size_t n = motion.joints.size();
  if (frame < 0 || frame >= motion.frameCount)
    throw std::out_of_range("forwardKinematics: frame " + std::to_string(frame) + " outside 0.." +
                            std::to_string(motion.frameCount - 1));
  pose.origins.resize(n);
  pose.tips.resize(n);
  pose.orientations.resize(n);
  const Eigen::Quaterniond* local = &motion.rotations[std::size_t(frame) * n];
  const Eigen::Vector3d* translation = &motion.translations[std::size_t(frame) * n];
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = motion.joints[j];
    if (joint.parent < 0) {
      pose.orientations[j] = local[j];
      pose.origins[j] = translation[j];
    } else {
      const std::size_t p = std::size_t(joint.parent);
      // A product of unit quaternions drifts from unit length by about one ulp per level,
      // negligible for skeletons tens of joints deep, so no renormalisation here.
      // Written-out products rather than Eigen's operators: same bits natively and in WASM.
      pose.orientations[j] = detail::fixedProduct(pose.orientations[p], local[j]);
      pose.origins[j] = pose.origins[p] + detail::fixedRotate(pose.orientations[p], translation[j]);
    }
    pose.tips[j] = joint.hasTip
                       ? Eigen::Vector3d(pose.origins[j] + detail::fixedRotate(pose.orientations[j], joint.tip))
                       : pose.origins[j];
  }
}

double restHeight(const Motion& motion) {
  const std::size_t n = motion.joints.size();
  if (n == 0) return 0.0;
  std::vector<Eigen::Vector3d> origins(n);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = motion.joints[j];
    // The rest pose: identity rotations, every joint at its OFFSET (the root at its own).
    origins[j] = joint.parent < 0 ? joint.offset : Eigen::Vector3d(origins[std::size_t(joint.parent)] + joint.offset);
    lo = lo.cwiseMin(origins[j]);
    hi = hi.cwiseMax(origins[j]);
    if (joint.hasTip) {
      const Eigen::Vector3d tip = origins[j] + joint.tip;
      lo = lo.cwiseMin(tip);
      hi = hi.cwiseMax(tip);
    }
  }
  return (hi - lo).maxCoeff();
}

}  // namespace motionseg
