// BVH (Biovision hierarchy) reader.
//
// Grammar accepted (keywords case-insensitive, any whitespace and line endings):
//   HIERARCHY
//   ROOT name { body }            exactly one ROOT
//   body := OFFSET x y z | CHANNELS n name*n | JOINT name { body } | End Site { OFFSET x y z }
//   MOTION
//   Frames: N
//   Frame Time: seconds
//   N lines of (total channel count) numbers, in hierarchy order.
//
// Semantics follow three.js's BVHLoader, the de-facto reference for files in the wild:
// rotation channels compose in the order listed (R = R1 * R2 * R3 acting on column vectors),
// angles are degrees, and position channels replace the joint's OFFSET, per listed component.
#include "motionseg/io/bvh.h"
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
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

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Channel kinds: 0..2 = X/Y/Z position, 3..5 = X/Y/Z rotation.
int channelKind(std::string_view name) {
  static const char* names[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int k = 0; k < 6; ++k)
    if (equalsIgnoreCase(name, names[k])) return k;
  return -1;
}

struct JointChannels {
  int first = 0;           // index of the joint's first value within a frame line
  std::vector<int> kinds;  // channelKind per channel, in file order
};

// Token stream over the hierarchy: crosses line breaks, remembers where each token was.
class HierarchyTokens {
 public:
  explicit HierarchyTokens(LineScanner& scanner) : s_(scanner) {}

  // Next token anywhere ahead; empty at the end of the text.
  std::string_view next() {
    for (;;) {
      if (started_) {
        std::string_view t = s_.token();
        if (!t.empty()) return t;
      }
      if (!s_.nextLine()) return {};
      started_ = true;
    }
  }
  // A name: the rest of the current line (names may hold spaces). A trailing "{" written on
  // the same line is split off and reported through braceFollows.
  std::string_view name(bool& braceFollows) {
    std::string_view rest = s_.restOfLine();
    braceFollows = false;
    if (!rest.empty() && rest.back() == '{') {
      braceFollows = true;
      rest.remove_suffix(1);
      while (!rest.empty() && detail::isTokenSeparator(rest.back())) rest.remove_suffix(1);
    }
    return rest;
  }
  void restOfLine() { s_.restOfLine(); }
  double number(const char* what) {
    std::string_view t = next();
    if (t.empty()) s_.fail(std::string("expected ") + what + ", found the end of the file");
    double value;
    if (!detail::parseChannelValue(t, value))
      s_.fail(std::string("expected ") + what + " (" + detail::kChannelValueExpected + "), found " + quoteToken(t));
    return value;
  }
  void expect(std::string_view keyword, const std::string& context) {
    std::string_view t = next();
    if (!equalsIgnoreCase(t, keyword))
      s_.fail("expected '" + std::string(keyword) + "' " + context + ", found " +
              (t.empty() ? std::string("the end of the file") : quoteToken(t)));
  }
  [[noreturn]] void fail(const std::string& message) { s_.fail(message); }
  int line() const { return s_.line(); }

 private:
  LineScanner& s_;
  bool started_ = false;
};

struct OpenNode {
  int joint;     // the joint whose body this is, or the owner of an End Site
  bool endSite;  // true inside "End Site { }"
  int openLine;  // for "unclosed" messages
  bool sawOffset = false;
  bool sawChannels = false;
};

// Snaps 1/frameTime to an integral rate when the file's rounded frame time ("0.0083333",
// ".033333") is the only reason it misses one, so 120 fps files report 120, not 120.0005.
double framesPerSecond(double frameTime) {
  const double fps = 1.0 / frameTime;
  const double nearest = std::round(fps);
  if (nearest >= 1.0 && std::abs(fps - nearest) <= 1e-4 * nearest) return nearest;
  return fps;
}

// "0.0001 to 10 s, i.e. 0.1 to 10000 frames per second" (error.h's frame-rate limits).
std::string rateRange() {
  char seconds[64];
  std::snprintf(seconds, sizeof seconds, "%g to %g s", 1.0 / kMaxFrameRate, 1.0 / kMinFrameRate);
  return std::string(seconds) + ", i.e. " + frameRateLimits();
}

// Reads "Frames: N" / "Frame Time: t": the label may be split across tokens and the value
// may be glued to the colon ("Frames:994").
std::string_view readLabelled(LineScanner& s, std::initializer_list<const char*> words, const char* label) {
  // Find the first non-blank line.
  while (s.lineDone()) {
    if (!s.nextLine()) s.fail(std::string("expected '") + label + "', found the end of the file");
  }
  std::string_view t;
  std::size_t i = 0;
  for (const char* word : words) {
    t = s.token();
    std::string_view w(word);
    const bool last = ++i == words.size();
    if (last && t.size() > w.size() && equalsIgnoreCase(t.substr(0, w.size()), w))
      return t.substr(w.size());  // value glued on: "Frames:994"
    if (!equalsIgnoreCase(t, w))
      s.fail(std::string("expected '") + label + "', found " +
             (t.empty() ? std::string("the end of the line") : quoteToken(t)));
  }
  t = s.token();
  if (t.empty()) s.fail(std::string("expected a value after '") + label + "'");
  return t;
}

// parseBvh's state, in the file's order: the hierarchy node by node, the MOTION header, then
// the frames (as three.js's BVHLoader: readBvh, readNode, readFrameData).
class BvhReader {
 public:
  BvhReader(std::string_view text, const std::string& fileName)
      : text_(text), fileName_(fileName), scanner_(text, fileName), tokens_(scanner_) {
    motion_.format = "bvh";
    motion_.sourceName = fileName;
    motion_.lengthUnit = 1.0;
  }

  Motion read() {
    readHierarchy();
    const long long frames = readMotionHeader();
    readFrames(frames);
    motion_.source.textBytes = text_.size();
    motion_.frameCount = int(frames);
    return std::move(motion_);
  }

 private:
  void readHierarchy() {
    std::string_view first = tokens_.next();
    if (first.empty()) throw InputError(fileName_, 1, "empty file: expected 'HIERARCHY' (a BVH file)");
    if (!equalsIgnoreCase(first, "HIERARCHY"))
      tokens_.fail("expected 'HIERARCHY' at the start of a BVH file, found " + quoteToken(first));
    std::string_view t = tokens_.next();
    if (!equalsIgnoreCase(t, "ROOT"))
      tokens_.fail("expected 'ROOT' after HIERARCHY, found " +
                   (t.empty() ? std::string("the end of the file") : quoteToken(t)));
    openJoint(-1, "ROOT");
    while (!stack_.empty()) readNodeItem();
    t = tokens_.next();
    if (equalsIgnoreCase(t, "ROOT"))
      tokens_.fail("a second ROOT: files with several skeletons are not supported (one ROOT per file)");
    if (!equalsIgnoreCase(t, "MOTION"))
      tokens_.fail("expected 'MOTION' after the hierarchy, found " +
                   (t.empty() ? std::string("the end of the file") : quoteToken(t)));
    scanner_.expectLineEnd("MOTION");
    for (Joint& joint : motion_.joints) joint.hasTip = joint.tip.squaredNorm() > 0.0;
  }

  void openJoint(int parent, const char* keyword) {
    bool braceFollows = false;
    std::string_view name = tokens_.name(braceFollows);
    if (name.empty()) tokens_.fail(std::string("expected a joint name after ") + keyword);
    if (int(motion_.joints.size()) >= kMaxJoints)
      tokens_.fail("more than " + std::to_string(kMaxJoints) + " joints (the loader's limit)");
    Joint joint;
    joint.name = detail::utf8Name(name);
    joint.parent = parent;
    motion_.joints.push_back(std::move(joint));
    channels_.emplace_back();
    channels_.back().first = channelCount_;
    tipFromChild_.push_back(false);
    const int openLine = tokens_.line();
    if (!braceFollows) tokens_.expect("{", "after " + std::string(keyword) + " " + std::string(name));
    stack_.push_back({int(motion_.joints.size()) - 1, false, openLine});
  }

  // One item of the innermost open joint or End Site.
  void readNodeItem() {
    std::string_view t = tokens_.next();
    OpenNode& node = stack_.back();
    const std::string& owner = motion_.joints[node.joint].name;
    const std::string where = node.endSite ? "the End Site of " + owner : "joint " + owner;
    if (t.empty())
      tokens_.fail("file ends inside " + where + " (opened at line " + std::to_string(node.openLine) +
                   "): expected '}'");
    if (equalsIgnoreCase(t, "OFFSET")) {
      readOffset(node, where);
    } else if (equalsIgnoreCase(t, "CHANNELS")) {
      if (node.endSite) tokens_.fail("CHANNELS inside an End Site (of " + owner + ")");
      if (node.sawChannels) tokens_.fail("second CHANNELS line in " + where);
      node.sawChannels = true;
      readChannels(node.joint);
    } else if (equalsIgnoreCase(t, "JOINT")) {
      if (node.endSite) tokens_.fail("JOINT inside an End Site (of " + owner + ")");
      openJoint(node.joint, "JOINT");  // node may dangle after this
    } else if (equalsIgnoreCase(t, "End")) {
      if (node.endSite) tokens_.fail("End Site inside an End Site (of " + owner + ")");
      tokens_.expect("Site", "after 'End'");
      // Some exporters name the End Site ("End Site Head_end"); the name carries nothing.
      bool braceFollows = false;
      tokens_.name(braceFollows);
      const int openLine = tokens_.line();
      const int jointIndex = node.joint;
      if (!braceFollows) tokens_.expect("{", "after End Site");
      stack_.push_back({jointIndex, true, openLine});
    } else if (t == "}") {
      if (!node.sawOffset) tokens_.fail(where + " has no OFFSET");
      stack_.pop_back();
    } else if (equalsIgnoreCase(t, "ROOT")) {
      tokens_.fail("ROOT inside " + where + ": expected '}' first");
    } else {
      tokens_.fail("expected OFFSET, CHANNELS, JOINT, End Site or '}' in " + where + ", found " + quoteToken(t));
    }
  }

  void readOffset(OpenNode& node, const std::string& where) {
    if (node.sawOffset) tokens_.fail("second OFFSET in " + where);
    node.sawOffset = true;
    Eigen::Vector3d offset;
    offset.x() = tokens_.number("the OFFSET x value");
    offset.y() = tokens_.number("the OFFSET y value");
    offset.z() = tokens_.number("the OFFSET z value");
    Joint& joint = motion_.joints[node.joint];
    if (node.endSite) {
      // The End Site marks where the bone ends; a child joint, when there is one, wins.
      if (!tipFromChild_[node.joint]) joint.tip = offset;
    } else {
      joint.offset = offset;
      if (joint.parent >= 0 && !tipFromChild_[joint.parent]) {
        motion_.joints[joint.parent].tip = offset;
        tipFromChild_[joint.parent] = true;
      }
    }
  }

  void readChannels(int joint) {
    const std::string& owner = motion_.joints[joint].name;
    std::string_view countToken = tokens_.next();
    long long count = 0;
    if (!detail::parseInteger(countToken, 0, 6, count))
      tokens_.fail("expected the channel count of " + owner +
                   " (an integer from 0 to 6: X/Y/Z position and rotation), found " +
                   (countToken.empty() ? std::string("the end of the file") : quoteToken(countToken)));
    JointChannels& jc = channels_[joint];
    jc.first = channelCount_;
    bool seen[6] = {false, false, false, false, false, false};
    for (long long c = 0; c < count; ++c) {
      std::string_view name = tokens_.next();
      const int kind = channelKind(name);
      if (kind < 0)
        tokens_.fail(
            "expected a channel name (Xposition, Yposition, Zposition, Xrotation, "
            "Yrotation or Zrotation) for " +
            owner + ", found " + (name.empty() ? std::string("the end of the file") : quoteToken(name)));
      if (seen[kind]) tokens_.fail("channel " + std::string(name) + " listed twice for " + owner);
      seen[kind] = true;
      jc.kinds.push_back(kind);
    }
    channelCount_ += int(count);
  }

  // "Frames: N" and "Frame Time: t", each on its own line; returns N after checking the limits.
  long long readMotionHeader() {
    if (!scanner_.nextLine()) scanner_.fail("expected 'Frames:' after MOTION, found the end of the file");
    long long frames = 0;
    std::string_view value = readLabelled(scanner_, {"Frames:"}, "Frames:");
    if (!detail::parseInteger(value, 0, kMaxFrames, frames))
      scanner_.fail("expected the frame count after 'Frames:' (an integer from 0 to " + std::to_string(kMaxFrames) +
                    "), found " + quoteToken(value));
    scanner_.expectLineEnd("the frame count");
    SourceLayout& layout = motion_.source;
    layout.headerEnd = scanner_.lineOffset();
    if (!channels_.empty()) layout.rootChannels = channels_[0].kinds;
    layout.lineBreak = std::string(scanner_.lineBreak().empty() ? "\n" : scanner_.lineBreak());
    framesLine_ = scanner_.line();
    if (!scanner_.nextLine()) scanner_.fail("expected 'Frame Time:' after Frames:, found the end of the file");
    value = readLabelled(scanner_, {"Frame", "Time:"}, "Frame Time:");
    double frameTime = 0;
    if (!detail::parseDouble(value, frameTime) || !(frameTime >= 1.0 / kMaxFrameRate) ||
        !(frameTime <= 1.0 / kMinFrameRate))
      scanner_.fail("expected the frame time in seconds after 'Frame Time:' (" + rateRange() + "), found " +
                    quoteToken(value));
    scanner_.expectLineEnd("the frame time");
    motion_.fps = framesPerSecond(frameTime);
    layout.timeLineStart = scanner_.lineOffset();
    layout.timeLineEnd = scanner_.nextLineOffset();
    if (frames * (long long)channelCount_ > kMaxMotionValues)
      throw InputError(fileName_, framesLine_,
                       std::to_string(frames) + " frames of " + std::to_string(channelCount_) +
                           " channels exceed the loader's limit of " + std::to_string(kMaxMotionValues) + " values");
    // Joints without channels cost memory in every frame too (CHANNELS 0 reads no data at all).
    if (frames * (long long)motion_.joints.size() > kMaxJointFrames)
      throw InputError(fileName_, framesLine_,
                       std::to_string(frames) + " frames of " + std::to_string(motion_.joints.size()) +
                           " joints exceed the loader's limit of " + std::to_string(kMaxJointFrames) + " joint poses");
    return frames;
  }

  void readFrames(long long frames) {
    SourceLayout& layout = motion_.source;
    const std::size_t jointCount = motion_.joints.size();
    // Reserve only what the rest of the file can hold (each value needs at least 2 bytes), so
    // a header claiming a huge frame count cannot make us allocate before the data runs out.
    const std::size_t perFrameBytes = 2 * std::size_t(channelCount_ > 0 ? channelCount_ : 1);
    const std::size_t plausible = scanner_.bytesLeft() / perFrameBytes + 1;
    const std::size_t reserveFrames = std::min<std::size_t>(std::size_t(frames), plausible);
    motion_.rotations.reserve(reserveFrames * jointCount);
    motion_.translations.reserve(reserveFrames * jointCount);
    layout.frameStart.reserve(reserveFrames + 1);
    std::size_t framesEnd = layout.timeLineEnd;
    std::vector<double> values(static_cast<std::size_t>(channelCount_));
    int lastDataLine = framesLine_ + 1;
    for (long long frame = 0; frame < frames; ++frame) {
      if (channelCount_ == 0) {
        layout.frameStart.push_back(framesEnd);  // nothing to read: every frame is the rest pose
      } else {
        bool haveLine = false;
        while (!haveLine && scanner_.nextLine()) haveLine = !scanner_.lineDone();
        if (!haveLine)
          throw InputError(fileName_, lastDataLine,
                           "file ends after " + std::to_string(frame) + " of the " + std::to_string(frames) +
                               " frames declared by 'Frames:' (line " + std::to_string(framesLine_) + ")");
        lastDataLine = scanner_.line();
        layout.frameStart.push_back(scanner_.lineOffset());
        framesEnd = scanner_.nextLineOffset();
        readFrameValues(frame, values);
      }
      poseFrame(values);
    }
    while (scanner_.nextLine()) {
      if (!scanner_.lineDone())
        scanner_.fail("data after the " + std::to_string(frames) + " frames declared by 'Frames:' (line " +
                      std::to_string(framesLine_) + ")");
    }
    layout.frameStart.push_back(framesEnd);
  }

  // readFrameValues and poseFrame are never inlined into readFrames, which runs once per file:
  // V8 optimises a function called per frame after a few frames, and a running call never
  // (wasm/bindings/wasm.cmake).
  __attribute__((noinline)) void readFrameValues(long long frame, std::vector<double>& values) {
    for (int c = 0; c < channelCount_; ++c) {
      std::string_view token = scanner_.token();
      if (token.empty())
        scanner_.fail("frame " + std::to_string(frame + 1) + " has " + std::to_string(c) +
                      " values; the hierarchy declares " + std::to_string(channelCount_) + " channels");
      if (!detail::parseChannelValue(token, values[std::size_t(c)]))
        scanner_.fail(std::string("expected ") + detail::kChannelValueExpected + " for channel " +
                      std::to_string(c + 1) + " of frame " + std::to_string(frame + 1) + ", found " +
                      quoteToken(token));
    }
    if (!scanner_.lineDone())
      scanner_.fail("frame " + std::to_string(frame + 1) + " has more than the " + std::to_string(channelCount_) +
                    " values the hierarchy declares");
  }

  // Each joint's rotation (R = R1 R2 R3 in channel order) and translation (positions replace
  // the offset) from one frame's values.
  __attribute__((noinline)) void poseFrame(const std::vector<double>& values) {
    for (std::size_t j = 0; j < motion_.joints.size(); ++j) {
      const JointChannels& jc = channels_[j];
      Eigen::Vector3d translation = motion_.joints[j].offset;
      Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
      for (std::size_t c = 0; c < jc.kinds.size(); ++c) {
        const double v = values[std::size_t(jc.first) + c];
        const int kind = jc.kinds[c];
        if (kind < 3)
          translation[kind] = v;
        else
          rotation = detail::fixedProduct(rotation, detail::fixedAxisRotation(kind - 3, v * kDegToRad));
      }
      motion_.rotations.push_back(detail::fixedNormalized(rotation));
      motion_.translations.push_back(translation);
    }
  }

  std::string_view text_;
  const std::string& fileName_;
  LineScanner scanner_;
  HierarchyTokens tokens_;
  Motion motion_;
  std::vector<JointChannels> channels_;
  std::vector<bool> tipFromChild_;  // per joint: tip already set by its first child
  std::vector<OpenNode> stack_;
  int channelCount_ = 0;
  int framesLine_ = 0;
};

}  // namespace

Motion parseBvh(std::string_view text, const std::string& fileName) {
  text = detail::withoutByteOrderMark(text);
  if (text.size() > kMaxFileBytes) throw InputError(fileName, 0, "file is larger than the 1 GiB limit");
  return BvhReader(text, fileName).read();
}

}  // namespace motionseg
