// Loading motion files. Each loader takes the whole file text (any bytes; CRLF, tabs and
// Latin-1 comments are accepted) and the file name used in error messages.
// All throw InputError("file:line: what was expected") on bad input.
#pragma once
#include <string>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "motionseg/motion.h"

namespace motionseg {

// BVH. Channels in any order per joint; position channels replace the joint's OFFSET
// (as three.js's BVHLoader does); rotations compose in channel order (R = R1 * R2 * R3).
// Several ROOTs are refused.
// Also: angles in the file are degrees; a joint's tip is its first child's OFFSET, else its
// End Site; fps = 1 / Frame Time, snapped to the nearest integer when within 1e-4 relative
// (".0083333" gives 120); one frame per line, exactly as many values as channels.
Motion parseBvh(std::string_view text, const std::string& fileName);

// ASF skeleton, kept opaque so several AMC files can share one parse.
struct AsfSkeleton;
struct AsfHandle {
  std::shared_ptr<const AsfSkeleton> skeleton;
};
// Acclaim conventions: a bone's local rotation is C * M * C^-1 (C from `axis`, its order naming
// the axis applied first; M from the AMC values in `dof` order, first listed applied first);
// Joint::tip = unit direction * length, Joint::offset = the parent bone's tip (0 for the
// root's children); root translation = `position` + TX TY TZ. Joints: "root" then the bones
// depth-first in :hierarchy order. AMC frames must be numbered 1, 2, 3, ...; a bone missing
// from a frame is at rest (all its dof values 0); an unknown bone is an error; the `l` (length)
// dof is read and ignored. fps is 120 (CMU/HDM05) unless a "# Sampling rate: N" comment says
// otherwise. Names that are not valid UTF-8 are read as Latin-1 (also in BVH).
AsfHandle parseAsf(std::string_view text, const std::string& fileName);
Motion parseAmc(const AsfHandle& asf, std::string_view text, const std::string& fileName);

// What a file is, decided here for the CLI, the module and the studio alike.
enum class FileKind { Bvh, Asf, Amc, Labels, Unknown };
// By its name: the extension, any case (.bvh, .asf, .amc; .csv, .json and .txt are labels).
FileKind fileKindByName(std::string_view fileName);
// By its name, else, for a motion file whose name does not tell, by its first bytes: "HIERARCHY"
// is a BVH, an ASF section keyword (:root, :bonedata, :hierarchy) an ASF.
FileKind fileKindOf(std::string_view fileName, std::string_view text);
// "bvh", "asf", "amc", "labels", "unknown".
const char* fileKindName(FileKind kind);
// Each kind but Unknown with its extensions (no dot), for planning a drop before reading it.
std::vector<std::pair<FileKind, std::vector<std::string>>> fileKindExtensions();

// Chooses the parser from the name or content ("HIERARCHY" -> BVH; otherwise AMC needing asf).
Motion loadMotion(std::string_view text, const std::string& fileName,
                  std::string_view asfText = {}, const std::string& asfName = {});

// Reads a whole file with the size limit of error.h; throws InputError(path, 0, ...).
std::string readFile(const std::string& path);

// Reads motionPath (and asfPath unless empty) and calls loadMotion: what every CLI command
// that takes "MOTION [--asf ASF]" does. Messages name the paths as given.
Motion loadMotionFiles(const std::string& motionPath, const std::string& asfPath = {});

// BVH writer (synth, clips, bench --export): ZYX rotation channels in degrees, plus position
// channels on the root and on any joint that leaves its rest offset; four decimals, the same
// bytes on every platform. Throws InputError when the motion cannot be BVH (names, hierarchy).
std::string writeBvh(const Motion& motion);

}  // namespace motionseg
