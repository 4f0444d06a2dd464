// JSON documents about a motion, printed by the CLI (native and Node) and returned by the WASM
// module: one implementation, so both print the same bytes for the same input.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "motionseg/model/motion.h"
#include "motionseg/synth/synth.h"

namespace motionseg {

// {format, frames, fps, joints:[{name,parent}], keyJoints:{paperName: jointName}}
nlohmann::json infoJson(const Motion& motion);
// {frame, joints:[{name, position:[x,y,z]}]}: world joint origins, file units
nlohmann::json positionsJson(const Motion& motion, int frame);

// What `motionseg synth` prints: {bvh, labels, seed, frames, fps, joints, segments, behaviours}
// (bvh and labels: the names the two files were written under).
nlohmann::json synthSummaryJson(const SynthSample& sample, uint64_t seed, const std::string& bvhName,
                                const std::string& labelsName);

}  // namespace motionseg
