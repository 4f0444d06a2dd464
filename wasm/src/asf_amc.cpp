// Acclaim ASF (skeleton) and AMC (motion) reader.
//
// Conventions (the standard Acclaim ones, as the CMU and HDM05 databases use them):
// - A bone's `direction` is a unit vector in world rest axes; its proximal end sits at the
//   distal end of its parent (the root's children start at the root origin).
// - `axis ax ay az ORDER` gives the bone's local frame C; ORDER lists the axis applied first,
//   so "XYZ" means C = Rz(az) * Ry(ay) * Rx(ax).
// - AMC values are in `dof` order; the first listed rotation is applied first, so dof
//   "rx ry rz" gives M = Rz * Ry * Rx. The bone's rotation relative to its parent is
//   L = C * M * C^-1 (rest frames stay world-aligned, as motion.h requires).
// - The root: `order` says which AMC values are TX TY TZ RX RY RZ; `axis` is the order of the
//   `orientation` angles, which form C_root; translation = `position` + (TX, TY, TZ).
// Lengths stay in file units (the `:units length` factor is recorded in Motion::lengthUnit).
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/motion_io.h"
#include "fixed_order_math.h"
#include "text_scan.h"

namespace motionseg {

namespace {

using detail::equalsIgnoreCase;
using detail::LineScanner;
using detail::quoteToken;

constexpr double kPi = 3.14159265358979323846;

// Degrees of freedom: 0..2 rotation about X/Y/Z, 3..5 translation along X/Y/Z, 6 length.
enum Dof { kRx = 0, kRy, kRz, kTx, kTy, kTz, kLength };

int dofKind(std::string_view name) {
  static const char* names[7] = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
  for (int k = 0; k < 7; ++k)
    if (equalsIgnoreCase(name, names[k])) return k;
  return -1;
}

const char* dofName(int kind) {
  static const char* names[7] = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
  return names[kind];
}

std::string dofList(const std::vector<int>& dofs) {
  std::string out;
  for (int d : dofs) {
    if (!out.empty()) out += ' ';
    out += dofName(d);
  }
  return out.empty() ? "none" : out;
}

// "XYZ" / "zyx" / ... -> axis indices in application order; false unless a permutation.
bool parseAxisOrder(std::string_view token, std::array<int, 3>& order) {
  if (token.size() != 3) return false;
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    char c = token[std::size_t(i)];
    if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
    if (c < 'X' || c > 'Z' || seen[c - 'X']) return false;
    seen[c - 'X'] = true;
    order[std::size_t(i)] = c - 'X';
  }
  return true;
}

// Rotation of Euler angles (radians, indexed by axis) applied in the given order.
Eigen::Quaterniond eulerRotation(const Eigen::Vector3d& angles, const std::array<int, 3>& order) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int axis : order) q = detail::fixedProduct(detail::fixedAxisRotation(axis, angles[axis]), q);
  return detail::fixedNormalized(q);
}

}  // namespace

struct AsfBone {
  std::string name;
  int line = 0;  // where the bone's "begin" is, for messages
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0;
  Eigen::Vector3d axisAngles = Eigen::Vector3d::Zero();  // in the file's angle unit until resolved
  std::array<int, 3> axisOrder{{0, 1, 2}};
  std::vector<int> dofs;
  int parent = -2;  // -2 unset, -1 the root, else bone index
  std::vector<int> children;
  bool sawName = false, sawDirection = false, sawLength = false;  // axis may be omitted: 0 0 0 XYZ
};

struct AsfSkeleton {
  std::string fileName;
  double lengthUnit = 1.0;
  bool degrees = true;
  // Per Motion joint (0 = root), in hierarchy order:
  std::vector<Joint> joints;
  std::vector<std::vector<int>> dofs;        // AMC value meaning, in file order
  std::vector<Eigen::Quaterniond> axis;      // C
  std::vector<Eigen::Quaterniond> axisInverse;
  std::unordered_map<std::string, int> jointByName;
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
};

namespace {

std::string expectedOrEnd(std::string_view t) {
  return t.empty() ? std::string("the end of the line") : quoteToken(t);
}

// Parses "(lo hi)" pairs on the current line, as many as are pending; returns the number read.
// Limits may be written as "(-160.0 20.0)", "( -160 20 )" or with "inf".
int readLimitPairs(LineScanner& s, int pending, std::size_t dofCount) {
  std::string_view rest = s.restOfLine();
  int read = 0;
  std::size_t i = 0;
  auto skipSpaces = [&] {
    while (i < rest.size() && detail::isTokenSeparator(rest[i])) ++i;
  };
  auto readBound = [&](const char* which) {
    skipSpaces();
    const std::size_t begin = i;
    while (i < rest.size() && !detail::isTokenSeparator(rest[i]) && rest[i] != ')' && rest[i] != '(')
      ++i;
    std::string_view t = rest.substr(begin, i - begin);
    double value;
    const bool infinite = equalsIgnoreCase(t, "inf") || equalsIgnoreCase(t, "-inf") ||
                          equalsIgnoreCase(t, "+inf");
    if (!infinite && !detail::parseDouble(t, value))
      s.fail(std::string("expected the ") + which + " limit (a number or inf), found " +
             expectedOrEnd(t));
  };
  for (;;) {
    skipSpaces();
    if (i >= rest.size() || rest[i] == '#') break;
    if (read == pending)
      s.fail("more limits pairs than the " + std::to_string(dofCount) + " entries of the bone's dof line");
    if (rest[i] != '(') s.fail("expected '(' opening a limits pair, found " + quoteToken(rest.substr(i)));
    ++i;
    readBound("lower");
    readBound("upper");
    skipSpaces();
    if (i >= rest.size() || rest[i] != ')')
      s.fail("expected ')' closing a limits pair, found " + expectedOrEnd(rest.substr(i)));
    ++i;
    ++read;
  }
  return read;
}

void readVector(LineScanner& s, Eigen::Vector3d& v, const char* what) {
  const std::string w(what);
  v.x() = s.number((w + " x").c_str());
  v.y() = s.number((w + " y").c_str());
  v.z() = s.number((w + " z").c_str());
}

}  // namespace

AsfHandle parseAsf(std::string_view text, const std::string& fileName) {
  if (text.size() > kMaxFileBytes) throw InputError(fileName, 0, "file is larger than the 1 GiB limit");
  LineScanner s(text, fileName, '#');
  auto skeleton = std::make_shared<AsfSkeleton>();
  skeleton->fileName = fileName;

  std::vector<AsfBone> bones;
  std::unordered_map<std::string, int> boneByName;
  std::vector<int> rootOrder = {kTx, kTy, kTz, kRx, kRy, kRz};  // Acclaim's usual, if unstated
  std::array<int, 3> rootAxisOrder{{0, 1, 2}};
  Eigen::Vector3d rootOrientation = Eigen::Vector3d::Zero();
  bool sawRoot = false, sawBonedata = false, sawHierarchy = false, sawAnything = false;

  enum Section { kNone, kUnits, kDocumentation, kRoot, kBonedata, kHierarchy, kSkipped } section = kNone;
  bool inBone = false;       // between begin/end in :bonedata
  int pendingLimits = 0;     // limit pairs still expected for the current bone
  bool hierarchyOpen = false, hierarchyClosed = false;
  std::vector<int> rootChildren;

  while (s.nextLine()) {
    if (s.lineDone()) continue;
    std::string_view key = s.token();
    sawAnything = true;
    if (key[0] == ':') {
      if (inBone) s.fail("section " + quoteToken(key) + " inside a bone: expected 'end' first");
      if (section == kHierarchy && hierarchyOpen && !hierarchyClosed)
        s.fail("section " + quoteToken(key) + " inside :hierarchy: expected 'end' first");
      if (equalsIgnoreCase(key, ":version") || equalsIgnoreCase(key, ":name")) {
        s.restOfLine();
        section = kNone;
      } else if (equalsIgnoreCase(key, ":units")) {
        section = kUnits;
      } else if (equalsIgnoreCase(key, ":documentation")) {
        section = kDocumentation;
      } else if (equalsIgnoreCase(key, ":root")) {
        if (sawRoot) s.fail("second :root section");
        sawRoot = true;
        section = kRoot;
      } else if (equalsIgnoreCase(key, ":bonedata")) {
        if (sawBonedata) s.fail("second :bonedata section");
        sawBonedata = true;
        section = kBonedata;
      } else if (equalsIgnoreCase(key, ":hierarchy")) {
        if (sawHierarchy) s.fail("second :hierarchy section");
        sawHierarchy = true;
        section = kHierarchy;
      } else {
        // Extensions such as ":skin" carry nothing the skeleton needs.
        section = kSkipped;
      }
      if (section != kNone && section != kSkipped && section != kDocumentation)
        s.expectLineEnd(std::string(key).c_str());
      continue;
    }
    switch (section) {
      case kNone:
        s.fail("expected an ASF section keyword such as :units, :root, :bonedata or :hierarchy, found " +
               quoteToken(key));
      case kDocumentation:
      case kSkipped:
        break;
      case kUnits:
        if (equalsIgnoreCase(key, "length")) {
          const double unit = s.number("the length unit");
          if (!(unit > 0)) s.fail("expected a positive length unit");
          skeleton->lengthUnit = unit;
          s.expectLineEnd("the length unit");
        } else if (equalsIgnoreCase(key, "angle")) {
          std::string_view unit = s.token();
          if (equalsIgnoreCase(unit, "deg") || equalsIgnoreCase(unit, "degree") ||
              equalsIgnoreCase(unit, "degrees"))
            skeleton->degrees = true;
          else if (equalsIgnoreCase(unit, "rad") || equalsIgnoreCase(unit, "radian") ||
                   equalsIgnoreCase(unit, "radians"))
            skeleton->degrees = false;
          else
            s.fail("expected 'deg' or 'rad' after angle, found " + expectedOrEnd(unit));
          s.expectLineEnd("the angle unit");
        } else {
          // mass (and vendor extras) do not affect kinematics; the value is not needed.
          s.restOfLine();
        }
        break;
      case kRoot:
        if (equalsIgnoreCase(key, "order")) {
          rootOrder.clear();
          bool seen[7] = {false, false, false, false, false, false, false};
          for (std::string_view t = s.token(); !t.empty(); t = s.token()) {
            const int kind = dofKind(t);
            if (kind < 0 || kind == kLength)
              s.fail("expected TX, TY, TZ, RX, RY or RZ in the root order, found " + quoteToken(t));
            if (seen[kind]) s.fail("root order lists " + std::string(t) + " twice");
            seen[kind] = true;
            rootOrder.push_back(kind);
          }
        } else if (equalsIgnoreCase(key, "axis")) {
          std::string_view t = s.token();
          if (!parseAxisOrder(t, rootAxisOrder))
            s.fail("expected the root axis order (a permutation of XYZ), found " + expectedOrEnd(t));
          s.expectLineEnd("the root axis order");
        } else if (equalsIgnoreCase(key, "position")) {
          readVector(s, skeleton->rootPosition, "the root position");
          s.expectLineEnd("the root position");
        } else if (equalsIgnoreCase(key, "orientation")) {
          readVector(s, rootOrientation, "the root orientation");
          s.expectLineEnd("the root orientation");
        } else {
          s.fail("expected order, axis, position or orientation in :root, found " + quoteToken(key));
        }
        break;
      case kBonedata: {
        if (!inBone) {
          if (!equalsIgnoreCase(key, "begin"))
            s.fail("expected 'begin' opening a bone in :bonedata, found " + quoteToken(key));
          s.expectLineEnd("begin");
          if (int(bones.size()) + 1 >= kMaxJoints)
            s.fail("more than " + std::to_string(kMaxJoints - 1) + " bones (the loader's limit)");
          bones.emplace_back();
          bones.back().line = s.line();
          inBone = true;
          pendingLimits = 0;
          break;
        }
        AsfBone& bone = bones.back();
        if (key[0] == '(') {
          // A continuation line of "limits": re-read it from its start.
          if (pendingLimits == 0)
            s.fail("more limits pairs than the " + std::to_string(bone.dofs.size()) +
                   " entries of the bone's dof line");
          s.rewindLine();
          pendingLimits -= readLimitPairs(s, pendingLimits, bone.dofs.size());
          break;
        }
        if (pendingLimits > 0)
          s.fail("expected " + std::to_string(pendingLimits) + " more limits pair(s) for bone " +
                 bone.name + ", found " + quoteToken(key));
        if (equalsIgnoreCase(key, "end")) {
          s.expectLineEnd("end");
          if (!bone.sawName) throw InputError(fileName, bone.line, "bone has no name");
          if (!bone.sawDirection) throw InputError(fileName, bone.line, "bone " + bone.name + " has no direction");
          if (!bone.sawLength) throw InputError(fileName, bone.line, "bone " + bone.name + " has no length");
          inBone = false;
        } else if (equalsIgnoreCase(key, "id")) {
          s.integer("the bone id", -1'000'000'000LL, 1'000'000'000LL);
          s.expectLineEnd("the bone id");
        } else if (equalsIgnoreCase(key, "name")) {
          std::string_view name = s.token();
          if (name.empty()) s.fail("expected a bone name");
          s.expectLineEnd("the bone name");
          if (equalsIgnoreCase(name, "root")) s.fail("a bone may not be called 'root' (the name of the :root)");
          if (boneByName.count(std::string(name)))
            s.fail("second bone named " + std::string(name));
          bone.name = std::string(name);
          bone.sawName = true;
          boneByName[bone.name] = int(bones.size()) - 1;
        } else if (equalsIgnoreCase(key, "direction")) {
          readVector(s, bone.direction, "the direction");
          s.expectLineEnd("the direction");
          bone.sawDirection = true;
        } else if (equalsIgnoreCase(key, "length")) {
          bone.length = s.number("the bone length");
          if (bone.length < 0) s.fail("expected a bone length of at least 0");
          s.expectLineEnd("the bone length");
          bone.sawLength = true;
        } else if (equalsIgnoreCase(key, "axis")) {
          readVector(s, bone.axisAngles, "the axis angle");
          std::string_view order = s.token();
          if (!parseAxisOrder(order, bone.axisOrder))
            s.fail("expected the axis order (a permutation of XYZ) after the three axis angles, found " +
                   expectedOrEnd(order));
          s.expectLineEnd("the axis order");
        } else if (equalsIgnoreCase(key, "dof")) {
          if (!bone.dofs.empty()) s.fail("second dof line for bone " + bone.name);
          bool seen[7] = {false, false, false, false, false, false, false};
          for (std::string_view t = s.token(); !t.empty(); t = s.token()) {
            const int kind = dofKind(t);
            if (kind < 0) s.fail("expected rx, ry, rz, tx, ty, tz or l in dof, found " + quoteToken(t));
            if (seen[kind]) s.fail("dof " + std::string(t) + " listed twice");
            seen[kind] = true;
            bone.dofs.push_back(kind);
          }
          if (bone.dofs.empty()) s.fail("expected at least one degree of freedom after dof");
        } else if (equalsIgnoreCase(key, "limits")) {
          if (bone.dofs.empty()) s.fail("limits before dof: the number of limits is unknown");
          pendingLimits = int(bone.dofs.size());
          pendingLimits -= readLimitPairs(s, pendingLimits, bone.dofs.size());
        } else if (equalsIgnoreCase(key, "bodymass") || equalsIgnoreCase(key, "cofmass")) {
          s.number(std::string(key).c_str());  // mass properties: not used by kinematics
          s.expectLineEnd(std::string(key).c_str());
        } else {
          s.fail("expected a bone field (id, name, direction, length, axis, dof, limits or end), found " +
                 quoteToken(key));
        }
        break;
      }
      case kHierarchy: {
        if (hierarchyClosed) s.fail("expected a section keyword after the :hierarchy 'end', found " + quoteToken(key));
        if (!hierarchyOpen) {
          if (!equalsIgnoreCase(key, "begin")) s.fail("expected 'begin' after :hierarchy, found " + quoteToken(key));
          s.expectLineEnd("begin");
          hierarchyOpen = true;
          break;
        }
        if (equalsIgnoreCase(key, "end")) {
          s.expectLineEnd("end");
          hierarchyClosed = true;
          break;
        }
        int parent;
        if (key == "root") {
          parent = -1;
        } else {
          auto it = boneByName.find(std::string(key));
          if (it == boneByName.end())
            s.fail("unknown bone " + quoteToken(key) + " in :hierarchy (not in :bonedata)");
          parent = it->second;
        }
        for (std::string_view t = s.token(); !t.empty(); t = s.token()) {
          auto it = boneByName.find(std::string(t));
          if (it == boneByName.end()) {
            if (t == "root") s.fail("root cannot be a child in :hierarchy");
            s.fail("unknown bone " + quoteToken(t) + " in :hierarchy (not in :bonedata)");
          }
          AsfBone& child = bones[std::size_t(it->second)];
          if (child.parent != -2) s.fail("bone " + child.name + " is given a second parent");
          if (it->second == parent) s.fail("bone " + child.name + " is its own parent");
          child.parent = parent;
          if (parent < 0) {
            rootChildren.push_back(it->second);
          } else {
            bones[std::size_t(parent)].children.push_back(it->second);
          }
        }
        break;
      }
    }
  }
  if (!sawAnything) throw InputError(fileName, 1, "empty file: expected an ASF skeleton");
  if (inBone) throw InputError(fileName, s.line(), "file ends inside bone " + bones.back().name + ": expected 'end'");
  if (hierarchyOpen && !hierarchyClosed)
    throw InputError(fileName, s.line(), "file ends inside :hierarchy: expected 'end'");
  if (!sawRoot) throw InputError(fileName, s.line(), "no :root section: not an ASF skeleton");

  const double angleScale = skeleton->degrees ? kPi / 180.0 : 1.0;

  // Joints in depth-first hierarchy order so parents precede children; an explicit stack
  // because a garbage hierarchy could be a thousand bones deep.
  std::vector<int> jointOfBone(bones.size(), -1);
  Joint root;
  root.name = "root";
  root.parent = -1;
  root.offset = skeleton->rootPosition;
  skeleton->joints.push_back(root);
  skeleton->dofs.push_back(rootOrder);
  const Eigen::Quaterniond rootAxis = eulerRotation(rootOrientation * angleScale, rootAxisOrder);
  skeleton->axis.push_back(rootAxis);
  skeleton->axisInverse.push_back(rootAxis.conjugate());

  std::vector<std::pair<int, int>> stack;  // (bone, parent joint)
  for (auto it = rootChildren.rbegin(); it != rootChildren.rend(); ++it) stack.push_back({*it, 0});
  while (!stack.empty()) {
    auto [boneIndex, parentJoint] = stack.back();
    stack.pop_back();
    const AsfBone& bone = bones[std::size_t(boneIndex)];
    if (bone.direction.x() == 0.0 && bone.direction.y() == 0.0 && bone.direction.z() == 0.0 && bone.length > 0)
      throw InputError(fileName, bone.line, "bone " + bone.name + " has a zero direction");
    // Directions are unit vectors written to ~6 digits; normalising makes every bone exactly
    // its stated length.
    const double directionLength = detail::fixedNorm(bone.direction);
    const Eigen::Vector3d unit =
        directionLength > 0 ? Eigen::Vector3d(bone.direction / directionLength) : Eigen::Vector3d::Zero();
    Joint joint;
    joint.name = detail::utf8Name(bone.name);
    joint.parent = parentJoint;
    joint.tip = unit * bone.length;
    joint.hasTip = bone.length > 0;
    joint.offset = parentJoint == 0 ? Eigen::Vector3d::Zero() : skeleton->joints[std::size_t(parentJoint)].tip;
    jointOfBone[std::size_t(boneIndex)] = int(skeleton->joints.size());
    skeleton->jointByName[bone.name] = int(skeleton->joints.size());  // raw bytes, as AMC lines spell it
    skeleton->joints.push_back(joint);
    skeleton->dofs.push_back(bone.dofs);
    const Eigen::Quaterniond c = eulerRotation(bone.axisAngles * angleScale, bone.axisOrder);
    skeleton->axis.push_back(c);
    skeleton->axisInverse.push_back(c.conjugate());
    const int self = jointOfBone[std::size_t(boneIndex)];
    for (auto it = bone.children.rbegin(); it != bone.children.rend(); ++it) stack.push_back({*it, self});
  }
  for (std::size_t b = 0; b < bones.size(); ++b)
    if (jointOfBone[b] < 0)
      throw InputError(fileName, bones[b].line,
                       "bone " + bones[b].name + " is not connected to the root in :hierarchy");
  skeleton->jointByName["root"] = 0;

  return AsfHandle{skeleton};
}

Motion parseAmc(const AsfHandle& asf, std::string_view text, const std::string& fileName) {
  if (!asf.skeleton) throw InputError(fileName, 0, "an AMC file needs its ASF skeleton (--asf)");
  if (text.size() > kMaxFileBytes) throw InputError(fileName, 0, "file is larger than the 1 GiB limit");
  const AsfSkeleton& sk = *asf.skeleton;
  const std::size_t jointCount = sk.joints.size();

  Motion motion;
  motion.format = "asf/amc";
  motion.sourceName = fileName;
  motion.joints = sk.joints;
  motion.lengthUnit = sk.lengthUnit;
  motion.fps = 120.0;  // AMC stores no rate; CMU and HDM05 capture at 120 Hz

  LineScanner s(text, fileName, '#');
  bool degrees = sk.degrees;
  long long frame = 0;  // frames started so far

  std::vector<double> values(jointCount * 7, 0.0);  // per joint, per dof slot in file order
  std::vector<char> seen(jointCount, 0);
  std::vector<int> predicted;  // joint order of the previous frame: the next line is usually the same
  std::vector<int> order;
  std::size_t predictedAt = 0;

  auto finishFrame = [&] {
    for (std::size_t j = 0; j < jointCount; ++j) {
      // A bone absent from a frame keeps all its dof values at 0, i.e. its rest pose
      // (L = C * I * C^-1 = I); CMU files list every bone with dofs, so this is rare.
      const std::vector<int>& dofs = sk.dofs[j];
      Eigen::Quaterniond m = Eigen::Quaterniond::Identity();
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      if (seen[j]) {
        const double angleScale = degrees ? kPi / 180.0 : 1.0;
        for (std::size_t d = 0; d < dofs.size(); ++d) {
          const double v = values[j * 7 + d];
          const int kind = dofs[d];
          if (kind <= kRz) {
            m = detail::fixedProduct(detail::fixedAxisRotation(kind, v * angleScale), m);  // first listed applied first
          } else if (kind <= kTz) {
            shift[kind - kTx] = v;
          }
          // kLength (bone stretch) is accepted but ignored: it would break the fixed bone
          // lengths the features rely on, and no CMU or HDM05 file uses it.
        }
      }
      const Eigen::Quaterniond local =
          detail::fixedNormalized(detail::fixedProduct(detail::fixedProduct(sk.axis[j], m), sk.axisInverse[j]));
      motion.rotations.push_back(local);
      if (j == 0) {
        motion.translations.push_back(sk.rootPosition + shift);
      } else {
        // Translation dofs move the bone along its own axes (C frame), applied after its rotation.
        motion.translations.push_back(sk.joints[j].offset + detail::fixedRotate(sk.axis[j], shift));
      }
    }
    std::fill(seen.begin(), seen.end(), 0);
    predicted.swap(order);
    order.clear();
    predictedAt = 0;
  };

  while (s.nextLine()) {
    if (s.lineDone()) {
      // Tido's AMC writer (HDM05) states the rate in a header comment: "# Sampling rate: 120".
      if (frame == 0) {
        std::string_view line = s.lineText();
        const std::string_view label = "Sampling rate:";
        const std::size_t at = line.find(label);
        if (at != std::string_view::npos) {
          std::string_view v = line.substr(at + label.size());
          while (!v.empty() && detail::isTokenSeparator(v.front())) v.remove_prefix(1);
          while (!v.empty() && detail::isTokenSeparator(v.back())) v.remove_suffix(1);
          double rate;
          if (detail::parseDouble(v, rate) && frameRateWithinLimits(rate)) motion.fps = rate;
        }
      }
      continue;
    }
    std::string_view first = s.token();
    if (first[0] == ':') {
      if (frame > 0) s.fail("keyword " + quoteToken(first) + " after the first frame");
      if (equalsIgnoreCase(first, ":DEGREES")) degrees = true;
      else if (equalsIgnoreCase(first, ":RADIANS")) degrees = false;
      // :FULLY-SPECIFIED and other header flags change nothing we read.
      continue;
    }
    long long number;
    if (detail::parseInteger(first, -1'000'000'000'000LL, 1'000'000'000'000LL, number) && s.lineDone()) {
      if (number != frame + 1)
        s.fail("expected frame number " + std::to_string(frame + 1) +
               " (frames must be numbered consecutively from 1), found " + std::string(first));
      if (frame >= kMaxFrames)
        s.fail("more than " + std::to_string(kMaxFrames) + " frames (the loader's limit)");
      if ((frame + 1) * (long long)jointCount * 7 > kMaxMotionValues)
        s.fail("more than " + std::to_string(kMaxMotionValues) + " values (the loader's limit)");
      if ((frame + 1) * (long long)jointCount > kMaxJointFrames)
        s.fail("more than " + std::to_string(kMaxJointFrames) + " joint poses (frames x joints, the loader's limit)");
      if (frame > 0) finishFrame();
      const std::size_t offset = s.lineOffset();
      SourceLayout& layout = motion.source;
      if (frame == 0) {
        layout.headerEnd = offset;  // where frame 1 starts
        layout.lineBreak = std::string(s.lineBreak().empty() ? "\n" : s.lineBreak());
      } else if (frame == 1 && offset > layout.headerEnd) {
        // Frames are alike in size: the first one tells how many the file holds, so the
        // arrays grow once instead of doubling (the bound is the file, never a header).
        const std::size_t estimate = text.size() / (offset - layout.headerEnd) + 2;
        const std::size_t frames = std::min<std::size_t>(estimate, std::size_t(kMaxFrames));
        motion.rotations.reserve(frames * jointCount);
        motion.translations.reserve(frames * jointCount);
        layout.frameStart.reserve(frames + 1);
        layout.frameBody.reserve(frames);
      }
      layout.frameStart.push_back(offset);
      layout.frameBody.push_back(s.nextLineOffset());
      ++frame;
      continue;
    }
    if (frame == 0)
      s.fail("expected a frame number (1) before bone values, found " + quoteToken(first));
    // Bone line: name then one value per dof.
    int joint = -1;
    if (predictedAt < predicted.size() && sk.joints[std::size_t(predicted[predictedAt])].name == first) {
      joint = predicted[predictedAt];
    } else {
      auto it = sk.jointByName.find(std::string(first));
      if (it == sk.jointByName.end())
        s.fail("unknown bone " + quoteToken(first) + " (not in the ASF skeleton " + sk.fileName + ")");
      joint = it->second;
    }
    ++predictedAt;
    if (seen[std::size_t(joint)])
      s.fail("bone " + std::string(first) + " appears twice in frame " + std::to_string(frame));
    seen[std::size_t(joint)] = 1;
    order.push_back(joint);
    const std::vector<int>& dofs = sk.dofs[std::size_t(joint)];
    for (std::size_t d = 0; d < dofs.size(); ++d) {
      std::string_view t = s.token();
      if (t.empty())
        s.fail("bone " + std::string(first) + " has dof " + dofList(dofs) + ": expected " +
               std::to_string(dofs.size()) + " values, found " + std::to_string(d));
      if (!detail::parseChannelValue(t, values[std::size_t(joint) * 7 + d]))
        s.fail(std::string("expected ") + detail::kChannelValueExpected + " for " + std::string(first) + " " + dofName(dofs[d]) +
               ", found " + quoteToken(t));
    }
    if (!s.lineDone()) {
      std::size_t extra = 0;
      while (!s.token().empty()) ++extra;
      s.fail("bone " + std::string(first) + " has dof " + dofList(dofs) + ": expected " +
             std::to_string(dofs.size()) + " values, found " + std::to_string(dofs.size() + extra));
    }
  }
  if (frame == 0)
    throw InputError(fileName, s.line() > 0 ? s.line() : 1, "no frames: expected a frame number (1) and bone values");
  finishFrame();
  SourceLayout& layout = motion.source;
  for (int dof : sk.dofs[0]) layout.rootChannels.push_back(dof <= kRz ? 3 + dof : dof - kTx);
  layout.firstRotationOutermost = false;
  layout.rootAxis = sk.axis[0];
  layout.rootPosition = sk.rootPosition;
  layout.anglesPerRadian = degrees ? 180.0 / kPi : 1.0;
  motion.source.frameStart.push_back(text.size());
  motion.source.textBytes = text.size();
  motion.frameCount = int(frame);
  return motion;
}

}  // namespace motionseg
