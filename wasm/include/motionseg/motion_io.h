// Loading motion files. Each loader takes the whole file text (any bytes; CRLF, tabs and
// Latin-1 comments are accepted) and the file name used in error messages.
// All throw InputError("file:line: what was expected") on bad input.
#pragma once
#include <string>
#include <string_view>
#include <memory>

#include "motionseg/motion.h"

namespace motionseg {

// BVH. Channels in any order per joint; position channels replace the joint's OFFSET
// (as three.js's BVHLoader does); rotations compose in channel order (R = R1 * R2 * R3).
// Several ROOTs are refused.
Motion parseBvh(std::string_view text, const std::string& fileName);

// ASF skeleton, kept opaque so several AMC files can share one parse.
struct AsfSkeleton;
struct AsfHandle {
  std::shared_ptr<const AsfSkeleton> skeleton;
};
AsfHandle parseAsf(std::string_view text, const std::string& fileName);
Motion parseAmc(const AsfHandle& asf, std::string_view text, const std::string& fileName);

// Chooses the parser from the name or content ("HIERARCHY" -> BVH; otherwise AMC needing asf).
Motion loadMotion(std::string_view text, const std::string& fileName,
                  std::string_view asfText = {}, const std::string& asfName = {});

// Reads a whole file with the size limit of error.h; throws InputError(path, 0, ...).
std::string readFile(const std::string& path);

// Reads motionPath (and asfPath unless empty) and calls loadMotion: what every CLI command
// that takes "MOTION [--asf ASF]" does. Messages name the paths as given.
Motion loadMotionFiles(const std::string& motionPath, const std::string& asfPath = {});

// BVH writer (used by synth): writes motion with ZYX rotation channels, 6 on the root.
std::string writeBvh(const Motion& motion);

}  // namespace motionseg
