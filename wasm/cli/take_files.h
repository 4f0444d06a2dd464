// The takes a command works on, as `batch` and `library build` name them: files and folders, a
// list of paths, or a manifest; each AMC's ASF and each take's labels found by the rules of
// docs/cli.md (cmd_batch.cpp's header says them in full).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "args.h"
#include "motionseg/model/motion.h"

namespace motionseg::cli {

struct TakeFile {
  std::string motion, asf, labels;  // asf, labels: empty when none
  std::string label;                // the whole take's one label (a manifest's "label" column; a
                                    // cut of one action); empty when none
};

// PATH... (files, or folders searched recursively for .bvh and .amc), --list FILE, --manifest
// FILE (CSV motion,asf,labels,label or the bench's JSON), in name order without repeats; ASFs from
// --asf or beside the AMC, labels from --labels-pattern ({stem}). InputError when none.
std::vector<TakeFile> collectTakeFiles(const Args& args, const char* command);

// The labels file a pattern names for a motion: {stem} its file name without the extension,
// relative to its folder ('{stem}_zhou.csv' -> dir/86_01_zhou.csv).
std::string labelsByPattern(const std::string& pattern, const std::string& motion);

// The take's motion loaded (with its ASF); InputError naming the AMC when no ASF was found for it.
Motion loadTakeFile(const TakeFile& take);

// The extension, lower case, with its dot (".amc").
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace motionseg::cli
