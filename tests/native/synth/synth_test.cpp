// The built-in synthetic sample (synth.h) and the BVH writer (motion_io.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/model/kinematics.h"
#include "motionseg/synth/synth.h"
#include "test_data.h"

#if !defined(_WIN32)
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace motionseg {
namespace {

const SynthSample& defaultSample() {
  static const SynthSample sample = synthesize(SynthOptions{});
  return sample;
}

const char* const kCmuNames[] = {
    "Hips",         "LHipJoint",      "LeftUpLeg",      "LeftLeg",         "LeftFoot",
    "LeftToeBase",  "RHipJoint",      "RightUpLeg",     "RightLeg",        "RightFoot",
    "RightToeBase", "LowerBack",      "Spine",          "Spine1",          "Neck",
    "Neck1",        "Head",           "LeftShoulder",   "LeftArm",         "LeftForeArm",
    "LeftHand",     "LeftFingerBase", "LeftHandIndex1", "LThumb",          "RightShoulder",
    "RightArm",     "RightForeArm",   "RightHand",      "RightFingerBase", "RightHandIndex1",
    "RThumb"};

std::string parentName(const Motion& motion, const std::string& joint) {
  const int j = motion.findJoint(joint);
  if (j < 0 || motion.joints[j].parent < 0) return "";
  return motion.joints[motion.joints[j].parent].name;
}

// Lowest of the toe points (ball and toe tip of both feet): what touches the ground when
// the feet are flat.
double lowestToe(const Motion& motion, const Pose& pose) {
  double lowest = 1e300;
  for (const char* name : {"LeftToeBase", "RightToeBase"}) {
    const int j = motion.findJoint(name);
    lowest = std::min({lowest, pose.origins[j].y(), pose.tips[j].y()});
  }
  return lowest;
}

// Frames of a truth segment away from the blends with its neighbours.
struct Span {
  int first, last;  // inclusive
};
Span settled(const TruthSegment& segment) { return {segment.start + 24, segment.end - 25}; }

// ---------------------------------------------------------------------------------------
// Synthesizer

TEST(Synth, DefaultIsThirtySecondsOnTheCmuSkeleton) {
  const Motion& motion = defaultSample().motion;
  EXPECT_EQ(motion.frameCount, kSynthDefaultFrames);
  EXPECT_DOUBLE_EQ(motion.fps, 120.0);
  ASSERT_EQ(motion.jointCount(), 31);
  for (int j = 0; j < 31; ++j) EXPECT_EQ(motion.joints[j].name, kCmuNames[j]) << j;
  EXPECT_EQ(parentName(motion, "LeftUpLeg"), "LHipJoint");
  EXPECT_EQ(parentName(motion, "LeftToeBase"), "LeftFoot");
  EXPECT_EQ(parentName(motion, "Neck1"), "Neck");
  EXPECT_EQ(parentName(motion, "LeftArm"), "LeftShoulder");
  EXPECT_EQ(parentName(motion, "LThumb"), "LeftHand");
  EXPECT_EQ(parentName(motion, "RightShoulder"), "Spine1");
  EXPECT_EQ(motion.rotations.size(), std::size_t(3600) * 31);
  // Standing height in CMU units, sole to head top.
  const double height = restHeight(motion);
  EXPECT_GT(height, 24.0);
  EXPECT_LT(height, 31.0);
}

TEST(Synth, TruthPartitionsTheSequenceWithRecurringBehaviours) {
  const SynthSample& sample = defaultSample();
  const auto& truth = sample.truth;
  ASSERT_GE(truth.size(), 9u);
  ASSERT_LE(truth.size(), 11u);
  EXPECT_EQ(truth.front().start, 0);
  EXPECT_EQ(truth.back().end, sample.motion.frameCount);
  std::map<std::string, int> occurrences;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      EXPECT_EQ(truth[i].start, truth[i - 1].end);
      EXPECT_NE(truth[i].label, truth[i - 1].label) << "two neighbours with one label at " << i;
    }
    EXPECT_GE(truth[i].end - truth[i].start, 120) << "segment " << i << " is under a second";
    EXPECT_EQ(truth[i].endCutLo, -1);
    ++occurrences[truth[i].label];
  }
  EXPECT_GE(occurrences.size(), 6u);
  int recurring = 0;
  for (const auto& [label, count] : occurrences) recurring += count > 1;
  EXPECT_GE(recurring, 1);
  const std::set<std::string> known = {"walk", "jog", "jump", "squat", "punch", "kick", "wave", "idle"};
  for (const auto& [label, count] : occurrences) EXPECT_TRUE(known.count(label)) << label;
}

TEST(Synth, SameSeedSameBytesOtherSeedOtherMotion) {
  SynthOptions options;
  options.seed = 7;
  const SynthSample a = synthesize(options), b = synthesize(options);
  const std::string bvhA = writeBvh(a.motion);
  EXPECT_EQ(bvhA, writeBvh(b.motion));
  EXPECT_EQ(writeLabelsCsv(a.truth), writeLabelsCsv(b.truth));
  options.seed = 8;
  const SynthSample c = synthesize(options);
  EXPECT_NE(bvhA, writeBvh(c.motion));
  EXPECT_NE(writeLabelsCsv(a.truth), writeLabelsCsv(c.truth));
  // The hierarchy does not depend on the seed, only the motion does.
  EXPECT_EQ(bvhA.substr(0, bvhA.find("MOTION")), writeBvh(c.motion).substr(0, bvhA.find("MOTION")));
}

TEST(Synth, LengthOption) {
  for (int frames : {kSynthMinFrames, 5000, kSynthMaxFrames}) {
    SynthOptions options;
    options.frames = frames;
    const SynthSample sample = synthesize(options);
    EXPECT_EQ(sample.motion.frameCount, frames);
    EXPECT_EQ(sample.motion.rotations.size(), std::size_t(frames) * 31);
    EXPECT_EQ(sample.truth.back().end, frames);
    std::set<std::string> labels;
    for (const auto& segment : sample.truth) labels.insert(segment.label);
    EXPECT_EQ(labels.size(), 8u) << frames;
  }
  for (int frames : {-1, 1, kSynthMinFrames - 1, kSynthMaxFrames + 1}) {
    SynthOptions options;
    options.frames = frames;
    EXPECT_THROW(synthesize(options), InputError) << frames;
  }
}

TEST(Synth, WrittenBvhReadsBackToTheSameMotion) {
  const Motion& motion = defaultSample().motion;
  const std::string text = writeBvh(motion);
  const Motion loaded = parseBvh(text, "synth.bvh");
  ASSERT_EQ(loaded.frameCount, motion.frameCount);
  EXPECT_DOUBLE_EQ(loaded.fps, 120.0);
  ASSERT_EQ(loaded.jointCount(), motion.jointCount());
  for (int j = 0; j < motion.jointCount(); ++j) {
    EXPECT_EQ(loaded.joints[j].name, motion.joints[j].name);
    EXPECT_EQ(loaded.joints[j].parent, motion.joints[j].parent);
    EXPECT_EQ(loaded.joints[j].hasTip, motion.joints[j].hasTip) << motion.joints[j].name;
  }
  Pose original, reread;
  double worst = 0;
  for (int f = 0; f < motion.frameCount; ++f) {
    forwardKinematics(motion, f, original);
    forwardKinematics(loaded, f, reread);
    for (int j = 0; j < motion.jointCount(); ++j) {
      worst = std::max(worst, (original.origins[j] - reread.origins[j]).norm());
      worst = std::max(worst, (original.tips[j] - reread.tips[j]).norm());
    }
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Synth, KeyJointsResolve) {
  const Motion& motion = defaultSample().motion;
  const KeyJoints keys = resolveKeyJoints(motion);
  const char* expected[kKeyJointCount] = {"LeftArm",      "LeftForeArm", "LeftHand",  "RightArm",
                                          "RightForeArm", "RightHand",   "LeftUpLeg", "LeftLeg",
                                          "LeftFoot",     "RightUpLeg",  "RightLeg",  "RightFoot"};
  for (int k = 0; k < kKeyJointCount; ++k)
    EXPECT_EQ(motion.joints[keys.joint[k]].name, expected[k]) << kKeyJointNames[k];
  const Motion loaded = parseBvh(writeBvh(motion), "synth.bvh");
  EXPECT_EQ(resolveKeyJoints(loaded).joint, keys.joint);
}

// Physical plausibility, over a few seeds so one lucky plan cannot pass it.
class SynthSeeds : public ::testing::TestWithParam<uint64_t> {};

TEST_P(SynthSeeds, FeetOnTheGroundNothingBelowIt) {
  SynthOptions options;
  options.seed = GetParam();
  const SynthSample sample = synthesize(options);
  const Motion& motion = sample.motion;
  Pose pose;
  double lowestAnywhere = 1e300;
  for (int f = 0; f < motion.frameCount; ++f) {
    forwardKinematics(motion, f, pose);
    for (int j = 0; j < motion.jointCount(); ++j)
      lowestAnywhere = std::min({lowestAnywhere, pose.origins[j].y(), pose.tips[j].y()});
  }
  // The heel point (not a joint) is what reaches y = 0 on a heel strike; joints stay above.
  EXPECT_GT(lowestAnywhere, -1e-3);
  // Standing behaviours keep the feet flat on the floor.
  for (const TruthSegment& segment : sample.truth) {
    if (segment.label == "jump" || segment.label == "jog" || segment.label == "walk") continue;
    const Span span = settled(segment);
    for (int f = span.first; f <= span.last; ++f) {
      forwardKinematics(motion, f, pose);
      const double toe = lowestToe(motion, pose);
      ASSERT_LT(toe, 0.3) << segment.label << " frame " << f << ": feet off the ground";
    }
  }
}

TEST_P(SynthSeeds, BehavioursMoveAsTheirNamesSay) {
  SynthOptions options;
  options.seed = GetParam();
  const SynthSample sample = synthesize(options);
  const Motion& motion = sample.motion;
  Pose pose;
  // Hips height when standing straight: how far the rest skeleton reaches below its root.
  std::vector<double> restY(motion.joints.size());
  double standingHips = 0;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const int parent = motion.joints[j].parent;
    restY[j] = (parent < 0 ? 0.0 : restY[parent]) + motion.joints[j].offset.y();
    standingHips = std::max(standingHips, -(restY[j] + motion.joints[j].tip.y()));
  }
  for (const TruthSegment& segment : sample.truth) {
    const Span span = settled(segment);
    const double seconds = (span.last - span.first) / motion.fps;
    const Eigen::Vector3d a = motion.translation(span.first, 0), b = motion.translation(span.last, 0);
    const double speed = std::hypot(b.x() - a.x(), b.z() - a.z()) / seconds;  // units per second
    double low = 1e300, high = -1e300, feetUp = 0;
    for (int f = span.first; f <= span.last; ++f) {
      const double y = motion.translation(f, 0).y();
      low = std::min(low, y);
      high = std::max(high, y);
      forwardKinematics(motion, f, pose);
      feetUp = std::max(feetUp, lowestToe(motion, pose));
    }
    const std::string& label = segment.label;
    SCOPED_TRACE(label + " at frame " + std::to_string(segment.start));
    if (label == "walk") {
      // 1 unit = 5.6 cm: 8-30 units/s is 0.45-1.7 m/s.
      EXPECT_GT(speed, 8);
      EXPECT_LT(speed, 30);
    } else if (label == "jog") {
      EXPECT_GT(speed, 30);
      EXPECT_LT(speed, 80);
      EXPECT_GT(feetUp, 0.05) << "a jog has flight phases";
    } else if (label == "jump") {
      EXPECT_GT(high - standingHips, 1.5) << "the hips rise in flight";
      EXPECT_GT(feetUp, 1.0) << "both feet leave the ground";
      EXPECT_LT(standingHips - low, 8) << "crouch, not sit";
      EXPECT_GT(standingHips - low, 2);
    } else if (label == "squat") {
      EXPECT_GT(standingHips - low, 5);
      EXPECT_LT(speed, 2);
    } else {
      EXPECT_LT(speed, 2) << "stays in place";
      EXPECT_LT(high - low, 1.5);
    }
  }
}

TEST_P(SynthSeeds, PlantedFeetDoNotSlide) {
  SynthOptions options;
  options.seed = GetParam();
  const SynthSample sample = synthesize(options);
  const Motion& motion = sample.motion;
  Pose previous, pose;
  for (const TruthSegment& segment : sample.truth) {
    const Span span = settled(segment);
    std::vector<double> slides;  // units per second of toe points resting on the ground
    forwardKinematics(motion, span.first, previous);
    for (int f = span.first + 1; f <= span.last; ++f) {
      forwardKinematics(motion, f, pose);
      for (const char* name : {"LeftToeBase", "RightToeBase"}) {
        const int j = motion.findJoint(name);
        if (pose.origins[j].y() < 0.05 && previous.origins[j].y() < 0.05) {
          const Eigen::Vector3d d = pose.origins[j] - previous.origins[j];
          slides.push_back(std::hypot(d.x(), d.z()) * motion.fps);
        }
      }
      std::swap(previous, pose);
    }
    if (slides.size() < 20) continue;  // a foot hardly rests (jog)
    std::nth_element(slides.begin(), slides.begin() + slides.size() / 2, slides.end());
    EXPECT_LT(slides[slides.size() / 2], 1.5) << segment.label << " at frame " << segment.start;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, SynthSeeds, ::testing::Values(1u, 2u, 3u, 12345u));

// ---------------------------------------------------------------------------------------
// BVH writer

// A three-joint chain: root, "Upper" along +X, "Lower" along +X with an End Site.
Motion chainMotion(const std::vector<Eigen::Quaterniond>& rotations) {
  Motion motion;
  motion.sourceName = "chain";
  motion.joints.resize(3);
  motion.joints[0].name = "Root";
  motion.joints[1].name = "Upper";
  motion.joints[1].parent = 0;
  motion.joints[1].offset = {0, 1, 0};
  motion.joints[2].name = "Lower";
  motion.joints[2].parent = 1;
  motion.joints[2].offset = {2, 0, 0};
  motion.joints[2].tip = {1.5, 0, 0};
  motion.joints[2].hasTip = true;
  motion.joints[0].tip = motion.joints[1].offset;
  motion.joints[0].hasTip = true;
  motion.joints[1].tip = motion.joints[2].offset;
  motion.joints[1].hasTip = true;
  motion.fps = 60;
  motion.frameCount = int(rotations.size() / 3);
  motion.rotations = rotations;
  for (int f = 0; f < motion.frameCount; ++f) {
    motion.translations.push_back({0.5 * f, 3.0, -1.0});
    motion.translations.push_back(motion.joints[1].offset);
    motion.translations.push_back(motion.joints[2].offset);
  }
  return motion;
}

Eigen::Quaterniond zyx(double zDeg, double yDeg, double xDeg) {
  const double r = 3.14159265358979323846 / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(zDeg * r, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(yDeg * r, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(xDeg * r, Eigen::Vector3d::UnitX()));
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

TEST(BvhWriter, RotationsSurviveIncludingTheGimbal) {
  std::vector<Eigen::Quaterniond> rotations;
  // Gimbal (y = +-90) exactly and within rounding of it, then a deterministic spread.
  const double cases[][3] = {{30, 90, -40},      {-120, -90, 75}, {10, 89.99999, 5}, {0, -89.9999, 170},
                             {179.9, 0, -179.9}, {0, 0, 0},       {-45, 45, 135},    {90, 90, 90}};
  for (const auto& c : cases) rotations.push_back(zyx(c[0], c[1], c[2]));
  uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  };
  for (int i = 0; i < 300; ++i) rotations.push_back(Eigen::Quaterniond(next(), next(), next(), next()).normalized());
  while (rotations.size() % 3) rotations.push_back(Eigen::Quaterniond::Identity());
  const Motion motion = chainMotion(rotations);
  const Motion loaded = parseBvh(writeBvh(motion), "chain.bvh");
  ASSERT_EQ(loaded.frameCount, motion.frameCount);
  EXPECT_DOUBLE_EQ(loaded.fps, 60.0);
  double worst = 0;
  for (std::size_t i = 0; i < rotations.size(); ++i)
    worst = std::max(worst, angleBetween(motion.rotations[i], loaded.rotations[i]));
  // Four decimals of a degree: at most 3 x 5e-5 degrees off.
  EXPECT_LT(worst, 3e-6);
  Pose a, b;
  for (int f = 0; f < motion.frameCount; ++f) {
    forwardKinematics(motion, f, a);
    forwardKinematics(loaded, f, b);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LT((a.origins[j] - b.origins[j]).norm(), 1e-4);
      EXPECT_LT((a.tips[j] - b.tips[j]).norm(), 1e-4);
    }
  }
}

TEST(BvhWriter, LayoutOfTheText) {
  const Motion motion = chainMotion({zyx(0, 0, -1e-7), zyx(-1e-9, 0, 0), zyx(10, 20, 30)});
  const std::string text = writeBvh(motion);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT Root\n{\n\tOFFSET 0.0000 0.0000 0.0000\n"
                       "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                       "\tJOINT Upper\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"), std::string::npos);
  EXPECT_NE(text.find("End Site\n\t\t\t{\n\t\t\t\tOFFSET 1.5000 0.0000 0.0000\n"), std::string::npos);
  EXPECT_NE(text.find("MOTION\nFrames: 1\nFrame Time: 0.01666666667\n"), std::string::npos);
  EXPECT_EQ(text.find("-0.0000"), std::string::npos) << "rounded negative zero printed";
  const std::string last = text.substr(text.rfind("\n", text.size() - 2) + 1);
  EXPECT_EQ(last,
            "0.0000 3.0000 -1.0000 0.0000 0.0000 0.0000 0.0000 0.0000 0.0000 "
            "10.0000 20.0000 30.0000\n");
}

TEST(BvhWriter, FollowsTheHierarchyWhenIndicesAreNotDepthFirst) {
  // Root with children A and B; C is A's child but listed after B.
  Motion motion;
  motion.sourceName = "order";
  const char* names[] = {"Root", "A", "B", "C"};
  const int parents[] = {-1, 0, 0, 1};
  const Eigen::Vector3d offsets[] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 2, 0}};
  for (int j = 0; j < 4; ++j) {
    Joint joint;
    joint.name = names[j];
    joint.parent = parents[j];
    joint.offset = offsets[j];
    motion.joints.push_back(joint);
  }
  // Tips as BVH defines them: the first child's offset, else the End Site.
  motion.joints[0].tip = offsets[1];
  motion.joints[1].tip = offsets[3];
  motion.joints[3].tip = {0, 1, 0};
  for (int j : {0, 1, 3}) motion.joints[j].hasTip = true;
  motion.frameCount = 2;
  for (int f = 0; f < 2; ++f)
    for (int j = 0; j < 4; ++j) {
      motion.rotations.push_back(zyx(10.0 * (j + 1) * (f + 1), 5.0 * j, -7.0 * f));
      motion.translations.push_back(j == 0 ? Eigen::Vector3d(f, 1, 2) : offsets[j]);
    }
  const Motion loaded = parseBvh(writeBvh(motion), "order.bvh");
  ASSERT_EQ(loaded.jointCount(), 4);
  Pose a, b;
  for (int f = 0; f < 2; ++f) {
    forwardKinematics(motion, f, a);
    forwardKinematics(loaded, f, b);
    for (int j = 0; j < 4; ++j) {
      const int k = loaded.findJoint(names[j]);
      ASSERT_GE(k, 0);
      EXPECT_LT((a.origins[j] - b.origins[k]).norm(), 1e-4) << names[j];
      EXPECT_LT((a.tips[j] - b.tips[k]).norm(), 1e-4) << names[j];
    }
  }
}

// A joint other than the root that moves away from its offset gets position channels of its
// own, and reads back to the same translations; joints that stay put keep three channels.
TEST(BvhWriter, GivesTranslatingJointsPositionChannels) {
  Motion motion = chainMotion({zyx(1, 2, 3), zyx(4, 5, 6), zyx(7, 8, 9)});
  const int moving = 1;
  for (int f = 0; f < motion.frameCount; ++f)
    motion.translations[std::size_t(f) * motion.joints.size() + moving] += Eigen::Vector3d(0, 0.25 * (f + 1), 0);
  const std::string text = writeBvh(motion);
  int six = 0;
  for (std::size_t at = text.find("CHANNELS 6"); at != std::string::npos; at = text.find("CHANNELS 6", at + 1)) ++six;
  EXPECT_EQ(six, 2) << text;  // the root and the moving joint
  const Motion back = parseBvh(text, "moving.bvh");
  ASSERT_EQ(back.frameCount, motion.frameCount);
  for (int f = 0; f < motion.frameCount; ++f)
    for (int j = 0; j < motion.jointCount(); ++j)
      EXPECT_LT((back.translation(f, j) - motion.translation(f, j)).norm(), 1e-4) << f << " " << j;
  // Unchanged otherwise: a motion whose joints only rotate is written as before.
  const std::string still = writeBvh(chainMotion({zyx(1, 2, 3), zyx(4, 5, 6), zyx(7, 8, 9)}));
  EXPECT_EQ(still.find("CHANNELS 6", still.find("CHANNELS 6") + 1), std::string::npos) << still;
}

std::string writeError(const Motion& motion) {
  try {
    writeBvh(motion);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(BvhWriter, RefusesWhatBvhCannotHold) {
  const Motion good = chainMotion({zyx(1, 2, 3), zyx(4, 5, 6), zyx(7, 8, 9)});
  EXPECT_NO_THROW(writeBvh(good));

  Motion empty;
  EXPECT_NE(writeError(empty).find("no joints"), std::string::npos);

  Motion mismatch = good;
  mismatch.rotations.pop_back();
  EXPECT_NE(writeError(mismatch).find("frames x joints"), std::string::npos);

  Motion badName = good;
  badName.joints[2].name = "Lo\nwer";
  EXPECT_NE(writeError(badName).find("name"), std::string::npos);
  badName.joints[2].name = "";
  EXPECT_NE(writeError(badName).find("name"), std::string::npos);

  Motion notFinite = good;
  notFinite.translations[0].x() = std::nan("");
  EXPECT_NE(writeError(notFinite).find("non-finite"), std::string::npos);

  Motion zeroRotation = good;
  zeroRotation.rotations[2] = Eigen::Quaterniond(0, 0, 0, 0);
  EXPECT_NE(writeError(zeroRotation).find("invalid rotation"), std::string::npos);

  Motion noRate = good;
  noRate.fps = 0;
  EXPECT_NE(writeError(noRate).find("frame rate"), std::string::npos);
}

// Real captures through the writer: an ASF/AMC (other channel orders, rotated bone axes,
// DOF-limited joints) and a BVH whose arms use Z X Y channels must come back unchanged.
void expectSameWorld(const Motion& motion, const Motion& loaded, double tolerance) {
  ASSERT_EQ(loaded.frameCount, motion.frameCount);
  ASSERT_EQ(loaded.jointCount(), motion.jointCount());
  Pose a, b;
  double worst = 0;
  for (int f = 0; f < motion.frameCount; f += 7) {
    forwardKinematics(motion, f, a);
    forwardKinematics(loaded, f, b);
    for (int j = 0; j < motion.jointCount(); ++j) {
      const int k = loaded.findJoint(motion.joints[j].name);
      ASSERT_GE(k, 0) << motion.joints[j].name;
      worst = std::max(worst, (a.origins[j] - b.origins[k]).norm());
    }
  }
  EXPECT_LT(worst, tolerance);
}

TEST(BvhWriter, RewritesRealCaptures) {
  MOTIONSEG_REQUIRE_DATA();
  const Motion amc =
      loadMotionFiles(test::dataPath("cmu86_zhou_aca/86_01.amc"), test::dataPath("cmu86_zhou_aca/86.asf"));
  expectSameWorld(amc, parseBvh(writeBvh(amc), "86_01.bvh"), 1e-3 * restHeight(amc));
  const Motion bvh = loadMotionFiles(test::dataPath("bvh11_cmu131/131_01.bvh"));
  expectSameWorld(bvh, parseBvh(writeBvh(bvh), "131_01.bvh"), 1e-3);
}

// ---------------------------------------------------------------------------------------
// CLI

#if !defined(_WIN32)
int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SynthCli, WritesWhatTheLibraryMakes) {
  const auto dir = std::filesystem::temp_directory_path() / ("motionseg_synth_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string bvh = (dir / "sample.bvh").string(), csv = (dir / "sample.csv").string(),
                    out = (dir / "stdout.json").string(), err = (dir / "stderr.txt").string();
  const std::string cli = "'" + test::cliPath() + "' synth";
  ASSERT_EQ(run(cli + " --out '" + bvh + "' --labels '" + csv + "' --seed 18446744073709551615 --frames 1500 > '" +
                out + "' 2> '" + err + "'"),
            0)
      << slurp(err);
  SynthOptions options;
  options.seed = 18446744073709551615ull;
  options.frames = 1500;
  const SynthSample sample = synthesize(options);
  EXPECT_EQ(slurp(bvh), writeBvh(sample.motion));
  EXPECT_EQ(slurp(csv), writeLabelsCsv(sample.truth));
  EXPECT_EQ(slurp(csv).rfind("start_frame,end_frame,label\n1,", 0), 0u);
  EXPECT_NE(slurp(out).find("\"frames\":1500"), std::string::npos) << slurp(out);

  // Bad input: exit 2 with one "arguments:0: ..." line.
  for (const std::string& bad :
       {std::string(" --out '" + bvh + "' --labels '" + csv + "' --frames 10"),
        std::string(" --out '" + bvh + "' --labels '" + csv + "' --seed -3"),
        std::string(" --out '" + bvh + "' --labels '" + csv + "' --seed 18446744073709551616"),
        std::string(" --out '" + bvh + "' --labels '" + csv + "' --frame 2000"), std::string(" --out '" + bvh + "'"),
        std::string(" --out '" + bvh + "' --labels '" + bvh + "'")}) {
    EXPECT_EQ(run(cli + bad + " > /dev/null 2> '" + err + "'"), 2) << bad;
    EXPECT_EQ(slurp(err).rfind("arguments:0: ", 0), 0u) << slurp(err);
  }
  // An unwritable destination names the file.
  const std::string missing = (dir / "no" / "such" / "dir.bvh").string();
  EXPECT_EQ(run(cli + " --out '" + missing + "' --labels '" + csv + "' 2> '" + err + "'"), 2);
  EXPECT_EQ(slurp(err).rfind(missing + ":0: ", 0), 0u) << slurp(err);
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace motionseg
