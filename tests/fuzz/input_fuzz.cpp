// libFuzzer target for everything that reads a user's file, and for what is made from it.
// Built by scripts/fuzz.sh (clang, ASan + UBSan) for open-ended runs; its seeds and fixed
// damage to them also run through it in every `npm test` (tests/native/fuzz_target_test.cpp).
//
// The first byte of an input picks what the rest is: 0 BVH, 1 AMC for tests/native/fixtures/
// tiny.asf, 2 ASF, 3 labels CSV, 4 AMC for fixtures/limbs.asf (the 12 key joints, so its clips can
// be placed in place and it can be segmented), 5 any motion (loadMotion guesses). Besides "an
// InputError or a result, nothing else", every accepted motion must keep these promises:
// - each clip cut in its own format (clips.h cutSourceText) reads back with the clip's frame
//   count and exactly the take's poses, and placed in place, extractClip's poses;
// - writeBvh's text reads back with the same frames;
// - a short motion whose key joints resolve segments into segments that cover every frame in
//   order, with a finite energy that never rises.
// Accepted labels are stretches in frame order, none empty or overlapping, that score (evaluate)
// against a take of their length in two segments, every score a share.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>

#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/pipeline.h"

using namespace motionseg;

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "broken promise: %s: %s\n", what, detail.c_str());
  std::abort();
}

AsfHandle readFixtureAsf(const char* name) {
  const std::string path =
      (std::filesystem::path(__FILE__).parent_path() / "../native/fixtures" / name).lexically_normal().string();
  return parseAsf(readFile(path), path);
}

const AsfHandle& tinyAsf() {
  static const AsfHandle asf = readFixtureAsf("tiny.asf");
  return asf;
}

const AsfHandle& limbsAsf() {
  static const AsfHandle asf = readFixtureAsf("limbs.asf");
  return asf;
}

// asf: the skeleton an AMC take was read with (unused for BVH).
Motion reparse(const Motion& take, const std::string& text, const AsfHandle& asf, const char* what) {
  try {
    return take.format == "bvh" ? parseBvh(text, "clip.bvh") : parseAmc(asf, text, "clip.amc");
  } catch (const InputError& e) {
    broken(what, std::string("does not read back: ") + e.what());
  }
}

// Tolerances: exact for text copied as written; for in-place values, six printed decimals.
void expectSamePoses(const Motion& got, const Motion& want, double angleTolerance, double positionTolerance,
                     const char* what) {
  if (got.frameCount != want.frameCount || got.jointCount() != want.jointCount())
    broken(what, std::to_string(got.frameCount) + " frames read back, " + std::to_string(want.frameCount) + " cut");
  for (int f = 0; f < got.frameCount; ++f)
    for (int j = 0; j < got.jointCount(); ++j) {
      const double angle = got.rotation(f, j).angularDistance(want.rotation(f, j));
      const double shift =
          (got.translation(f, j) - want.translation(f, j)).norm() / (1 + want.translation(f, j).norm());
      if (!(angle <= angleTolerance) || !(shift <= positionTolerance))
        broken(what, "frame " + std::to_string(f) + " joint " + std::to_string(j) + ": angle " + std::to_string(angle) +
                         ", position " + std::to_string(shift));
    }
}

void checkClips(const Motion& take, const std::string& text, const AsfHandle& asf) {
  const int n = take.frameCount;
  const int ranges[][2] = {{0, n}, {n / 3, n / 3 + 1}, {n / 2, n}};
  for (const auto& range : ranges)
    for (bool inPlace : {false, true}) {
      std::string clip;
      try {
        clip = cutSourceText(take, text, range[0], range[1], inPlace);
      } catch (const InputError&) {
        continue;  // a root it cannot place in place
      }
      const Motion back = reparse(take, clip, asf, "clip in its own format");
      Motion want;
      try {
        want = extractClip(take, range[0], range[1], inPlace);
      } catch (const InputError& e) {
        broken("extractClip refuses a range cutSourceText took", e.what());
      }
      expectSamePoses(back, want, inPlace ? 1e-4 : 0, inPlace ? 1e-5 : 0, "clip in its own format");
    }
}

void checkBvhWriter(const Motion& take) {
  std::string bvh;
  try {
    bvh = writeBvh(take);
  } catch (const InputError&) {
    return;  // names or a hierarchy BVH cannot hold
  }
  Motion back;
  try {
    back = parseBvh(bvh, "written.bvh");
  } catch (const InputError& e) {
    broken("writeBvh", std::string("does not read back: ") + e.what());
  }
  if (back.frameCount != take.frameCount) broken("writeBvh", "frame count changed");
}

void checkLabels(const std::vector<TruthSegment>& truth) {
  int next = 0;
  for (const TruthSegment& stretch : truth) {
    if (stretch.start < next || stretch.end <= stretch.start || stretch.end > kMaxFrames)
      broken("parseLabelsCsv", "stretch " + std::to_string(stretch.start) + ".." + std::to_string(stretch.end) +
                                   " after " + std::to_string(next));
    next = stretch.end;
  }
  const int frames = truth.back().end;
  const std::vector<Segment> halves =
      frames > 1 ? std::vector<Segment>{{0, frames / 2, 0}, {frames / 2, frames, 1}} : std::vector<Segment>{{0, 1, 0}};
  Scores scores;
  try {
    scores = evaluate(halves, truth, frames, 120);
  } catch (const std::exception& e) {
    broken("evaluate", std::string("refuses parsed labels: ") + e.what());
  }
  for (double share : {scores.accuracy, scores.precision, scores.recall, scores.tolerantAccuracy})
    if (!(share >= 0 && share <= 1)) broken("evaluate", "a score outside 0..1: " + std::to_string(share));
}

void checkSegmentation(const Motion& take) {
  if (take.frameCount > 2000) return;  // keeps the fuzzer fast; size limits are tested apart
  try {
    resolveKeyJoints(take);
  } catch (const InputError&) {
    return;
  }
  // The automatic k, a forced k so that a short motion still gets ACA's search across clusters,
  // and the paper as published (its own CFSFDP input and Eq. 7).
  for (const auto& [additions, clusters] : {std::pair{Additions{}, 0}, {Additions{}, 3}, {Additions::none(), 0}}) {
    SegmentationParams params;
    params.additions = additions;
    params.clusters = clusters;
    SegmentationResult result;
    try {
      result = segmentMotion(take, params);
    } catch (const InputError&) {
      return;
    }
    int next = 0;
    for (const Segment& segment : result.segments) {
      if (segment.start != next || segment.end <= segment.start || segment.cluster < 0 || segment.cluster >= result.k)
        broken("segmentMotion", "segments do not cover the frames in order");
      next = segment.end;
    }
    if (next != take.frameCount) broken("segmentMotion", "segments end at " + std::to_string(next));
    for (std::size_t i = 0; i < result.energy.size(); ++i) {
      if (!std::isfinite(result.energy[i])) broken("segmentMotion", "energy not finite");
      if (i > 0 && result.energy[i] > result.energy[i - 1] * (1 + 1e-9) + 1e-12) broken("segmentMotion", "energy rose");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int kind = data[0] % 6;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (kind) {
      case 2:
        parseAsf(text, "fuzz.asf");
        return 0;
      case 3:
        checkLabels(parseLabelsCsv(text, "fuzz.csv"));
        return 0;
      default:
        break;
    }
    const AsfHandle& asf = kind == 4 ? limbsAsf() : tinyAsf();
    const Motion take = kind == 0                ? parseBvh(text, "fuzz.bvh")
                        : kind == 1 || kind == 4 ? parseAmc(asf, text, "fuzz.amc")
                                                 : loadMotion(text, "fuzz");
    if (take.format == "bvh" || kind == 1 || kind == 4) checkClips(take, text, asf);
    checkBvhWriter(take);
    checkSegmentation(take);
  } catch (const InputError&) {
  }
  return 0;
}
