// Cutting a take into clips (clips.h), and the `clips` command run as a user would run it.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli_run.h"
#include "clip_checks.h"
#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/kinematics.h"
#include "motionseg/synth/synth.h"
#include "test_data.h"

namespace motionseg {
namespace {

namespace fs = std::filesystem;
using test::expectSameFrames;
using test::expectSamePositions;

const SynthSample& sample() {
  static const SynthSample s = synthesize(SynthOptions{});
  return s;
}

// CMU 86_01 with its ASF, as text and loaded: read once for the tests that cut it as it is.
struct AmcTake {
  std::string asfPath, asfText, text;
  Motion take;
};
const AmcTake& cmu8601() {
  static const AmcTake t = [] {
    AmcTake out;
    out.asfPath = test::dataPath("cmu86_zhou_aca/86.asf");
    out.asfText = readFile(out.asfPath);
    const std::string amcPath = test::dataPath("cmu86_zhou_aca/86_01.amc");
    out.text = readFile(amcPath);
    out.take = loadMotion(out.text, amcPath, out.asfText, out.asfPath);
    return out;
  }();
  return t;
}

// World origins of every joint at one frame.
std::vector<Eigen::Vector3d> originsAt(const Motion& motion, int frame) {
  Pose pose;
  forwardKinematics(motion, frame, pose);
  return pose.origins;
}

TEST(ExtractClip, KeepsTheTakesFramesExactly) {
  const Motion& take = sample().motion;
  const Motion clip = extractClip(take, 1000, 1360, /*inPlace=*/false);
  ASSERT_EQ(clip.frameCount, 360);
  EXPECT_EQ(clip.fps, take.fps);
  expectSameFrames(clip, take, 1000);
}

TEST(ExtractClip, InPlaceStartsAtTheOriginFacingForwardWithThePosesKept) {
  const Motion& take = sample().motion;
  const int start = 2000, end = 2480;
  const Motion clip = extractClip(take, start, end, /*inPlace=*/true);
  const int up = 1;  // the sample is Y-up
  const Eigen::Vector3d root0 = clip.translation(0, 0);
  EXPECT_NEAR(root0.x(), 0, 1e-12);
  EXPECT_NEAR(root0.z(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(root0.y(), take.translation(start, 0).y());
  EXPECT_TRUE(rootFacing(clip.rotation(0, 0), up).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // A rigid motion of the whole clip: distances between joints within a frame and between the
  // root's positions across frames are the take's, heights too.
  for (int f : {0, 123, 479}) {
    const auto a = originsAt(clip, f), b = originsAt(take, start + f);
    for (std::size_t j = 1; j < a.size(); j += 5) {
      EXPECT_NEAR((a[j] - a[0]).norm(), (b[j] - b[0]).norm(), 1e-9);
      EXPECT_NEAR(a[j].y(), b[j].y(), 1e-9);
    }
    EXPECT_NEAR((clip.translation(f, 0) - root0).norm(),
                (take.translation(start + f, 0) - take.translation(start, 0)).norm(), 1e-9);
  }
  for (int j = 1; j < clip.jointCount(); ++j)
    EXPECT_TRUE(clip.rotation(100, j).coeffs() == take.rotation(start + 100, j).coeffs());
}

// A one-joint motion, Z up, whose root faces +X (its forward axis when Z is up) and then walks
// along +X.
Motion walkerAlongX() {
  Motion motion;
  motion.joints.push_back(Joint{"root"});
  motion.frameCount = 2;
  motion.rotations = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  motion.translations = {{1, 2, 3}, {2, 2, 3}};
  return motion;
}

TEST(PlaceRoot, TurnsAboutWhicheverAxisIsVertical) {
  const int up = 2;
  Motion motion = walkerAlongX();
  EXPECT_TRUE(rootFacing(motion.rotations[0], up).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  // Placed at (5, 6) facing +Y, it walks along +Y at its own height.
  placeRoot(motion, 0, 2, Eigen::Vector3d(5, 6, 99), Eigen::Vector3d(0, 2, 7), up);
  EXPECT_TRUE(motion.translations[0].isApprox(Eigen::Vector3d(5, 6, 3), 1e-12));
  EXPECT_TRUE(motion.translations[1].isApprox(Eigen::Vector3d(5, 7, 3), 1e-12));
  EXPECT_TRUE(rootFacing(motion.rotations[1], up).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Half turns and turns the other way.
  for (const Eigen::Vector3d& facing : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, -1, 0)}) {
    Motion m = walkerAlongX();
    placeRoot(m, 0, 2, Eigen::Vector3d::Zero(), facing, up);
    const Eigen::Vector3d expected = facing.normalized();
    EXPECT_TRUE(rootFacing(m.rotations[0], up).isApprox(expected, 1e-12)) << facing.transpose();
    EXPECT_TRUE((m.translations[1] - m.translations[0]).isApprox(expected, 1e-12)) << facing.transpose();
    EXPECT_NEAR(m.rotations[0].norm(), 1, 1e-15);
  }
}

TEST(ExtractClip, RoundTripsThroughBvh) {
  const Motion& take = sample().motion;
  const Motion clip = extractClip(take, 360, 900, /*inPlace=*/false);
  const Motion back = loadMotion(writeBvh(clip), "clip.bvh");
  ASSERT_EQ(back.frameCount, 540);
  EXPECT_DOUBLE_EQ(back.fps, take.fps);
  const double tolerance = 1e-3 * restHeight(take);
  for (int f : {0, 269, 539}) {
    const auto a = originsAt(back, f), b = originsAt(take, 360 + f);
    for (std::size_t j = 0; j < a.size(); ++j) EXPECT_LT((a[j] - b[j]).norm(), tolerance) << f << " " << j;
  }
}

TEST(ExtractClip, RefusesRangesOutsideTheTake) {
  const Motion& take = sample().motion;
  for (auto [start, end] : {std::pair{-1, 10}, {10, 10}, {20, 10}, {0, take.frameCount + 1}}) {
    try {
      extractClip(take, start, end, false);
      ADD_FAILURE() << start << " " << end;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("non-empty range of frames"), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(extractClip(take, 0, take.frameCount, false).frameCount, take.frameCount);
}

TEST(ClipFileName, NumbersAndCleansNames) {
  EXPECT_EQ(clipFileName("86_01.amc", 2, 7, "walk", ".bvh"), "86_01_03_walk.bvh");
  EXPECT_EQ(clipFileName("/data/take one.bvh", 0, 120, "left kick / fast", ".bvh"), "take_one_001_left_kick_fast.bvh");
  EXPECT_EQ(clipFileName("C:\\mocap\\t.bvh", 9, 10, "cluster 2", ".bvh"), "t_10_cluster_2.bvh");
  EXPECT_EQ(clipFileName("x.bvh", 0, 1, "  ", ".bvh"), "x_01_clip.bvh");
  EXPECT_EQ(clipFileName("x.bvh", 0, 1, "d\xc3\xa9p\xc3\xb4t", ".bvh"), "x_01_d_p_t.bvh");  // UTF-8 letters
  EXPECT_EQ(clipFileName("", 0, 1, "a", ".bvh"), "motion_01_a.bvh");
  EXPECT_EQ(clipFileName(std::string(300, 't') + ".bvh", 0, 1, std::string(300, 'l'), ".bvh"),
            std::string(100, 't') + "_01_" + std::string(100, 'l') + ".bvh");
}

// ---- clips in the take's own format ----

// Every rotation and translation of clip frame f equals the take's frame start + f, bit for bit:
// the clip's lines are the take's, read by the same loader.
TEST(CutSourceText, BvhKeepsTheHeaderAndTheFrameLinesAsWritten) {
  // CRLF line breaks, a blank line among the frames and values written with many digits: all
  // pass through untouched.
  const std::string text =
      "HIERARCHY\r\nROOT hips\r\n{\r\n  OFFSET 0 0 0\r\n  CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\r\n  End Site\r\n  {\r\n    OFFSET 0 1 0\r\n  }\r\n}\r\nMOTION\r\n"
      "Frames: 4\r\nFrame Time: 0.0083333\r\n"
      "0 1 2 3 4 5\r\n1.000001 1 2 3 4 5\r\n\r\n2 1 2 3 4 5.123456789\r\n3 1 2 3 4 5\r\n";
  const Motion take = parseBvh(text, "t.bvh");
  const std::string clip = cutSourceText(take, text, 1, 3, false);
  EXPECT_EQ(clip,
            "HIERARCHY\r\nROOT hips\r\n{\r\n  OFFSET 0 0 0\r\n  CHANNELS 6 Xposition Yposition Zposition "
            "Zrotation Xrotation Yrotation\r\n  End Site\r\n  {\r\n    OFFSET 0 1 0\r\n  }\r\n}\r\nMOTION\r\n"
            "Frames: 2\r\nFrame Time: 0.0083333\r\n1.000001 1 2 3 4 5\r\n\r\n2 1 2 3 4 5.123456789\r\n");
  expectSameFrames(parseBvh(clip, "clip.bvh"), take, 1);
  // A UTF-8 byte order mark is read past, and the clip is cut as from the text after it.
  const std::string marked = "\xEF\xBB\xBF" + text;
  EXPECT_EQ(cutSourceText(parseBvh(marked, "t.bvh"), marked, 1, 3, false), clip);
  // The last frame, in a file without a final line break.
  const std::string unterminated = text.substr(0, text.size() - 2);
  const std::string last = cutSourceText(parseBvh(unterminated, "t.bvh"), unterminated, 3, 4, false);
  const std::string tail = "}\r\nMOTION\r\nFrames: 1\r\nFrame Time: 0.0083333\r\n3 1 2 3 4 5";
  EXPECT_EQ(last.substr(last.size() - tail.size()), tail);
}

TEST(CutSourceText, BvhOfTheSampleReadsBackToTheTakesFrames) {
  const std::string text = writeBvh(sample().motion);
  const Motion take = parseBvh(text, "take.bvh");
  const Motion clip = parseBvh(cutSourceText(take, text, 1000, 1360, false), "clip.bvh");
  ASSERT_EQ(clip.frameCount, 360);
  EXPECT_EQ(clip.fps, take.fps);
  expectSameFrames(clip, take, 1000);
  // The whole take cut whole is the file itself.
  EXPECT_TRUE(cutSourceText(take, text, 0, take.frameCount, false) == text);
}

TEST(CutSourceText, AmcRenumbersTheFramesAndKeepsTheirLines) {
  MOTIONSEG_REQUIRE_DATA();
  const auto& [asfPath, asfText, text, take] = cmu8601();
  const std::string clip = cutSourceText(take, text, 1184, 1500, false);
  // The header as written, then frame 1185 of the take as frame 1 of the clip (the file's line
  // breaks are CRLF). Compared with == rather than EXPECT_EQ, which would print megabytes.
  const std::size_t header = text.find("\r\n1\r\n") + 2;
  ASSERT_NE(header, std::string::npos + 2);
  EXPECT_TRUE(clip.compare(0, header, text, 0, header) == 0);
  const std::size_t from = text.find("\r\n1185\r\n") + 8, to = text.find("\r\n1186\r\n") + 2;
  EXPECT_TRUE(clip.substr(header, 3 + (to - from)) == "1\r\n" + text.substr(from, to - from));
  const Motion back = loadMotion(clip, "clip.amc", asfText, asfPath);
  ASSERT_EQ(back.frameCount, 316);
  expectSameFrames(back, take, 1184);
  EXPECT_TRUE(cutSourceText(take, text, 0, take.frameCount, false) == text);
}

TEST(CutSourceText, RefusesAnotherTextAMotionWithoutOneAndBadRanges) {
  const std::string text = writeBvh(sample().motion);
  const Motion take = parseBvh(text, "take.bvh");
  EXPECT_THROW(
      {
        try {
          cutSourceText(take, text + "\n", 0, 10, false);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("not the one the motion was read from"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  EXPECT_THROW(cutSourceText(sample().motion, text, 0, 10, false), InputError);  // built in code
  EXPECT_THROW(cutSourceText(take, text, 10, 10, false), InputError);
  EXPECT_THROW(cutSourceText(take, text, -1, 10, false), InputError);
  EXPECT_THROW(cutSourceText(take, text, 0, take.frameCount + 1, false), InputError);
  // A clip is cut from a file, but is no file's text itself.
  EXPECT_THROW(cutSourceText(extractClip(take, 0, 10, false), text, 0, 5, false), InputError);
}

// In place in the take's own format: the same placement as extractClip's, within the six
// decimals written, every line but the root's as it was, and the root's angles continuous.
void expectPlacedInOwnFormat(const Motion& take, const std::string& text, const std::string& clipText,
                             const Motion& clip, int start, double positionTolerance) {
  expectSamePositions(clip, extractClip(take, start, start + clip.frameCount, /*inPlace=*/true), 7, positionTolerance);
  // Every byte outside the root's values is the take's: each line of the clip, with the root's
  // values taken out, is a line of the take with its own taken out.
  const int rootValues = int(take.source.rootChannels.size());
  const bool bvh = take.format == "bvh";
  auto withoutRoot = [&](const std::string& line) {
    std::istringstream tokens(line);
    std::string token, rest;
    if (bvh) {
      double number;
      if (!(std::istringstream(line) >> number)) return line;  // not a frame line
    } else {
      tokens >> token;
      if (token != take.joints[0].name) return line;
    }
    for (int v = 0; v < rootValues; ++v) tokens >> token;
    std::getline(tokens, rest);
    return std::string(bvh ? "" : "root") + "|" + rest;
  };
  std::set<std::string> takeLines;
  std::istringstream takeStream(text), clipStream(clipText);
  for (std::string line; std::getline(takeStream, line);) takeLines.insert(withoutRoot(line));
  int others = 0;
  for (std::string line; std::getline(clipStream, line);) others += !takeLines.count(withoutRoot(line));
  EXPECT_EQ(others, bvh ? 1 : 0) << "only the Frames: line (BVH) differs";
}

TEST(CutSourceText, InPlaceBvhMovesOnlyTheRootsValues) {
  const std::string text = writeBvh(sample().motion);
  const Motion take = parseBvh(text, "take.bvh");
  const std::string clipText = cutSourceText(take, text, 2000, 2480, /*inPlace=*/true);
  const Motion clip = parseBvh(clipText, "clip.bvh");
  expectPlacedInOwnFormat(take, text, clipText, clip, 2000, 1e-5 * restHeight(take));
  const Eigen::Vector3d root0 = clip.translation(0, 0);
  EXPECT_NEAR(root0.x(), 0, 1e-6);
  EXPECT_NEAR(root0.z(), 0, 1e-6);
}

TEST(CutSourceText, InPlaceAmcRewritesTheRootLineInItsOrderAxisAndUnit) {
  MOTIONSEG_REQUIRE_DATA();
  const auto& [asfPath, asfText, text, take] = cmu8601();
  const std::string clipText = cutSourceText(take, text, 1184, 2400, /*inPlace=*/true);
  const Motion clip = loadMotion(clipText, "clip.amc", asfText, asfPath);
  expectPlacedInOwnFormat(take, text, clipText, clip, 1184, 1e-4 * restHeight(take));
  // The root's angles (86_01 turns through -543 degrees and more) never jump by a turn or flip
  // to the other Euler solution (the take itself turns by up to 84 degrees in one frame).
  std::vector<double> previous;
  for (std::size_t at = clipText.find("\nroot "); at != std::string::npos; at = clipText.find("\nroot ", at + 1)) {
    std::vector<double> values;
    std::size_t p = at + 6;
    for (int v = 0; v < 6; ++v) {
      std::size_t used = 0;
      values.push_back(std::stod(clipText.substr(p), &used));
      p += used;
    }
    if (!previous.empty())
      for (int v = 3; v < 6; ++v) ASSERT_LT(std::abs(values[v] - previous[v]), 90.0) << at;
    previous = values;
  }
  EXPECT_FALSE(previous.empty());
}

// Found by fuzzing: the in-place rewrite split the root's values at spaces and tabs only, while
// the loaders also separate tokens with vertical tabs and form feeds, so "-1.\t\v\v 0.3" lost
// its separator and the clip did not read back.
TEST(CutSourceText, InPlaceSeparatesValuesAsTheLoadersDo) {
  std::string text = writeBvh(extractClip(sample().motion, 0, 300, false));
  // In every frame line: a vertical tab and a form feed around the root's values.
  const std::size_t frames = text.find("Frame Time:");
  for (std::size_t at = text.find('\n', frames) + 1; at < text.size(); at = text.find('\n', at) + 1) {
    const std::size_t first = text.find(' ', at), second = text.find(' ', first + 1);
    text.replace(second, 1, "\t\v\f");
    text.replace(first, 1, "\v");
  }
  const Motion take = parseBvh(text, "take.bvh");
  const std::string clipText = cutSourceText(take, text, 100, 250, /*inPlace=*/true);
  const Motion clip = parseBvh(clipText, "clip.bvh");
  expectPlacedInOwnFormat(take, text, clipText, clip, 100, 1e-5 * restHeight(take));
}

TEST(CutSourceText, InPlaceFindsAnAmcRootNamedBeforeAVerticalTab) {
  MOTIONSEG_REQUIRE_DATA();
  const std::string& asfPath = cmu8601().asfPath;
  const std::string& asfText = cmu8601().asfText;
  std::string text = cmu8601().text;
  for (std::size_t at = text.find("\nroot "); at != std::string::npos; at = text.find("\nroot ", at))
    text[at + 5] = '\v';
  const Motion take = loadMotion(text, "take.amc", asfText, asfPath);
  const std::string clipText = cutSourceText(take, text, 100, 400, /*inPlace=*/true);
  const Motion clip = loadMotion(clipText, "clip.amc", asfText, asfPath);
  expectPlacedInOwnFormat(take, text, clipText, clip, 100, 1e-4 * restHeight(take));
}

TEST(CutSourceText, InPlaceNeedsARootItCanTurnAndMove) {
  const std::string text =
      "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0083333\n0 0 0\n1 2 3\n";
  const Motion take = parseBvh(text, "rotations-only.bvh");
  EXPECT_EQ(cutSourceText(take, text, 0, 2, false), text);
  try {
    cutSourceText(take, text, 0, 2, true);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotations-only.bvh:0: the root's channels cannot turn and move it"),
              std::string::npos)
        << e.what();
  }
}

TEST(ClipExtension, AmcOnlyWhenTheFormatIsKept) {
  Motion amc;
  amc.format = "asf/amc";
  Motion bvh;
  bvh.format = "bvh";
  EXPECT_EQ(clipExtension(amc, true), ".amc");
  EXPECT_EQ(clipExtension(amc, false), ".bvh");
  EXPECT_EQ(clipExtension(bvh, true), ".bvh");
  EXPECT_EQ(clipFileName("86_01.amc", 0, 3, "walk", ".amc"), "86_01_01_walk.amc");
}

// ---- the command ----

using Output = test::CliOutput;

const fs::path& scratch() { return test::scratchFolder(); }

Output run(const std::string& arguments) { return test::runCli(arguments); }

// The sample and its truth on disk, once per process.
fs::path sampleOnDisk(const char* name) {
  const fs::path bvh = scratch() / "take.bvh", csv = scratch() / "take.csv";
  if (!fs::exists(bvh)) {
    const std::string bvhText = writeBvh(sample().motion), csvText = writeLabelsCsv(sample().truth);
    FILE* file = std::fopen(bvh.c_str(), "wb");
    std::fwrite(bvhText.data(), 1, bvhText.size(), file);
    std::fclose(file);
    file = std::fopen(csv.c_str(), "wb");
    std::fwrite(csvText.data(), 1, csvText.size(), file);
    std::fclose(file);
  }
  return std::string(name) == "csv" ? csv : bvh;
}

TEST(ClipsCommand, CutsAtTheGivenLabelsAndNamesClipsAfterThem) {
  const fs::path out = scratch() / "by_labels";
  const Output o = run("clips '" + sampleOnDisk("bvh").string() + "' --labels '" + sampleOnDisk("csv").string() +
                       "' --out '" + out.string() + "' --in-place");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json doc = nlohmann::json::parse(o.out);
  const auto& truth = sample().truth;
  ASSERT_EQ(doc["clips"].size(), truth.size());
  EXPECT_TRUE(doc["in_place"].get<bool>());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& clip = doc["clips"][i];
    EXPECT_EQ(clip["start"], truth[i].start);
    EXPECT_EQ(clip["end"], truth[i].end);
    EXPECT_EQ(clip["label"], truth[i].label);
    const fs::path file = clip["file"].get<std::string>();
    EXPECT_EQ(file.filename().string(), clipFileName("take.bvh", int(i), int(truth.size()), truth[i].label, ".bvh"));
    EXPECT_EQ(loadMotionFiles(file.string()).frameCount, truth[i].end - truth[i].start);
  }
}

TEST(ClipsCommand, WithoutLabelsCutsTheSegmentation) {
  const fs::path out = scratch() / "segmented";
  const Output o = run("clips '" + sampleOnDisk("bvh").string() + "' --out '" + out.string() + "' --clusters 3");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json doc = nlohmann::json::parse(o.out);
  ASSERT_GE(doc["clips"].size(), 3u);
  int next = 0;
  for (const auto& clip : doc["clips"]) {
    EXPECT_EQ(clip["start"], next);
    next = clip["end"];
    EXPECT_EQ(clip["label"].get<std::string>().rfind("cluster", 0), 0u);
    EXPECT_TRUE(fs::exists(clip["file"].get<std::string>()));
  }
  EXPECT_EQ(next, sample().motion.frameCount);
}

TEST(ClipsCommand, KeepFormatCopiesTheTakesLinesAndTheAsf) {
  MOTIONSEG_REQUIRE_DATA();
  const std::string asfPath = test::dataPath("cmu86_zhou_aca/86.asf");
  const std::string amcPath = test::dataPath("cmu86_zhou_aca/86_09.amc");
  const fs::path out = scratch() / "keep_format";
  const fs::path labels = scratch() / "86_09-three.csv";
  FILE* file = std::fopen(labels.c_str(), "wb");
  std::fputs("start_frame,end_frame,label\n1,1020,walk\n1021,2160,look around\n2161,4794,clap\n", file);
  std::fclose(file);
  const Output o = run("clips '" + amcPath + "' --asf '" + asfPath + "' --labels '" + labels.string() + "' --out '" +
                       out.string() + "' --keep-format");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json doc = nlohmann::json::parse(o.out);
  EXPECT_TRUE(doc["keep_format"].get<bool>());
  EXPECT_EQ(doc["asf"], (out / "86.asf").string());
  EXPECT_EQ(readFile((out / "86.asf").string()), readFile(asfPath));
  ASSERT_EQ(doc["clips"].size(), 3u);
  EXPECT_EQ(fs::path(doc["clips"][1]["file"].get<std::string>()).filename(), "86_09_02_look_around.amc");
  const Motion take = loadMotionFiles(amcPath, asfPath);
  for (const auto& clip : doc["clips"]) {
    const Motion back = loadMotionFiles(clip["file"].get<std::string>(), (out / "86.asf").string());
    ASSERT_EQ(back.frameCount, clip["end"].get<int>() - clip["start"].get<int>());
    expectSameFrames(back, take, clip["start"].get<int>());
  }
}

TEST(ClipsCommand, ExplainsBadArguments) {
  const std::string take = "'" + sampleOnDisk("bvh").string() + "'";
  Output o = run("clips " + take);
  EXPECT_EQ(o.exit, 2);
  EXPECT_EQ(o.err, "arguments:0: missing --out\n");
  o = run("clips " + take + " --out '" + (scratch() / "x").string() + "' --labels '" + sampleOnDisk("csv").string() +
          "' --k 3");
  EXPECT_EQ(o.exit, 2);
  EXPECT_NE(o.err.find("segmentation options do not apply"), std::string::npos) << o.err;
  const fs::path shortCsv = scratch() / "clips-short.csv";
  FILE* file = std::fopen(shortCsv.c_str(), "wb");
  std::fputs("start_frame,end_frame,label\n1,100,a\n", file);
  std::fclose(file);
  o = run("clips " + take + " --out '" + (scratch() / "x").string() + "' --labels '" + shortCsv.string() + "'");
  EXPECT_EQ(o.exit, 2);
  EXPECT_NE(o.err.find("clips-short.csv:2: the labels cover frames 1..100 but"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace motionseg
