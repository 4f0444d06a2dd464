// `motionseg score RESULT.csv --labels TRUTH.csv [--fps 120]`: scores a segmentation made
// elsewhere (another tool's, or the studio's CSV export after editing) against a ground truth
// with the metrics of `eval` (metrics.h), without loading or segmenting any motion. Both files
// are labels CSVs (start_frame,end_frame,label, 1-based inclusive) covering the same frames;
// RESULT's labels are its clusters. --fps sets the +-0.5 s tolerance for cuts without a
// transition range. Prints eval's keys for the one segmentation plus result_labels (the label
// of each cluster id).
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "args.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"

namespace motionseg::cli {

namespace {

const char* kScoreUsage =
    "usage: motionseg score RESULT.csv --labels TRUTH.csv [--fps 120]\n"
    "  RESULT.csv   the segmentation to score: start_frame,end_frame,label (1-based inclusive);\n"
    "               its labels are its clusters\n"
    "  --labels     the ground truth, the same format (end_boundary_lo/hi columns allowed)\n"
    "  --fps        frame rate, for the +-0.5 s tolerance of cuts without a range (default 120)\n"
    "prints {accuracy, precision, recall, k, k_true, cuts, true_cuts, correct_cuts,\n"
    "        cluster_to_label, labels, result_labels}\n";

}  // namespace

int commandScore(const Args& args) {
  if (args.has("help")) {
    std::fputs(kScoreUsage, stdout);
    return 0;
  }
  requireKnownFlags(args, "score", {"labels", "fps"});
  const std::string& resultPath = motionArgument(args, "score");
  const std::string truthPath = args.require("labels");
  const double fps = args.getDouble("fps", 120.0);
  if (!(fps > 0) || fps > 100000)
    throw InputError("arguments", 0, "--fps must be a positive frame rate, got " + args.get("fps"));

  const std::vector<TruthSegment> resultRows = parseLabelsCsv(readFile(resultPath), resultPath);
  const std::vector<TruthSegment> truth = parseLabelsCsv(readFile(truthPath), truthPath);
  // The segmentation labels every frame; its end is the take's.
  if (!labelsEveryFrame(resultRows))
    throw InputError(resultPath, 0, "the segments must cover every frame from 1 on, without gaps or overlaps");
  const int frames = resultRows.back().end;
  requireLabelsCoverMotion(truth, truthPath, frames, resultPath);
  std::vector<std::string> resultLabels;
  const std::vector<Segment> result = segmentsFromLabels(resultRows, &resultLabels);
  nlohmann::json document = scoresJson(evaluate(result, truth, frames, fps));
  document["result_labels"] = resultLabels;
  printJson(document);
  return 0;
}

}  // namespace motionseg::cli
