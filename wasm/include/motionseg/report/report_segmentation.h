// JSON documents about a segmentation and its scores, printed by the CLI (native and Node) and
// returned by the WASM module: one implementation, so both print the same bytes for the same
// input.
#pragma once
#include <nlohmann/json.hpp>

#include "motionseg/evaluation/metrics.h"
#include "motionseg/segmentation/pipeline.h"

namespace motionseg {

// {frames, fps, k, segments:[{start,end,cluster}], initial:{k, windows:[first frame of each], segments},
//  aca:{segments (before the cut refinement), trace:[segments behind each energy entry]},
//  cut_decisions:[{cut, aca, frames, to_before, to_after}] (what placed each
//  cut; SegmentationResult::CutDecision), params, reduced_frames, energy:[J per iteration],
//  timings_ms:{parse, features, cfsfdp, aca, total}}
// Frames are original, 0-based, end exclusive; total = parse + the whole pipeline.
nlohmann::json segmentationJson(const SegmentationResult& result, double parseMs);
// {parse, features, cfsfdp, aca, total} in milliseconds; total = parseMs + the whole pipeline.
nlohmann::json timingsJson(const SegmentationResult& result, double parseMs);
// {accuracy, precision, recall, k, k_true, cuts, true_cuts, correct_cuts,
//  cluster_to_label:[index into labels or -1, per cluster id], labels:[...],
//  reported_cuts:[{frame, match: index into true_cut_windows or -1}],
//  true_cut_windows:[{frame, lo, hi}] (which cut counted as finding which; metrics.h),
//  true_cut_offsets:[frames from each true cut to the nearest reported cut],
//  median_cut_error_s: median |offset| in seconds, null without reported cuts}
nlohmann::json scoresJson(const Scores& scores);
// scoresJson(final) plus initial: scoresJson(initial) (the CFSFDP segmentation)
nlohmann::json evaluationJson(const Scores& final, const Scores& initial);

}  // namespace motionseg
