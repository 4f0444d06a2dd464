// JSON documents printed by the CLI (native and Node) and returned by the WASM module.
// One implementation, so both print the same bytes for the same input.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "motionseg/metrics.h"
#include "motionseg/motion.h"
#include "motionseg/pipeline.h"

namespace motionseg {

// {format, frames, fps, joints:[{name,parent}], keyJoints:{paperName: jointName}}
nlohmann::json infoJson(const Motion& motion);
// {frame, joints:[{name, position:[x,y,z]}]}: world joint origins, file units
nlohmann::json positionsJson(const Motion& motion, int frame);

// Reads parameters (the keys of SegmentationParams) from JSON; throws InputError("parameters",
// 0, ...) on an unknown key or an out-of-range value.
SegmentationParams paramsFromJson(const nlohmann::json& json);
nlohmann::json paramsToJson(const SegmentationParams& params);

// {frames, fps, k, segments:[{start,end,cluster}], initial:{k, segments}, params, timings_ms}
nlohmann::json segmentationJson(const SegmentationResult& result, double parseMs);
// {accuracy, precision, recall, k, k_true, ..., initial:{...}}
nlohmann::json evaluationJson(const Scores& final, const Scores& initial);

}  // namespace motionseg
