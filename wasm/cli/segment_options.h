// Shared by `segment`, `eval`, `clips` and `bench`: parameters from flags, the progress bar,
// and loading plus segmenting the MOTION argument.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "args.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/motion.h"
#include "motionseg/segmentation/pipeline.h"

namespace motionseg::cli {

// Every flag except the non-parameter ones (asf, labels, progress, help, and the command's own
// `commandFlags`) becomes a key of the parameter JSON with its string value, so that
// paramsFromJson is the only place that checks them — the Node CLI does the same.
nlohmann::json paramsJsonFromFlags(const Args& args, const std::vector<std::string>& commandFlags = {});

// The flags a command that segments accepts: its own, every parameter's, method and without
// (for requireKnownFlags).
std::vector<std::string> segmentingFlags(std::vector<std::string> commandFlags);

// A progress bar on stderr ("aca      [##########----------]  50%"), redrawn in place when the
// stage or the whole percentage changes; the returned function is empty when !enabled.
ProgressFn progressBar(bool enabled);
// Ends the bar's line (when one was drawn).
void finishProgressBar(bool enabled);

struct SegmentedMotion {
  Motion motion;
  SegmentationResult result;
  double parseMs = 0;  // load time
};

// Reads MOTION and (when not empty) its ASF and loads them: loadMotionFiles, or a command's own
// loader that keeps the text it read.
using MotionLoader = std::function<Motion(const std::string& motionPath, const std::string& asfPath)>;

// Loads MOTION (--asf) with `load` and segments it with the parameters of the flags (checked
// before the load, so a typo fails at once), drawing the progress bar with --progress.
SegmentedMotion loadAndSegment(const Args& args, const char* command, const std::vector<std::string>& commandFlags = {},
                               const MotionLoader& load = loadMotionFiles);

}  // namespace motionseg::cli
