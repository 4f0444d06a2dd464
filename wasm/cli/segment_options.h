// Shared by `segment`, `eval` and `bench`: parameters from flags, and the progress bar.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "args.h"
#include "motionseg/pipeline.h"

namespace motionseg::cli {

// Every flag except the non-parameter ones (asf, labels, progress, help) becomes a key of
// the parameter JSON with its string value, so that paramsFromJson is the only place that
// checks them — the Node CLI does the same.
nlohmann::json paramsJsonFromFlags(const Args& args);

// A progress bar on stderr ("aca      [##########----------]  50%"), redrawn in place when the
// stage or the whole percentage changes; the returned function is empty when !enabled.
ProgressFn progressBar(bool enabled);
// Ends the bar's line (when one was drawn).
void finishProgressBar(bool enabled);

}  // namespace motionseg::cli
