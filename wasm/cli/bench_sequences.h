// The bench's sequences as its manifest names them (bench/manifest.json, bench/README.md): a
// file and its labels, a join of HDM05 cuts, whole takes played one after another, the
// synthetic sample, any of them at another tempo. Shared by the segmentation bench
// (cmd_bench.cpp) and the behaviour library's (bench_library.cpp).
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motionseg/evaluation/labels.h"
#include "motionseg/model/motion.h"

namespace motionseg::cli {

struct Sequence {
  Motion motion;
  std::vector<TruthSegment> truth;
};

// One manifest entry loaded (data: the data folder; where: the entry, for messages); parseMs
// receives how long it took.
Sequence loadSequence(const nlohmann::json& entry, const std::filesystem::path& data, const std::string& where,
                      double& parseMs);

// object[key] as a string; InputError(where, 0, ...) when it is not one.
std::string requireString(const nlohmann::json& object, const char* key, const std::string& where);

// Cut file name -> its row of a cuts_labels.csv (file,actor,label,frames,start_frame,end_frame).
struct CutInfo {
  std::string actor, label;
  int start = 0, end = 0;  // 1-based, inclusive
};
void readCutsCsv(const std::string& csvPath, std::map<std::string, CutInfo>& cuts);

}  // namespace motionseg::cli
