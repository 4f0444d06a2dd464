// The motion model shared by every loader and stage.
//
// Conventions
// - Units: lengths in the file's own units (BVH offsets as written; ASF lengths times
//   nothing — the :units length factor is recorded, not applied). Angles in radians inside.
// - Frames: 0-based indices here; CSV files use 1-based inclusive (see labels.h).
// - Rest frames are world-aligned: a joint whose rotation is identity keeps its rest
//   offset direction in world axes. A joint's local rotation maps its child offsets and
//   its tip from rest into its parent's frame: world_j = world_parent * local_j.
// - Joint origin: the point the joint rotates about (BVH joint position, ASF bone's
//   proximal end). Tip: the bone's distal end, origin + world_j * tip (BVH: the first
//   child's offset or the End Site; ASF: direction * length).
#pragma once
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace motionseg {

struct Joint {
  std::string name;
  int parent = -1;                                   // index into Motion::joints; -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // rest origin relative to the parent's origin
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();     // rest distal end relative to this origin
  bool hasTip = false;                               // false: a joint with no bone of its own (zero length)
};

// Where a motion's frames are in the text it was read from (filled by the BVH and AMC
// loaders), so that a clip can be cut from that text as written (clips.h cutSourceText).
// Offsets are bytes from the start of the text.
struct SourceLayout {
  std::size_t textBytes = 0;  // the text's size; 0: no layout (a motion built in code)
  // BVH: where the "Frames:" line starts (everything before it is the header), and the Frame
  // Time line with its line break. AMC: where frame 1's number line starts.
  std::size_t headerEnd = 0;
  std::size_t timeLineStart = 0, timeLineEnd = 0;
  std::string lineBreak = "\n";  // the break of the "Frames:" line (BVH) or of frame 1's number (AMC)
  // frameCount + 1 offsets: where frame f's first line starts; the last is where the frames end.
  std::vector<std::size_t> frameStart;
  // AMC only: just after frame f's number line (where its bone lines start).
  std::vector<std::size_t> frameBody;

  // The root's values on its line (BVH: the first values of a frame line; AMC: the line naming
  // the root), so that a clip can be placed in place in its own format. Per value in the order
  // written: 0-2 a position along x, y, z; 3-5 a rotation about x, y, z.
  std::vector<int> rootChannels;
  // How they make the root's rotation and translation: BVH R = R1 R2 R3 in the order written,
  // positions replace the offset; AMC R = C (R3 R2 R1) C^-1 (the first written applied first, C
  // the ASF root axis), positions are added to the ASF root position.
  bool firstRotationOutermost = true;
  Eigen::Quaterniond rootAxis = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
  double anglesPerRadian = 57.29577951308232;  // degrees; 1 for radians
};

struct Motion {
  std::string format;         // "bvh" or "asf/amc"
  std::string sourceName;     // file name as given to the loader, used in messages
  std::vector<Joint> joints;  // parents precede children; joints[0] is the root
  double fps = 120.0;
  int frameCount = 0;
  double lengthUnit = 1.0;  // ASF ":units length" (1 for BVH): file length = metres-ish * this

  // Per frame f and joint j at [f * joints.size() + j]:
  std::vector<Eigen::Quaterniond> rotations;  // unit local rotation
  std::vector<Eigen::Vector3d> translations;  // origin relative to the parent's origin, in the
                                              // parent's frame (= offset unless the joint has
                                              // position channels; the root's is its world position)

  SourceLayout source;

  int jointCount() const { return int(joints.size()); }
  const Eigen::Quaterniond& rotation(int frame, int joint) const {
    return rotations[std::size_t(frame) * joints.size() + joint];
  }
  const Eigen::Vector3d& translation(int frame, int joint) const {
    return translations[std::size_t(frame) * joints.size() + joint];
  }
  int findJoint(const std::string& name) const;  // -1 when absent
  // The file that errors about this motion name: sourceName, or "motion" for one built in code.
  std::string messageName() const { return sourceName.empty() ? "motion" : sourceName; }
};

}  // namespace motionseg
