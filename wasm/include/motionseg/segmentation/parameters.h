// The segmentation's parameters, described once: the CLI's flags and their help, the parameters
// JSON (paramsFromJson, paramsToJson), the module's description of them and the studio's form
// all come from the tables here. A parameter is a field of SegmentationParams (pipeline.h) and
// a row of parameterInfo(); an addition is a field of Additions and a row of additionInfo().
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motionseg/segmentation/pipeline.h"

namespace motionseg {

struct ParameterInfo {
  const char* name;    // the CLI flag and the JSON key
  const char* label;   // the studio's field label
  const char* help;    // one line
  const char* detail;  // the longer explanation
  // The range the pipeline accepts, not what is sensible: the help says that. Time and memory
  // stay bounded (nmax sizes n x nmax buffers; a take too long for its nmax is refused,
  // pipeline.cpp kMaxSelfAlignmentSteps).
  double lo, hi;
  bool loExclusive;  // lo itself is not allowed
  bool integer;
  double step;                        // the studio's spinner step
  bool studio;                        // a field of the studio's form
  double paper;                       // the paper's value; NaN where it names none (the default is then motionseg's)
  int SegmentationParams::*intField;  // exactly one of the two is set
  double SegmentationParams::*realField;
};
const std::vector<ParameterInfo>& parameterInfo();

struct AdditionInfo {
  const char* name;   // what "without" takes
  const char* label;  // the studio's tick box
  bool Additions::*member;
};
// In pipeline order.
const std::vector<AdditionInfo>& additionInfo();
// Their names, in pipeline order.
std::vector<std::string> additionNames();

// Reads parameters from a JSON object whose keys are the names of parameterInfo() (values
// numbers or numeric strings, integers where the field is an int, within the range), plus two
// words: "method", "motionseg" (all additions, the default) or "paper" (none), and "without",
// the additions to leave out, comma-separated names of additionNames(). Missing keys keep the
// defaults; null = all defaults. Throws InputError("parameters", 0, ...) on an unknown key or
// name, a non-number or an out-of-range value.
SegmentationParams paramsFromJson(const nlohmann::json& json);
nlohmann::json paramsToJson(const SegmentationParams& params);  // the same keys, all present

// {parameters:[{name, label, help, detail, min, max, min_exclusive, integer, step, studio,
//  default, paper (null where none)}], additions:[{name, label}], methods:[{name, label, help}]}
nlohmann::json describeParameters();

// `--name default` for each parameter, wrapped for a usage line: "[--k 5] [--nmax 60] ...".
std::string parameterUsage(const std::string& indent, std::size_t width);

}  // namespace motionseg
