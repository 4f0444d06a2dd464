// The segmentation documents of report.h: parameters in and out, `segment` and `eval` output.
// The native CLI and the Node CLI (through WASM) both print these, so they exist only here.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "motionseg/error.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"

namespace motionseg {
namespace {

nlohmann::json segmentsJson(const std::vector<Segment>& segments) {
  nlohmann::json out = nlohmann::json::array();
  for (const Segment& s : segments) out.push_back({{"start", s.start}, {"end", s.end}, {"cluster", s.cluster}});
  return out;
}

}  // namespace

nlohmann::json segmentationJson(const SegmentationResult& result, double parseMs) {
  nlohmann::json decisions = nlohmann::json::array();
  for (const auto& d : result.cutDecisions)
    decisions.push_back(
        {{"cut", d.cut}, {"aca", d.aca}, {"frames", d.frames}, {"to_before", d.toBefore}, {"to_after", d.toAfter}});
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& segments : result.acaTrace) trace.push_back(segmentsJson(segments));
  return {{"frames", result.frames},
          {"fps", result.fps},
          {"k", result.k},
          {"segments", segmentsJson(result.segments)},
          {"splices", result.splices},
          {"time_scale", {{"seconds", result.timeScale}, {"calm_change", result.calmChange}}},
          {"rest", {{"joined", result.restJoined}, {"min_recurrence", result.minRestRecurrence}}},
          {"initial",
           {{"k", result.initialK},
            {"windows", result.initialWindows},
            {"segments", segmentsJson(result.initialSegments)}}},
          {"finer", segmentsJson(result.finerSegments)},
          {"aca", {{"segments", segmentsJson(result.acaSegments)}, {"trace", trace}}},
          {"cut_decisions", decisions},
          {"params", paramsToJson(result.params)},
          {"reduced_frames", result.reducedStart.size()},
          {"energy", result.energy},
          {"timings_ms", timingsJson(result, parseMs)}};
}

nlohmann::json timingsJson(const SegmentationResult& result, double parseMs) {
  // total: loading the file plus the whole pipeline.
  return {{"parse", parseMs},
          {"features", result.timings.features},
          {"cfsfdp", result.timings.cfsfdp},
          {"aca", result.timings.aca},
          {"total", parseMs + result.timings.total}};
}

nlohmann::json scoresJson(const Scores& s) {
  nlohmann::json reported = nlohmann::json::array(), windows = nlohmann::json::array();
  for (std::size_t i = 0; i < s.cutFrames.size(); ++i)
    reported.push_back({{"frame", s.cutFrames[i]}, {"match", i < s.cutMatch.size() ? s.cutMatch[i] : -1}});
  for (const CutWindow& w : s.trueCutWindows) windows.push_back({{"frame", w.frame}, {"lo", w.lo}, {"hi", w.hi}});
  return {{"accuracy", s.accuracy},
          {"tolerant_accuracy", s.tolerantAccuracy},
          {"precision", s.precision},
          {"recall", s.recall},
          {"k", s.k},
          {"k_true", s.kTrue},
          {"cuts", s.cuts},
          {"true_cuts", s.trueCuts},
          {"correct_cuts", s.correctCuts},
          {"cluster_to_label", s.clusterToLabel},
          {"labels", s.labels},
          {"reported_cuts", reported},
          {"true_cut_windows", windows},
          {"true_cut_offsets", s.trueCutOffsets},
          {"median_cut_error_s", s.medianCutError >= 0 ? nlohmann::json(s.medianCutError) : nlohmann::json()}};
}

nlohmann::json evaluationJson(const Scores& final, const Scores& initial) {
  nlohmann::json out = scoresJson(final);
  out["initial"] = scoresJson(initial);
  return out;
}

}  // namespace motionseg
