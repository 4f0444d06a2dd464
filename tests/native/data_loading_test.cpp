// Every motion file of ../shared/data loads with the frame count SOURCES.md gives, keeps its
// bone lengths in every frame, and has its 12 key joints resolved.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "clip_checks.h"
#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/model/kinematics.h"
#include "test_data.h"

using namespace motionseg;
using motionseg::test::dataPath;
using motionseg::test::expectSameFrames;
using motionseg::test::expectSamePositions;

namespace {

struct DataFile {
  std::string motion;  // relative to the data folder
  std::string asf;     // empty for BVH
  int frames;
  int joints;  // 0: not checked
  double fps;
};

std::vector<DataFile> listedFiles() {
  std::vector<DataFile> files = {
      {"cmu86_zhou_aca/86_01.amc", "cmu86_zhou_aca/86.asf", 4579, 31, 120},
      {"cmu86_zhou_aca/86_09.amc", "cmu86_zhou_aca/86.asf", 4794, 31, 120},
      // 13.asf is not in the data; all CMU skeletons share bone names (SOURCES.md section 3).
      {"mocap6_fox_hughes/amc/13_29.amc", "cmu86_zhou_aca/86.asf", 4592, 31, 120},
      {"mocap6_fox_hughes/amc/13_30.amc", "cmu86_zhou_aca/86.asf", 2465, 31, 120},
      {"mocap6_fox_hughes/amc/13_31.amc", "cmu86_zhou_aca/86.asf", 3017, 31, 120},
      {"hdm05_ca_sheet04/HDM_bk_walk.amc", "hdm05_ca_sheet04/HDM_bk.asf", 542, 31, 120},
      {"bvh11_cmu131/131_01.bvh", "", 994, 31, 120},
      {"bvh11_cmu131/131_02.bvh", "", 1247, 31, 120},
      {"bvh11_cmu131/131_03.bvh", "", 1102, 31, 120},
      {"bvh_parser_samples_20tab/test_freebvh.bvh", "", 69, 55, 30},
      {"bvh_parser_samples_20tab/test_mocapbank.bvh", "", 455, 19, 30},
  };
  // The 44 HDM05 cuts, with frame counts from cuts_labels.csv and their actor's ASF.
  std::ifstream labels(dataPath("hdm05_cuts_jointlearning/cuts_labels.csv"));
  std::string line;
  std::getline(labels, line);  // header: file,actor,label,frames,...
  while (std::getline(labels, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 4) continue;
    files.push_back({"hdm05_cuts_jointlearning/" + cells[0], "hdm05_cuts_jointlearning/HDM_" + cells[1] + ".asf",
                     std::stoi(cells[3]), 31, 120});
  }
  return files;
}

Motion load(const DataFile& f) {
  return loadMotionFiles(dataPath(f.motion), f.asf.empty() ? std::string() : dataPath(f.asf));
}

// A file's text, its ASF's text and the take read from them, for cutting clips in its format.
struct TakeWithText {
  std::string asfName, text, asfText;
  Motion take;

  explicit TakeWithText(const DataFile& f)
      : asfName(f.asf),
        text(readFile(dataPath(f.motion))),
        asfText(f.asf.empty() ? std::string() : readFile(dataPath(f.asf))),
        take(loadMotion(text, f.motion, asfText, asfName)) {}

  // Frames [start, end) cut in the take's own format (clips.h cutSourceText), read back.
  Motion clip(int start, int end, bool inPlace) const {
    return loadMotion(cutSourceText(take, text, start, end, inPlace), "clip" + clipExtension(take, true), asfText,
                      asfName);
  }
};

}  // namespace

TEST(DataLoading, EveryFileLoadsWithItsFrameCount) {
  MOTIONSEG_REQUIRE_DATA();
  const std::vector<DataFile> files = listedFiles();
  int hdmCuts = 0;
  for (const DataFile& f : files) hdmCuts += f.motion.find("hdm05_cuts") == 0;
  EXPECT_EQ(hdmCuts, 44);
  for (const DataFile& f : files) {
    SCOPED_TRACE(f.motion);
    const Motion m = load(f);
    EXPECT_EQ(m.frameCount, f.frames);
    if (f.joints) EXPECT_EQ(m.jointCount(), f.joints);
    EXPECT_EQ(m.fps, f.fps);
    EXPECT_EQ(m.format, f.asf.empty() ? "bvh" : "asf/amc");
    EXPECT_EQ(m.rotations.size(), std::size_t(m.frameCount) * m.joints.size());
    EXPECT_EQ(m.translations.size(), m.rotations.size());
    EXPECT_EQ(m.lengthUnit, f.asf.empty() ? 1.0 : 0.45);
    for (std::size_t j = 0; j < m.joints.size(); ++j) EXPECT_LT(m.joints[j].parent, int(j));
  }
}

// Clips in the take's own format (clips.h cutSourceText) on every real file, whatever its
// writer's quirks (tabs, CRLF, comments, Tido's AMC header): three clips that together cover the
// take read back to its frames, bit for bit.
TEST(DataLoading, EveryFileCutsIntoClipsInItsOwnFormat) {
  MOTIONSEG_REQUIRE_DATA();
  for (const DataFile& f : listedFiles()) {
    SCOPED_TRACE(f.motion);
    const TakeWithText source(f);
    const Motion& take = source.take;
    const int cuts[] = {0, take.frameCount / 3, take.frameCount / 3 + 1, take.frameCount};
    for (int c = 0; c < 3; ++c) {
      const int start = cuts[c], end = cuts[c + 1];
      const Motion clip = source.clip(start, end, /*inPlace=*/false);
      ASSERT_EQ(clip.frameCount, end - start);
      ASSERT_EQ(clip.fps, take.fps);
      SCOPED_TRACE(start);
      expectSameFrames(clip, take, start);
    }
  }
}

// ... and placed in place in its own format, every real file's middle third stands where
// extractClip places it, within the six decimals written.
TEST(DataLoading, EveryFileCutsIntoClipsInPlaceInItsOwnFormat) {
  MOTIONSEG_REQUIRE_DATA();
  for (const DataFile& f : listedFiles()) {
    SCOPED_TRACE(f.motion);
    const TakeWithText source(f);
    const Motion& take = source.take;
    const int start = take.frameCount / 3, end = 2 * take.frameCount / 3 + 1;
    const Motion clip = source.clip(start, end, /*inPlace=*/true);
    expectSamePositions(clip, extractClip(take, start, end, /*inPlace=*/true), 5, 1e-5 * restHeight(take) + 1e-5);
  }
}

TEST(DataLoading, AsfBonesKeepTheirLengthInEveryFrame) {
  MOTIONSEG_REQUIRE_DATA();
  for (const DataFile& f : listedFiles()) {
    if (f.asf.empty()) continue;
    SCOPED_TRACE(f.motion);
    const Motion m = load(f);
    // ASF lengths as written in the file, for the bones of this skeleton.
    std::map<std::string, double> asfLength;
    {
      std::ifstream in(dataPath(f.asf));
      std::string word, name;
      while (in >> word) {
        if (word == "name")
          in >> name;
        else if (word == "length" && !name.empty())
          in >> asfLength[name];
      }
    }
    Pose pose;
    double worst = 0;
    for (int frame = 0; frame < m.frameCount; ++frame) {
      forwardKinematics(m, frame, pose);
      for (int j = 1; j < m.jointCount(); ++j) {
        const double expected = asfLength.at(m.joints[std::size_t(j)].name);
        const double actual = (pose.tips[std::size_t(j)] - pose.origins[std::size_t(j)]).norm();
        worst = std::max(worst, std::abs(actual - expected) / std::max(expected, 1e-300));
      }
    }
    EXPECT_LE(worst, 1e-9);
  }
}

TEST(DataLoading, KeyJointsResolveOnEveryFile) {
  MOTIONSEG_REQUIRE_DATA();
  const std::map<std::string, std::array<const char*, kKeyJointCount>> expected = {
      {"asf/amc",
       {"lhumerus", "lradius", "lwrist", "rhumerus", "rradius", "rwrist", "lfemur", "ltibia", "lfoot", "rfemur",
        "rtibia", "rfoot"}},
      {"bvh11_cmu131",
       {"LeftShoulder", "LeftElbow", "LeftWrist", "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee",
        "LeftAnkle", "RightHip", "RightKnee", "RightAnkle"}},
      {"test_mocapbank",
       {"LeftShoulder", "LeftElbow", "LeftWrist", "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee",
        "LeftAnkle", "RightHip", "RightKnee", "RightAnkle"}},
      {"test_freebvh",
       {"mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand", "mixamorig:RightArm",
        "mixamorig:RightForeArm", "mixamorig:RightHand", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg",
        "mixamorig:LeftFoot", "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot"}},
  };
  for (const DataFile& f : listedFiles()) {
    SCOPED_TRACE(f.motion);
    const Motion m = load(f);
    const KeyJoints keys = resolveKeyJoints(m);
    std::string group = "asf/amc";
    for (const char* g : {"bvh11_cmu131", "test_mocapbank", "test_freebvh"})
      if (f.motion.find(g) != std::string::npos) group = g;
    for (int k = 0; k < kKeyJointCount; ++k)
      EXPECT_EQ(m.joints[std::size_t(keys.joint[std::size_t(k)])].name, expected.at(group)[std::size_t(k)])
          << kKeyJointNames[std::size_t(k)];
  }
}

TEST(DataLoading, TopologyFallbackFindsTheSameJointsOnRealSkeletons) {
  MOTIONSEG_REQUIRE_DATA();
  // Renaming every joint defeats the name schemes; the topology must pick the same bones.
  for (const char* path : {"bvh11_cmu131/131_01.bvh", "bvh_parser_samples_20tab/test_mocapbank.bvh",
                           "bvh_parser_samples_20tab/test_freebvh.bvh"}) {
    SCOPED_TRACE(path);
    Motion m = loadMotionFiles(dataPath(path));
    const KeyJoints named = resolveKeyJoints(m);
    for (std::size_t j = 0; j < m.joints.size(); ++j) m.joints[j].name = "bone" + std::to_string(j);
    const KeyJoints topological = resolveKeyJoints(m);
    EXPECT_EQ(named.joint, topological.joint);
  }
  for (const char* asf : {"cmu86_zhou_aca/86.asf", "hdm05_cuts_jointlearning/HDM_bd.asf",
                          "hdm05_cuts_jointlearning/HDM_bk.asf", "hdm05_ca_sheet04/HDM_bk.asf"}) {
    SCOPED_TRACE(asf);
    Motion m = parseAmc(parseAsf(readFile(dataPath(asf)), asf), "1\n", "rest.amc");
    const KeyJoints named = resolveKeyJoints(m);
    for (std::size_t j = 0; j < m.joints.size(); ++j) m.joints[j].name = "bone" + std::to_string(j);
    EXPECT_EQ(named.joint, resolveKeyJoints(m).joint);
  }
}

TEST(DataLoading, ParsingIsDeterministic) {
  MOTIONSEG_REQUIRE_DATA();
  const std::string amcText = readFile(dataPath("cmu86_zhou_aca/86_09.amc"));
  const AsfHandle asf = parseAsf(readFile(dataPath("cmu86_zhou_aca/86.asf")), "86.asf");
  const Motion first = parseAmc(asf, amcText, "86_09.amc");
  const Motion second = parseAmc(asf, amcText, "86_09.amc");
  ASSERT_EQ(first.rotations.size(), second.rotations.size());
  for (std::size_t i = 0; i < first.rotations.size(); ++i) {
    ASSERT_EQ(first.rotations[i].coeffs(), second.rotations[i].coeffs());
    ASSERT_EQ(first.translations[i], second.translations[i]);
  }
}

TEST(DataLoading, ParsingAndKinematicsAreFast) {
  MOTIONSEG_REQUIRE_DATA();
#ifndef NDEBUG
  GTEST_SKIP() << "timings are only meaningful in an optimised (NDEBUG) build";
#endif
  const std::string amcText = readFile(dataPath("cmu86_zhou_aca/86_09.amc"));
  const AsfHandle asf = parseAsf(readFile(dataPath("cmu86_zhou_aca/86.asf")), "86.asf");
  double best = 1e9;
  Motion motion;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    motion = parseAmc(asf, amcText, "86_09.amc");
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("86_09.amc parse: %.1f ms (best of 3)\n", best);
  // The target is well under 100 ms; the bound leaves room for a loaded machine while still
  // catching a parser that went quadratic or back to iostreams per token.
  EXPECT_LT(best, 250.0);

  Pose pose;
  double fkBest = 1e9;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int frame = 0; frame < motion.frameCount; ++frame) forwardKinematics(motion, frame, pose);
    fkBest =
        std::min(fkBest, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("86_09 forward kinematics, all %d frames: %.1f ms (best of 3)\n", motion.frameCount, fkBest);
  EXPECT_LT(fkBest, 50.0);
}
