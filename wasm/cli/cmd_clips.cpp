// `motionseg clips MOTION [--asf ASF] --out DIR [--labels SEGMENTS.csv] [--in-place] [--keep-format]
//                  [segment options]`:
// cuts the take into one BVH per segment (clips.h), in DIR, named <stem>_<NN>_<label>.bvh, or
// with --keep-format into clips in the take's own format cut from its text (AMC clips get a
// copy of the ASF beside them).
// The segments are the segmentation's (labels "cluster1", "cluster2", ...), or, with --labels,
// the rows of a labels CSV that covers the whole take (as the studio's CSV export does, after
// the user has moved cuts and named clusters). Prints {frames, fps, in_place, clips:[{file,
// start, end, label}], keep_format, asf (the ASF copied, if any)}, frames 0-based with `end`
// exclusive.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "args.h"
#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "segment_options.h"

namespace motionseg::cli {

namespace {

const char* kClipsUsage =
    "usage: motionseg clips MOTION [--asf ASF] --out DIR [--labels SEGMENTS.csv]\n"
    "                       [--in-place] [--keep-format] [segment options]\n"
    "  --out DIR      folder for the clips (created if missing): <stem>_<NN>_<label>.bvh\n"
    "  --labels CSV   cut at these segments (start_frame,end_frame,label, 1-based inclusive,\n"
    "                 covering the take) instead of segmenting; labels name the clips\n"
    "  --in-place     each clip starts at the ground origin facing +Z (root moved and turned\n"
    "                 about the vertical; heights and poses kept)\n"
    "  --keep-format  each clip in the take's own format, its frames' lines copied as written\n"
    "                 (nothing converted or rounded; in place, the root's values rewritten);\n"
    "                 AMC clips get a copy of the ASF in DIR\n"
    "prints {frames, fps, in_place, keep_format, asf, clips:[{file, start, end, label}]}\n"
    "(0-based, end exclusive)\n";

const std::vector<std::string> kClipsFlags = {"out", "in-place", "keep-format"};

struct ClipRange {
  int start, end;
  std::string label;
};

}  // namespace

int commandClips(const Args& args) {
  if (args.has("help")) {
    std::fputs(kClipsUsage, stdout);
    return 0;
  }
  const std::string& motionPath = motionArgument(args, "clips");
  const std::string outDir = args.require("out");
  const bool inPlace = args.has("in-place");
  const bool keepFormat = args.has("keep-format");

  // The take's file and its ASF as read, kept for --keep-format, which cuts from them.
  std::string text, asfText;
  const MotionLoader load = [&](const std::string& path, const std::string& asfPath) {
    std::string motionText = readFile(path), skeletonText = asfPath.empty() ? std::string() : readFile(asfPath);
    Motion loaded = loadMotion(motionText, path, skeletonText, asfPath);
    if (keepFormat) {
      text = std::move(motionText);
      asfText = std::move(skeletonText);
    }
    return loaded;
  };
  Motion motion;
  std::vector<ClipRange> ranges;
  if (args.has("labels")) {
    if (!paramsJsonFromFlags(args, kClipsFlags).empty())
      throw InputError("arguments", 0, "clips --labels cuts at the given segments: segmentation options do not apply");
    const std::string labelsPath = args.require("labels");
    const std::vector<TruthSegment> truth = parseLabelsCsv(readFile(labelsPath), labelsPath);
    motion = load(motionPath, args.get("asf"));
    requireLabelsCoverMotion(truth, labelsPath, motion.frameCount, motionPath);
    for (const TruthSegment& segment : truth) ranges.push_back({segment.start, segment.end, segment.label});
  } else {
    SegmentedMotion run = loadAndSegment(args, "clips", kClipsFlags, load);
    motion = std::move(run.motion);
    for (const Segment& segment : run.result.segments)
      ranges.push_back({segment.start, segment.end, "cluster" + std::to_string(segment.cluster + 1)});
  }

  std::error_code error;
  // Checked here, as the C library's errors for it differ natively and in Node.
  if (std::filesystem::exists(outDir, error) && !std::filesystem::is_directory(outDir, error))
    throw InputError(outDir, 0, "cannot create the folder: a file of that name exists");
  std::filesystem::create_directories(outDir, error);
  if (error) throw InputError(outDir, 0, "cannot create the folder: " + error.message());
  nlohmann::json asf = nullptr;
  if (keepFormat && motion.format == "asf/amc") {
    const std::string copy =
        (std::filesystem::path(outDir) / std::filesystem::path(args.get("asf")).filename()).string();
    writeTextFile(copy, asfText);
    asf = copy;
  }
  const std::string extension = clipExtension(motion, keepFormat);
  nlohmann::json clips = nlohmann::json::array();
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const ClipRange& range = ranges[i];
    const std::string name = clipFileName(motionPath, int(i), int(ranges.size()), range.label, extension);
    const std::string path = (std::filesystem::path(outDir) / name).string();
    writeTextFile(path, keepFormat ? cutSourceText(motion, text, range.start, range.end, inPlace)
                                   : writeBvh(extractClip(motion, range.start, range.end, inPlace)));
    clips.push_back({{"file", path}, {"start", range.start}, {"end", range.end}, {"label", range.label}});
  }
  printJson({{"frames", motion.frameCount},
             {"fps", motion.fps},
             {"in_place", inPlace},
             {"keep_format", keepFormat},
             {"asf", asf},
             {"clips", clips}});
  return 0;
}

}  // namespace motionseg::cli
