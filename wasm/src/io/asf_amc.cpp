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
#include "motionseg/io/asf_amc.h"
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "io/text_scan.h"
#include "model/fixed_order_math.h"
#include "motionseg/error.h"
#include "motionseg/io/motion_io.h"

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
  std::vector<std::vector<int>> dofs;    // AMC value meaning, in file order
  std::vector<Eigen::Quaterniond> axis;  // C
  std::vector<Eigen::Quaterniond> axisInverse;
  std::unordered_map<std::string, int> jointByName;
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
};

namespace {

std::string expectedOrEnd(std::string_view t) { return t.empty() ? std::string("the end of the line") : quoteToken(t); }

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
    while (i < rest.size() && !detail::isTokenSeparator(rest[i]) && rest[i] != ')' && rest[i] != '(') ++i;
    std::string_view t = rest.substr(begin, i - begin);
    double value;
    const bool infinite = equalsIgnoreCase(t, "inf") || equalsIgnoreCase(t, "-inf") || equalsIgnoreCase(t, "+inf");
    if (!infinite && !detail::parseDouble(t, value))
      s.fail(std::string("expected the ") + which + " limit (a number or inf), found " + expectedOrEnd(t));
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

// parseAsf's state while it reads the file line by line: a method per section, then the
// joints in hierarchy order.
class AsfReader {
 public:
  AsfReader(std::string_view text, const std::string& fileName)
      : s_(text, fileName, '#'), fileName_(fileName), skeleton_(std::make_shared<AsfSkeleton>()) {
    skeleton_->fileName = fileName;
  }

  AsfHandle read() {
    while (s_.nextLine()) {
      if (s_.lineDone()) continue;
      std::string_view key = s_.token();
      sawAnything_ = true;
      if (key[0] == ':')
        readSectionKeyword(key);
      else
        readSectionLine(key);
    }
    checkEndOfFile();
    buildJoints();
    return AsfHandle{skeleton_};
  }

 private:
  enum Section { kNone, kUnits, kDocumentation, kRoot, kBonedata, kHierarchy, kSkipped };

  void readSectionKeyword(std::string_view key) {
    if (inBone_) s_.fail("section " + quoteToken(key) + " inside a bone: expected 'end' first");
    if (section_ == kHierarchy && hierarchyOpen_ && !hierarchyClosed_)
      s_.fail("section " + quoteToken(key) + " inside :hierarchy: expected 'end' first");
    auto once = [&](bool& seen, Section section, const char* name) {
      if (seen) s_.fail(std::string("second ") + name + " section");
      seen = true;
      section_ = section;
    };
    if (equalsIgnoreCase(key, ":version") || equalsIgnoreCase(key, ":name")) {
      s_.restOfLine();
      section_ = kNone;
    } else if (equalsIgnoreCase(key, ":units")) {
      section_ = kUnits;
    } else if (equalsIgnoreCase(key, ":documentation")) {
      section_ = kDocumentation;
    } else if (equalsIgnoreCase(key, ":root")) {
      once(sawRoot_, kRoot, ":root");
    } else if (equalsIgnoreCase(key, ":bonedata")) {
      once(sawBonedata_, kBonedata, ":bonedata");
    } else if (equalsIgnoreCase(key, ":hierarchy")) {
      once(sawHierarchy_, kHierarchy, ":hierarchy");
    } else {
      // Extensions such as ":skin" carry nothing the skeleton needs.
      section_ = kSkipped;
    }
    if (section_ != kNone && section_ != kSkipped && section_ != kDocumentation)
      s_.expectLineEnd(std::string(key).c_str());
  }

  void readSectionLine(std::string_view key) {
    switch (section_) {
      case kNone:
        s_.fail("expected an ASF section keyword such as :units, :root, :bonedata or :hierarchy, found " +
                quoteToken(key));
      case kDocumentation:
      case kSkipped:
        return;
      case kUnits:
        return readUnits(key);
      case kRoot:
        return readRoot(key);
      case kBonedata:
        return readBonedata(key);
      case kHierarchy:
        return readHierarchy(key);
    }
  }

  void readUnits(std::string_view key) {
    if (equalsIgnoreCase(key, "length")) {
      const double unit = s_.number("the length unit");
      if (!(unit > 0)) s_.fail("expected a positive length unit");
      skeleton_->lengthUnit = unit;
      s_.expectLineEnd("the length unit");
    } else if (equalsIgnoreCase(key, "angle")) {
      std::string_view unit = s_.token();
      if (equalsIgnoreCase(unit, "deg") || equalsIgnoreCase(unit, "degree") || equalsIgnoreCase(unit, "degrees"))
        skeleton_->degrees = true;
      else if (equalsIgnoreCase(unit, "rad") || equalsIgnoreCase(unit, "radian") || equalsIgnoreCase(unit, "radians"))
        skeleton_->degrees = false;
      else
        s_.fail("expected 'deg' or 'rad' after angle, found " + expectedOrEnd(unit));
      s_.expectLineEnd("the angle unit");
    } else {
      // mass (and vendor extras) do not affect kinematics; the value is not needed.
      s_.restOfLine();
    }
  }

  void readRoot(std::string_view key) {
    if (equalsIgnoreCase(key, "order")) {
      rootOrder_.clear();
      bool seen[7] = {false, false, false, false, false, false, false};
      for (std::string_view t = s_.token(); !t.empty(); t = s_.token()) {
        const int kind = dofKind(t);
        if (kind < 0 || kind == kLength)
          s_.fail("expected TX, TY, TZ, RX, RY or RZ in the root order, found " + quoteToken(t));
        if (seen[kind]) s_.fail("root order lists " + std::string(t) + " twice");
        seen[kind] = true;
        rootOrder_.push_back(kind);
      }
    } else if (equalsIgnoreCase(key, "axis")) {
      std::string_view t = s_.token();
      if (!parseAxisOrder(t, rootAxisOrder_))
        s_.fail("expected the root axis order (a permutation of XYZ), found " + expectedOrEnd(t));
      s_.expectLineEnd("the root axis order");
    } else if (equalsIgnoreCase(key, "position")) {
      readVector(s_, skeleton_->rootPosition, "the root position");
      s_.expectLineEnd("the root position");
    } else if (equalsIgnoreCase(key, "orientation")) {
      readVector(s_, rootOrientation_, "the root orientation");
      s_.expectLineEnd("the root orientation");
    } else {
      s_.fail("expected order, axis, position or orientation in :root, found " + quoteToken(key));
    }
  }

  // A line of :bonedata: a bone's "begin", a continuation of its limits, or one of its fields.
  void readBonedata(std::string_view key) {
    if (!inBone_) {
      if (!equalsIgnoreCase(key, "begin"))
        s_.fail("expected 'begin' opening a bone in :bonedata, found " + quoteToken(key));
      s_.expectLineEnd("begin");
      if (int(bones_.size()) + 1 >= kMaxJoints)
        s_.fail("more than " + std::to_string(kMaxJoints - 1) + " bones (the loader's limit)");
      bones_.emplace_back();
      bones_.back().line = s_.line();
      inBone_ = true;
      pendingLimits_ = 0;
      return;
    }
    AsfBone& bone = bones_.back();
    if (key[0] == '(') {
      // A continuation line of "limits": re-read it from its start.
      if (pendingLimits_ == 0)
        s_.fail("more limits pairs than the " + std::to_string(bone.dofs.size()) + " entries of the bone's dof line");
      s_.rewindLine();
      pendingLimits_ -= readLimitPairs(s_, pendingLimits_, bone.dofs.size());
      return;
    }
    if (pendingLimits_ > 0)
      s_.fail("expected " + std::to_string(pendingLimits_) + " more limits pair(s) for bone " + bone.name + ", found " +
              quoteToken(key));
    if (equalsIgnoreCase(key, "end")) {
      s_.expectLineEnd("end");
      if (!bone.sawName) throw InputError(fileName_, bone.line, "bone has no name");
      if (!bone.sawDirection) throw InputError(fileName_, bone.line, "bone " + bone.name + " has no direction");
      if (!bone.sawLength) throw InputError(fileName_, bone.line, "bone " + bone.name + " has no length");
      inBone_ = false;
    } else {
      readBoneField(key, bone);
    }
  }

  void readBoneField(std::string_view key, AsfBone& bone) {
    if (equalsIgnoreCase(key, "id")) {
      s_.integer("the bone id", -1'000'000'000LL, 1'000'000'000LL);
      s_.expectLineEnd("the bone id");
    } else if (equalsIgnoreCase(key, "name")) {
      std::string_view name = s_.token();
      if (name.empty()) s_.fail("expected a bone name");
      s_.expectLineEnd("the bone name");
      if (equalsIgnoreCase(name, "root")) s_.fail("a bone may not be called 'root' (the name of the :root)");
      if (boneByName_.count(std::string(name))) s_.fail("second bone named " + std::string(name));
      bone.name = std::string(name);
      bone.sawName = true;
      boneByName_[bone.name] = int(bones_.size()) - 1;
    } else if (equalsIgnoreCase(key, "direction")) {
      readVector(s_, bone.direction, "the direction");
      s_.expectLineEnd("the direction");
      bone.sawDirection = true;
    } else if (equalsIgnoreCase(key, "length")) {
      bone.length = s_.number("the bone length");
      if (bone.length < 0) s_.fail("expected a bone length of at least 0");
      s_.expectLineEnd("the bone length");
      bone.sawLength = true;
    } else if (equalsIgnoreCase(key, "axis")) {
      readVector(s_, bone.axisAngles, "the axis angle");
      std::string_view order = s_.token();
      if (!parseAxisOrder(order, bone.axisOrder))
        s_.fail("expected the axis order (a permutation of XYZ) after the three axis angles, found " +
                expectedOrEnd(order));
      s_.expectLineEnd("the axis order");
    } else if (equalsIgnoreCase(key, "dof")) {
      if (!bone.dofs.empty()) s_.fail("second dof line for bone " + bone.name);
      bool seen[7] = {false, false, false, false, false, false, false};
      for (std::string_view t = s_.token(); !t.empty(); t = s_.token()) {
        const int kind = dofKind(t);
        if (kind < 0) s_.fail("expected rx, ry, rz, tx, ty, tz or l in dof, found " + quoteToken(t));
        if (seen[kind]) s_.fail("dof " + std::string(t) + " listed twice");
        seen[kind] = true;
        bone.dofs.push_back(kind);
      }
      if (bone.dofs.empty()) s_.fail("expected at least one degree of freedom after dof");
    } else if (equalsIgnoreCase(key, "limits")) {
      if (bone.dofs.empty()) s_.fail("limits before dof: the number of limits is unknown");
      pendingLimits_ = int(bone.dofs.size());
      pendingLimits_ -= readLimitPairs(s_, pendingLimits_, bone.dofs.size());
    } else if (equalsIgnoreCase(key, "bodymass") || equalsIgnoreCase(key, "cofmass")) {
      s_.number(std::string(key).c_str());  // mass properties: not used by kinematics
      s_.expectLineEnd(std::string(key).c_str());
    } else {
      s_.fail("expected a bone field (id, name, direction, length, axis, dof, limits or end), found " +
              quoteToken(key));
    }
  }

  // A line of :hierarchy: "begin", "end", or a parent and its children.
  void readHierarchy(std::string_view key) {
    if (hierarchyClosed_) s_.fail("expected a section keyword after the :hierarchy 'end', found " + quoteToken(key));
    if (!hierarchyOpen_) {
      if (!equalsIgnoreCase(key, "begin")) s_.fail("expected 'begin' after :hierarchy, found " + quoteToken(key));
      s_.expectLineEnd("begin");
      hierarchyOpen_ = true;
      return;
    }
    if (equalsIgnoreCase(key, "end")) {
      s_.expectLineEnd("end");
      hierarchyClosed_ = true;
      return;
    }
    int parent = -1;
    if (key != "root") {
      auto it = boneByName_.find(std::string(key));
      if (it == boneByName_.end()) s_.fail("unknown bone " + quoteToken(key) + " in :hierarchy (not in :bonedata)");
      parent = it->second;
    }
    for (std::string_view t = s_.token(); !t.empty(); t = s_.token()) {
      auto it = boneByName_.find(std::string(t));
      if (it == boneByName_.end()) {
        if (t == "root") s_.fail("root cannot be a child in :hierarchy");
        s_.fail("unknown bone " + quoteToken(t) + " in :hierarchy (not in :bonedata)");
      }
      AsfBone& child = bones_[std::size_t(it->second)];
      if (child.parent != -2) s_.fail("bone " + child.name + " is given a second parent");
      if (it->second == parent) s_.fail("bone " + child.name + " is its own parent");
      child.parent = parent;
      (parent < 0 ? rootChildren_ : bones_[std::size_t(parent)].children).push_back(it->second);
    }
  }

  void checkEndOfFile() const {
    if (!sawAnything_) throw InputError(fileName_, 1, "empty file: expected an ASF skeleton");
    if (inBone_)
      throw InputError(fileName_, s_.line(), "file ends inside bone " + bones_.back().name + ": expected 'end'");
    if (hierarchyOpen_ && !hierarchyClosed_)
      throw InputError(fileName_, s_.line(), "file ends inside :hierarchy: expected 'end'");
    if (!sawRoot_) throw InputError(fileName_, s_.line(), "no :root section: not an ASF skeleton");
  }

  // Joints in depth-first hierarchy order so parents precede children; an explicit stack
  // because a garbage hierarchy could be a thousand bones deep.
  void buildJoints() {
    AsfSkeleton& skeleton = *skeleton_;
    const double angleScale = skeleton.degrees ? kPi / 180.0 : 1.0;
    std::vector<int> jointOfBone(bones_.size(), -1);
    Joint root;
    root.name = "root";
    root.parent = -1;
    root.offset = skeleton.rootPosition;
    skeleton.joints.push_back(root);
    skeleton.dofs.push_back(rootOrder_);
    const Eigen::Quaterniond rootAxis = eulerRotation(rootOrientation_ * angleScale, rootAxisOrder_);
    skeleton.axis.push_back(rootAxis);
    skeleton.axisInverse.push_back(rootAxis.conjugate());

    std::vector<std::pair<int, int>> stack;  // (bone, parent joint)
    for (auto it = rootChildren_.rbegin(); it != rootChildren_.rend(); ++it) stack.push_back({*it, 0});
    while (!stack.empty()) {
      auto [boneIndex, parentJoint] = stack.back();
      stack.pop_back();
      const AsfBone& bone = bones_[std::size_t(boneIndex)];
      if (bone.direction.x() == 0.0 && bone.direction.y() == 0.0 && bone.direction.z() == 0.0 && bone.length > 0)
        throw InputError(fileName_, bone.line, "bone " + bone.name + " has a zero direction");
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
      joint.offset = parentJoint == 0 ? Eigen::Vector3d::Zero() : skeleton.joints[std::size_t(parentJoint)].tip;
      jointOfBone[std::size_t(boneIndex)] = int(skeleton.joints.size());
      skeleton.jointByName[bone.name] = int(skeleton.joints.size());  // raw bytes, as AMC lines spell it
      skeleton.joints.push_back(joint);
      skeleton.dofs.push_back(bone.dofs);
      const Eigen::Quaterniond c = eulerRotation(bone.axisAngles * angleScale, bone.axisOrder);
      skeleton.axis.push_back(c);
      skeleton.axisInverse.push_back(c.conjugate());
      const int self = jointOfBone[std::size_t(boneIndex)];
      for (auto it = bone.children.rbegin(); it != bone.children.rend(); ++it) stack.push_back({*it, self});
    }
    for (std::size_t b = 0; b < bones_.size(); ++b)
      if (jointOfBone[b] < 0)
        throw InputError(fileName_, bones_[b].line,
                         "bone " + bones_[b].name + " is not connected to the root in :hierarchy");
    skeleton.jointByName["root"] = 0;
  }

  LineScanner s_;
  const std::string& fileName_;
  std::shared_ptr<AsfSkeleton> skeleton_;
  std::vector<AsfBone> bones_;
  std::unordered_map<std::string, int> boneByName_;
  std::vector<int> rootOrder_ = {kTx, kTy, kTz, kRx, kRy, kRz};  // Acclaim's usual, if unstated
  std::array<int, 3> rootAxisOrder_{{0, 1, 2}};
  Eigen::Vector3d rootOrientation_ = Eigen::Vector3d::Zero();
  std::vector<int> rootChildren_;
  Section section_ = kNone;
  bool sawRoot_ = false, sawBonedata_ = false, sawHierarchy_ = false, sawAnything_ = false;
  bool inBone_ = false;    // between begin/end in :bonedata
  int pendingLimits_ = 0;  // limit pairs still expected for the current bone
  bool hierarchyOpen_ = false, hierarchyClosed_ = false;
};

}  // namespace

AsfHandle parseAsf(std::string_view text, const std::string& fileName) {
  if (text.size() > kMaxFileBytes) throw InputError(fileName, 0, "file is larger than the 1 GiB limit");
  return AsfReader(detail::withoutByteOrderMark(text), fileName).read();
}

namespace {

// How many lines of the text are a bare whole number (AMC frame numbers): a bound for
// reserving the motion's arrays that the text itself gives, which neither a header nor a first
// frame can misstate. Lines are split at LF; a '#' starts a comment.
std::size_t countFrameLines(std::string_view text) {
  std::size_t count = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::size_t i = at;
    while (i < end && detail::isTokenSeparator(text[i])) ++i;
    const std::size_t digits = i;
    while (i < end && text[i] >= '0' && text[i] <= '9') ++i;
    const bool number = i > digits;
    while (i < end && (detail::isTokenSeparator(text[i]) || text[i] == '\r')) ++i;
    if (number && (i == end || text[i] == '#')) ++count;
    at = end + 1;
  }
  return count;
}

// parseAmc's state: the frame being read, a method per kind of line.
class AmcReader {
 public:
  AmcReader(const AsfSkeleton& skeleton, std::string_view text, const std::string& fileName)
      : sk_(skeleton),
        text_(text),
        s_(text, fileName, '#'),
        fileName_(fileName),
        joints_(skeleton.joints.size()),
        values_(joints_ * 7, 0.0),
        seen_(joints_, 0),
        degrees_(skeleton.degrees) {
    motion_.format = "asf/amc";
    motion_.sourceName = fileName;
    motion_.joints = sk_.joints;
    motion_.lengthUnit = sk_.lengthUnit;
    motion_.fps = 120.0;  // AMC stores no rate; CMU and HDM05 capture at 120 Hz
  }

  Motion read() {
    while (s_.nextLine()) {
      if (s_.lineDone()) {
        if (frame_ == 0) readRateComment();
        continue;
      }
      std::string_view first = s_.token();
      long long number;
      if (first[0] == ':')
        readKeyword(first);
      else if (detail::parseInteger(first, -1'000'000'000'000LL, 1'000'000'000'000LL, number) && s_.lineDone())
        startFrame(number, first);
      else
        readBoneLine(first);
    }
    if (frame_ == 0)
      throw InputError(fileName_, s_.line() > 0 ? s_.line() : 1,
                       "no frames: expected a frame number (1) and bone values");
    finishFrame();
    SourceLayout& layout = motion_.source;
    for (int dof : sk_.dofs[0]) layout.rootChannels.push_back(dof <= kRz ? 3 + dof : dof - kTx);
    layout.firstRotationOutermost = false;
    layout.rootAxis = sk_.axis[0];
    layout.rootPosition = sk_.rootPosition;
    layout.anglesPerRadian = degrees_ ? 180.0 / kPi : 1.0;
    layout.frameStart.push_back(text_.size());
    layout.textBytes = text_.size();
    motion_.frameCount = int(frame_);
    return std::move(motion_);
  }

 private:
  // Tido's AMC writer (HDM05) states the rate in a header comment: "# Sampling rate: 120".
  void readRateComment() {
    std::string_view line = s_.lineText();
    const std::string_view label = "Sampling rate:";
    const std::size_t at = line.find(label);
    if (at == std::string_view::npos) return;
    std::string_view v = line.substr(at + label.size());
    while (!v.empty() && detail::isTokenSeparator(v.front())) v.remove_prefix(1);
    while (!v.empty() && detail::isTokenSeparator(v.back())) v.remove_suffix(1);
    double rate;
    if (detail::parseDouble(v, rate) && frameRateWithinLimits(rate)) motion_.fps = rate;
  }

  void readKeyword(std::string_view keyword) {
    if (frame_ > 0) s_.fail("keyword " + quoteToken(keyword) + " after the first frame");
    if (equalsIgnoreCase(keyword, ":DEGREES"))
      degrees_ = true;
    else if (equalsIgnoreCase(keyword, ":RADIANS"))
      degrees_ = false;
    // :FULLY-SPECIFIED and other header flags change nothing we read.
  }

  void startFrame(long long number, std::string_view written) {
    if (number != frame_ + 1)
      s_.fail("expected frame number " + std::to_string(frame_ + 1) +
              " (frames must be numbered consecutively from 1), found " + std::string(written));
    if (frame_ >= kMaxFrames) s_.fail("more than " + std::to_string(kMaxFrames) + " frames (the loader's limit)");
    if ((frame_ + 1) * (long long)joints_ * 7 > kMaxMotionValues)
      s_.fail("more than " + std::to_string(kMaxMotionValues) + " values (the loader's limit)");
    if ((frame_ + 1) * (long long)joints_ > kMaxJointFrames)
      s_.fail("more than " + std::to_string(kMaxJointFrames) + " joint poses (frames x joints, the loader's limit)");
    SourceLayout& layout = motion_.source;
    if (frame_ > 0) {
      finishFrame();
    } else {
      layout.headerEnd = s_.lineOffset();  // where frame 1 starts
      layout.lineBreak = std::string(s_.lineBreak().empty() ? "\n" : s_.lineBreak());
      // The arrays grow once, to the frames the text holds within the loader's limits.
      const std::size_t frames = std::min({countFrameLines(text_), std::size_t(kMaxFrames),
                                           std::size_t(kMaxJointFrames) / std::max<std::size_t>(1, joints_)});
      motion_.rotations.reserve(frames * joints_);
      motion_.translations.reserve(frames * joints_);
      layout.frameStart.reserve(frames + 1);
      layout.frameBody.reserve(frames);
    }
    layout.frameStart.push_back(s_.lineOffset());
    layout.frameBody.push_back(s_.nextLineOffset());
    ++frame_;
  }

  // A bone's name then one value per dof.
  void readBoneLine(std::string_view first) {
    if (frame_ == 0) s_.fail("expected a frame number (1) before bone values, found " + quoteToken(first));
    int joint = -1;
    if (predictedAt_ < predicted_.size() && sk_.joints[std::size_t(predicted_[predictedAt_])].name == first) {
      joint = predicted_[predictedAt_];
    } else {
      auto it = sk_.jointByName.find(std::string(first));
      if (it == sk_.jointByName.end())
        s_.fail("unknown bone " + quoteToken(first) + " (not in the ASF skeleton " + sk_.fileName + ")");
      joint = it->second;
    }
    ++predictedAt_;
    if (seen_[std::size_t(joint)])
      s_.fail("bone " + std::string(first) + " appears twice in frame " + std::to_string(frame_));
    seen_[std::size_t(joint)] = 1;
    order_.push_back(joint);
    const std::vector<int>& dofs = sk_.dofs[std::size_t(joint)];
    for (std::size_t d = 0; d < dofs.size(); ++d) {
      std::string_view t = s_.token();
      if (t.empty())
        s_.fail("bone " + std::string(first) + " has dof " + dofList(dofs) + ": expected " +
                std::to_string(dofs.size()) + " values, found " + std::to_string(d));
      if (!detail::parseChannelValue(t, values_[std::size_t(joint) * 7 + d]))
        s_.fail(std::string("expected ") + detail::kChannelValueExpected + " for " + std::string(first) + " " +
                dofName(dofs[d]) + ", found " + quoteToken(t));
    }
    if (!s_.lineDone()) {
      std::size_t extra = 0;
      while (!s_.token().empty()) ++extra;
      s_.fail("bone " + std::string(first) + " has dof " + dofList(dofs) + ": expected " + std::to_string(dofs.size()) +
              " values, found " + std::to_string(dofs.size() + extra));
    }
  }

  // The frame's pose from the values read: L = C * M * C^-1 per joint.
  void finishFrame() {
    const double angleScale = degrees_ ? kPi / 180.0 : 1.0;
    for (std::size_t j = 0; j < joints_; ++j) {
      // A bone absent from a frame keeps all its dof values at 0, i.e. its rest pose
      // (L = C * I * C^-1 = I); CMU files list every bone with dofs, so this is rare.
      const std::vector<int>& dofs = sk_.dofs[j];
      Eigen::Quaterniond m = Eigen::Quaterniond::Identity();
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      for (std::size_t d = 0; seen_[j] && d < dofs.size(); ++d) {
        const double v = values_[j * 7 + d];
        const int kind = dofs[d];
        if (kind <= kRz)
          m = detail::fixedProduct(detail::fixedAxisRotation(kind, v * angleScale), m);  // first listed applied first
        else if (kind <= kTz)
          shift[kind - kTx] = v;
        // kLength (bone stretch) is accepted but ignored: it would break the fixed bone
        // lengths the features rely on, and no CMU or HDM05 file uses it.
      }
      motion_.rotations.push_back(
          detail::fixedNormalized(detail::fixedProduct(detail::fixedProduct(sk_.axis[j], m), sk_.axisInverse[j])));
      // Translation dofs move a bone along its own axes (C frame), applied after its rotation.
      motion_.translations.push_back(
          j == 0 ? Eigen::Vector3d(sk_.rootPosition + shift)
                 : Eigen::Vector3d(sk_.joints[j].offset + detail::fixedRotate(sk_.axis[j], shift)));
    }
    std::fill(seen_.begin(), seen_.end(), 0);
    predicted_.swap(order_);
    order_.clear();
    predictedAt_ = 0;
  }

  const AsfSkeleton& sk_;
  std::string_view text_;
  LineScanner s_;
  const std::string& fileName_;
  const std::size_t joints_;
  Motion motion_;
  std::vector<double> values_;  // per joint, per dof slot in file order
  std::vector<char> seen_;
  std::vector<int> predicted_;  // joint order of the previous frame: the next line is usually the same
  std::vector<int> order_;
  std::size_t predictedAt_ = 0;
  bool degrees_;
  long long frame_ = 0;  // frames started so far
};

}  // namespace

Motion parseAmc(const AsfHandle& asf, std::string_view text, const std::string& fileName) {
  if (!asf.skeleton) throw InputError(fileName, 0, "an AMC file needs its ASF skeleton (--asf)");
  if (text.size() > kMaxFileBytes) throw InputError(fileName, 0, "file is larger than the 1 GiB limit");
  return AmcReader(*asf.skeleton, detail::withoutByteOrderMark(text), fileName).read();
}

}  // namespace motionseg
