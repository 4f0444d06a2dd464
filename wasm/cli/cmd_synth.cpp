// `motionseg synth --out FILE.bvh --labels FILE.csv [--seed N] [--frames N]`: writes the
// built-in synthetic sample and its ground truth, then a one-line JSON summary on stdout.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "args.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/synth/synth.h"

namespace motionseg::cli {

namespace {

const char* kSynthUsage =
    "usage: motionseg synth --out FILE.bvh --labels FILE.csv [--seed N] [--frames N]\n"
    "  --seed N     any integer 0..18446744073709551615 (default 1); the same seed gives\n"
    "               the same bytes on every platform\n"
    "  --frames N   length at 120 fps, 1200..36000 (default 3600 = 30 s)\n";

}  // namespace

int commandSynth(const Args& args) {
  if (args.has("help")) {
    std::fputs(kSynthUsage, stdout);
    return 0;
  }
  requireKnownFlags(args, "synth", {"out", "labels", "seed", "frames"});
  if (!args.positional.empty())
    throw InputError("arguments", 0, "synth takes no MOTION file, got '" + args.positional[0] + "'");

  const std::string bvhPath = args.require("out");
  const std::string labelsPath = args.require("labels");
  if (bvhPath == labelsPath)
    throw InputError("arguments", 0, "--out and --labels name the same file '" + bvhPath + "'");
  SynthOptions options;
  if (args.has("seed")) options.seed = parseSeed(args.get("seed"), "arguments", "--seed");
  options.frames = args.getInt("frames", 0);
  if (args.has("frames") && (options.frames < kSynthMinFrames || options.frames > kSynthMaxFrames))
    throw InputError("arguments", 0,
                     "--frames must be between " + std::to_string(kSynthMinFrames) + " and " +
                         std::to_string(kSynthMaxFrames) + ", got " + args.get("frames"));

  const SynthSample sample = synthesize(options);
  writeTextFile(bvhPath, writeBvh(sample.motion));
  writeTextFile(labelsPath, writeLabelsCsv(sample.truth));

  printJson(synthSummaryJson(sample, options.seed, bvhPath, labelsPath));
  return 0;
}

}  // namespace motionseg::cli
