// `motionseg info` and `motionseg positions`: the loaders' view of a file, as compact JSON
// on one line (nlohmann dump() plus a newline, like every command).
#include <cstdio>

#include "args.h"
#include "motionseg/error.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"

namespace motionseg::cli {

int commandInfo(const Args& args) {
  const Motion motion = loadMotionFiles(motionArgument(args, "info"), args.get("asf"));
  printJson(infoJson(motion));
  return 0;
}

int commandPositions(const Args& args) {
  const std::string& path = motionArgument(args, "positions");
  const int frame = args.getInt("frame", -1);
  if (!args.has("frame")) throw InputError("arguments", 0, "positions needs --frame N (0-based)");
  const Motion motion = loadMotionFiles(path, args.get("asf"));
  printJson(positionsJson(motion, frame));
  return 0;
}

}  // namespace motionseg::cli
