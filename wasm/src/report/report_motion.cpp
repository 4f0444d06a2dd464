// The motion documents of report.h: what `motionseg info` and `positions` print.
#include <set>
#include <string>

#include "motionseg/error.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/model/kinematics.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"

namespace motionseg {

nlohmann::json infoJson(const Motion& motion) {
  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : motion.joints) joints.push_back({{"name", joint.name}, {"parent", joint.parent}});
  nlohmann::json info = {
      {"format", motion.format}, {"frames", motion.frameCount}, {"fps", motion.fps}, {"joints", std::move(joints)}};
  // info must describe any skeleton, so a failed resolution is reported, not thrown.
  try {
    const KeyJoints keys = resolveKeyJoints(motion);
    nlohmann::json named = nlohmann::json::object();
    for (int k = 0; k < kKeyJointCount; ++k)
      named[kKeyJointNames[std::size_t(k)]] = motion.joints[std::size_t(keys.joint[std::size_t(k)])].name;
    info["keyJoints"] = std::move(named);
  } catch (const InputError& error) {
    info["keyJoints"] = nlohmann::json::object();
    info["keyJointsError"] = error.message();
  }
  return info;
}

nlohmann::json positionsJson(const Motion& motion, int frame) {
  if (frame < 0 || frame >= motion.frameCount)
    throw InputError("arguments", 0,
                     "frame " + std::to_string(frame) + " is out of range: " + motion.sourceName + " has frames 0 to " +
                         std::to_string(motion.frameCount - 1) + " (0-based)");
  Pose pose;
  forwardKinematics(motion, frame, pose);
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const Eigen::Vector3d& p = pose.origins[j];
    joints.push_back({{"name", motion.joints[j].name}, {"position", {p.x(), p.y(), p.z()}}});
  }
  return {{"frame", frame}, {"joints", std::move(joints)}};
}

}  // namespace motionseg

namespace motionseg {

nlohmann::json synthSummaryJson(const SynthSample& sample, uint64_t seed, const std::string& bvhName,
                                const std::string& labelsName) {
  nlohmann::json behaviours = nlohmann::json::array();
  std::set<std::string> seen;
  for (const TruthSegment& segment : sample.truth)
    if (seen.insert(segment.label).second) behaviours.push_back(segment.label);
  return {{"bvh", bvhName},
          {"labels", labelsName},
          {"seed", seed},
          {"frames", sample.motion.frameCount},
          {"fps", sample.motion.fps},
          {"joints", sample.motion.jointCount()},
          {"segments", sample.truth.size()},
          {"behaviours", std::move(behaviours)}};
}

}  // namespace motionseg
