// Loading motion files: what a file is, the loader for it, and reading files. The loaders
// (bvh.h, asf_amc.h) take the whole file text (any bytes; CRLF, tabs and Latin-1 comments are
// accepted) and the file name used in error messages; all throw InputError("file:line: what was
// expected") on bad input.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motionseg/model/motion.h"

namespace motionseg {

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
Motion loadMotion(std::string_view text, const std::string& fileName, std::string_view asfText = {},
                  const std::string& asfName = {});

// Reads a whole file, a pipe, or standard input for "-", with the size limit of error.h;
// refuses folders and devices. Throws InputError(path, 0, ...). Opening a pipe with no writer
// waits for one, as with cat.
std::string readFile(const std::string& path);

// Reads motionPath (and asfPath unless empty) and calls loadMotion: what every CLI command
// that takes "MOTION [--asf ASF]" does. Messages name the paths as given.
Motion loadMotionFiles(const std::string& motionPath, const std::string& asfPath = {});

}  // namespace motionseg
