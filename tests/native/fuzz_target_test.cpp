// The fuzz target's promises (tests/fuzz/input_fuzz.cpp) on every run of the suite, without
// libFuzzer: the seeds that scripts/fuzz.sh starts from, and fixed damage to each, go through
// LLVMFuzzerTestOneInput, which aborts the test run when a promise breaks (a clip that does not
// read back as cut, a BVH that does not read back, segments that miss frames, a rising energy).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "motionseg/clips/clips.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/synth/synth.h"

#include "byte_damage.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using namespace motionseg;

// The target's first byte says what follows (see input_fuzz.cpp).
enum Kind : char { kBvh = 0, kTinyAmc = 1, kAsf = 2, kCsv = 3, kLimbsAmc = 4 };

void run(Kind kind, const std::string& text) {
  const std::string input = std::string(1, kind) + text;
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

std::string fixture(const std::string& name) {
  return readFile((std::filesystem::path(__FILE__).parent_path() / "fixtures" / name).string());
}

void runWithDamage(Kind kind, const std::string& text, int trials) {
  run(kind, text);
  test::ByteDamage damage(0x2545F4914F6CDD1Dull + std::uint64_t(kind));
  for (int trial = 0; trial < trials; ++trial) run(kind, damage.damaged(text));
}

}  // namespace

TEST(FuzzTarget, FixturesAndTheirDamageKeepEveryPromise) {
  runWithDamage(kBvh, fixture("tiny_arm.bvh"), 500);
  runWithDamage(kBvh, fixture("bad_values.bvh"), 200);
  runWithDamage(kTinyAmc, fixture("tiny.amc"), 500);
  runWithDamage(kLimbsAmc, fixture("limbs.amc"), 300);
  runWithDamage(kAsf, fixture("tiny.asf"), 200);
  runWithDamage(kCsv, "start_frame,end_frame,label\n1,10,walk\n11,20,\"jump, high\"\n", 200);
}

TEST(FuzzTarget, AShortSyntheticTakeAndItsDamageKeepEveryPromise) {
  // The 200-frame seed of scripts/fuzz.sh: long enough for ACA to search across clusters.
  SynthOptions options;
  options.frames = kSynthMinFrames;
  const std::string bvh = writeBvh(extractClip(synthesize(options).motion, 0, 200, false));
  runWithDamage(kBvh, bvh, 100);
  // The same frames 0.4 s apart: an 80 s take, which is segmented in linked windows.
  Motion slow = parseBvh(bvh, "synth_200_slow.bvh");
  slow.fps = 2.5;
  const std::string slowBvh = writeBvh(slow);
  ASSERT_NE(slowBvh.find("Frame Time: 0.4"), std::string::npos);
  runWithDamage(kBvh, slowBvh, 50);
}
