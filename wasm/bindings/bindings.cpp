// embind declarations of the motionseg module. The functions here only translate between JS
// values and the core's API (wasm/include/motionseg); the JSON they return is the core's
// report.h output, dumped as the native CLI dumps it, so `node bin/motionseg.cjs` prints the
// same documents as build/native/motionseg, byte for byte (tests/js/cli-node.test.ts).
//
// Every function returns a JS Error object instead of throwing (see convert.h); post.js wraps
// them so that callers of the module see ordinary throwing functions. The TypeScript
// declarations of the result are web/src/core/motionseg_core.d.ts.
#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "convert.h"
#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/library/library_file.h"
#include "motionseg/model/kinematics.h"
#include "motionseg/model/motion.h"
#include "motionseg/report/report_library.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"
#include "motionseg/segmentation/pipeline.h"
#include "motionseg/synth/synth.h"

namespace motionseg::wasm {
namespace {

using emscripten::val;

// As the CLI prints every document (wasm/cli): compact, strict UTF-8 (invalid bytes in a joint
// name fail the same way in both).
std::string dumpJson(const nlohmann::json& json) { return json.dump(); }

// A loaded motion owned by JS: embind gives JS a handle that must be delete()d.
class MotionHandle {
 public:
  explicit MotionHandle(Motion motion) : motion_(std::move(motion)) {}

  const Motion& motion() const { return motion_; }
  int frameCount() const { return motion_.frameCount; }
  int jointCount() const { return motion_.jointCount(); }
  double fps() const { return motion_.fps; }
  std::string format() const { return motion_.format; }
  std::string sourceName() const { return motion_.sourceName; }

  val info() const {
    return guarded([&] { return jsString(dumpJson(infoJson(motion_))); });
  }

  // The document of `motionseg positions MOTION --frame N`: world joint origins, file units.
  val positionsJson(int frame) const {
    return guarded([&] { return jsString(dumpJson(motionseg::positionsJson(motion_, frame))); });
  }

  val restHeight() const {
    return guarded([&] { return val(motionseg::restHeight(motion_)); });
  }

  // World joint origins and bone tips of every frame, [frame][joint][xyz] flattened, file
  // units, as float (the viewer's precision). One FK pass fills both.
  val worldPositions() const {
    return guarded([&] {
      const std::size_t joints = motion_.joints.size();
      const std::size_t values = std::size_t(motion_.frameCount) * joints * 3;
      std::vector<float> origins(values), tips(values);
      Pose pose;
      std::size_t at = 0;
      for (int frame = 0; frame < motion_.frameCount; ++frame) {
        forwardKinematics(motion_, frame, pose);
        for (std::size_t j = 0; j < joints; ++j, at += 3) {
          for (int axis = 0; axis < 3; ++axis) {
            origins[at + axis] = float(pose.origins[j][axis]);
            tips[at + axis] = float(pose.tips[j][axis]);
          }
        }
      }
      val result = val::object();
      result.set("origins", float32Array(origins));
      result.set("tips", float32Array(tips));
      return result;
    });
  }

  // The take's clips (clips.h) named as `motionseg clips` names them: rangesJson is the
  // take's whole list [{start, end, label}] (0-based, end exclusive), which numbers the files;
  // only: -1 for every clip, else the index of the one to write. Returns [{name, data}], data
  // the file's bytes (Uint8Array).
  // clips: written anew as BVH (inPlace: placed at the origin).
  val clips(const std::string& rangesJson, bool inPlace, int only) const {
    return guarded([&] {
      return clipFiles(rangesJson, only, ".bvh",
                       [&](int start, int end) { return writeBvh(extractClip(motion_, start, end, inPlace)); });
    });
  }
  // clipsInFormat: cut from the take's own text, [text, text + textSize) in the heap, in the
  // take's format (cutSourceText).
  val clipsInFormat(const std::string& rangesJson, bool inPlace, int only, std::uintptr_t text,
                    std::size_t textSize) const {
    return guarded([&] {
      const std::string_view source(reinterpret_cast<const char*>(text), textSize);
      return clipFiles(rangesJson, only, clipExtension(motion_, true),
                       [&](int start, int end) { return cutSourceText(motion_, source, start, end, inPlace); });
    });
  }

 private:
  template <typename Write>
  val clipFiles(const std::string& rangesJson, int only, const std::string& extension, Write write) const {
    const nlohmann::json ranges = nlohmann::json::parse(rangesJson, nullptr, /*allow_exceptions=*/false);
    if (ranges.is_discarded() || !ranges.is_array())
      throw InputError("clips", 0, "expected a JSON array of {start, end, label}");
    if (only < -1 || only >= int(ranges.size()))
      throw InputError("clips", 0, "no clip " + std::to_string(only + 1) + " among " + std::to_string(ranges.size()));
    val out = val::array();
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      if (only >= 0 && int(i) != only) continue;
      const nlohmann::json& range = ranges[i];
      if (!range.is_object() || !range.contains("start") || !range["start"].is_number_integer() ||
          !range.contains("end") || !range["end"].is_number_integer() || !range.contains("label") ||
          !range["label"].is_string())
        throw InputError("clips", 0,
                         "clip " + std::to_string(i + 1) + ": expected {start, end, label} with integer frames");
      val file = val::object();
      file.set("name", jsString(clipFileName(motion_.sourceName, int(i), int(ranges.size()),
                                             range["label"].get<std::string>(), extension)));
      file.set("data", uint8Array(write(range["start"].get<int>(), range["end"].get<int>())));
      out.call<void>("push", file);
    }
    return out;
  }

  Motion motion_;
};

// Loads a BVH (asfSize 0) or an AMC with its ASF from bytes the caller placed in the wasm heap:
// [text, text + textSize) and [asf, asf + asfSize), any encoding (Latin-1 comments pass
// through). post.js's loadMotion copies the file there with one set() (embind's std::string
// conversion is a JS loop per byte, then a second copy in C++) and frees it afterwards.
val loadMotionBytes(std::uintptr_t text, std::size_t textSize, const std::string& fileName, std::uintptr_t asf,
                    std::size_t asfSize, const std::string& asfName) {
  return guarded([&] {
    const std::string_view motionText(reinterpret_cast<const char*>(text), textSize);
    const std::string_view asfText(reinterpret_cast<const char*>(asf), asfSize);
    Motion motion = motionseg::loadMotion(motionText, fileName, asfText, asfName);
    return val(MotionHandle(std::move(motion)));
  });
}

SegmentationParams parseParams(const std::string& paramsText) {
  nlohmann::json json = paramsText.empty() ? nlohmann::json::object()
                                           : nlohmann::json::parse(paramsText, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object())
    throw InputError("parameters", 0, "expected a JSON object of segmentation parameters");
  return paramsFromJson(json);
}

// Resolved defaults, as the CLI reports them: {k, nmax, ...}.
val defaultParams() {
  return guarded([&] { return jsString(dumpJson(paramsToJson(SegmentationParams{}))); });
}

// What a file is (motion_io.h fileKindOf), from its name and its first bytes.
std::string fileKind(const std::string& name, const std::string& head) { return fileKindName(fileKindOf(name, head)); }

// {kind: [extensions]} (motion_io.h fileKindExtensions), for planning a drop by names alone.
val fileKinds() {
  return guarded([&] {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [kind, extensions] : fileKindExtensions()) out[fileKindName(kind)] = extensions;
    return jsString(dumpJson(out));
  });
}

// The core's table of parameters, additions and methods (parameters.h describeParameters).
val describeParameters() {
  return guarded([&] { return jsString(dumpJson(motionseg::describeParameters())); });
}

// Checks parameters without running anything (the CLI checks them before the slow load) and
// returns them with every default filled in.
val checkParams(const std::string& paramsText) {
  return guarded([&] { return jsString(dumpJson(paramsToJson(parseParams(paramsText)))); });
}

// paramsText: JSON object with the keys of paramsToJson (the CLI flag names), values numbers
// or strings (the CLI passes its flags' text); "" = defaults.
// parseMs: the caller's load time, reported in timings_ms.parse as the CLI does.
// onProgress: undefined, or post.js's guard around the caller's callback, which returns true
// when the caller's callback threw (the pipeline is then abandoned, and post.js rethrows).
val segment(const MotionHandle& handle, const std::string& paramsText, double parseMs, val onProgress) {
  return guarded([&] {
    const SegmentationParams params = parseParams(paramsText);
    ProgressFn progress;
    if (!onProgress.isUndefined() && !onProgress.isNull()) {
      progress = [&onProgress](const std::string& stage, double fraction) {
        if (onProgress(jsString(stage), fraction).as<bool>()) throw ProgressCallbackFailed{};
      };
    }
    const SegmentationResult result = segmentMotion(handle.motion(), params, progress);

    val out = val::object();
    out.set("json", jsString(dumpJson(segmentationJson(result, parseMs))));
    val teaching = val::object();
    teaching.set("reducedStart", int32Array(result.reducedStart));
    teaching.set("reducedWeight", float64Array(result.reducedWeight));
    teaching.set("decisionStart", int32Array(result.decisionStart));
    teaching.set("rho", float64Array(result.rho));
    teaching.set("delta", float64Array(result.delta));
    teaching.set("weight", float64Array(result.weight));
    teaching.set("centers", int32Array(result.centers));
    teaching.set("sortedWeights", float64Array(result.sortedWeights));
    teaching.set("inflectionRatio", float64Array(result.inflectionRatio));
    teaching.set("inflection", result.inflection);
    teaching.set("splitRanks", int32Array(result.splitRanks));
    teaching.set("energy", float64Array(result.energy));
    teaching.set("similaritySize", result.similaritySize);
    teaching.set("similarity", float32Array(result.similarity));
    teaching.set("similarityFrames", int32Array(result.similarityFrames));
    val spaceRows = val::array();
    for (const std::string& name : result.spaceRows) spaceRows.call<void>("push", jsString(name));
    teaching.set("spaceRows", spaceRows);
    teaching.set("space", float32Array(result.space));
    teaching.set("motionAmount", float32Array(result.motionAmount));
    teaching.set("cutChange", float32Array(result.cutChange));
    teaching.set("restRecurrence", float32Array(result.restRecurrence));
    out.set("teaching", teaching);
    return out;
  });
}

// Segments must tile [0, frames) in order, as the pipeline produces them; anything else is
// a caller's mistake reported, not scored.
void requireTiling(const std::vector<Segment>& segments, int frames, const std::string& what) {
  std::string why;
  if (!tilesFrames(segments, frames, &why)) throw InputError(what, 0, why);
}

// The `eval` document: scores of the final and the initial segments (JSON arrays of
// {start, end, cluster}, original frames) against a labels CSV.
val evaluate(const std::string& segmentsJson, const std::string& initialSegmentsJson, const std::string& truthCsv,
             const std::string& truthName, int frames, double fps) {
  return guarded([&] {
    if (frames <= 0 || frames > kMaxFrames)
      throw InputError("segments", 0, "frames out of range (" + std::to_string(frames) + ")");
    if (!(fps > 0)) throw InputError("segments", 0, "fps must be positive");
    const std::vector<Segment> final = segmentsFromJson(segmentsJson, "segments");
    const std::vector<Segment> initial = segmentsFromJson(initialSegmentsJson, "initial segments");
    requireTiling(final, frames, "segments");
    requireTiling(initial, frames, "initial segments");
    const std::vector<TruthSegment> truth = parseLabelsCsv(truthCsv, truthName);
    return jsString(dumpJson(evaluationJson(motionseg::evaluate(final, truth, frames, fps),
                                            motionseg::evaluate(initial, truth, frames, fps))));
  });
}

// [{start, end, label}], 0-based, end exclusive (the CSV is 1-based inclusive). With frames > 0,
// refused unless they end on the last of the `frames` frames of the motion called motionName.
val parseLabels(const std::string& csv, const std::string& name, int frames, const std::string& motionName) {
  return guarded([&] {
    nlohmann::json out = nlohmann::json::array();
    const std::vector<TruthSegment> truth = parseLabelsCsv(csv, name);
    if (frames > 0) requireLabelsCoverMotion(truth, name, frames, motionName);
    for (const TruthSegment& segment : truth)
      out.push_back({{"start", segment.start}, {"end", segment.end}, {"label", segment.label}});
    return jsString(out.dump());
  });
}

// A behaviour library built from takes added one by one (library.h buildLibrary), as `motionseg
// library build` builds it: all takes segmented (addSegmented) or all labelled (addLabelled).
class LibraryBuilderHandle {
 public:
  // segmentsJson: the take's segmentation, [{start, end, cluster}] (segment()'s `segments`).
  val addSegmented(const MotionHandle& motion, const std::string& name, const std::string& segmentsJson) {
    return guarded([&] {
      TakeSegments take = describe(motion, name);
      take.segments = segmentsFromJson(segmentsJson, "segments");
      requireTiling(take.segments, motion.frameCount(), "segments");
      takes_.push_back(std::move(take));
      return val(int(takes_.size()));
    });
  }
  // labelsCsv: the take's labels, as `--labels-pattern` reads them.
  val addLabelled(const MotionHandle& motion, const std::string& name, const std::string& labelsCsv,
                  const std::string& labelsName) {
    return guarded([&] {
      const std::vector<TruthSegment> truth = parseLabelsCsv(labelsCsv, labelsName);
      requireLabelsCoverMotion(truth, labelsName, motion.frameCount(), motion.sourceName());
      TakeSegments take = describe(motion, name);
      take.segments = segmentsOfLabels(truth, take.names);
      takes_.push_back(std::move(take));
      return val(int(takes_.size()));
    });
  }
  int takes() const { return int(takes_.size()); }
  // The library file's text.
  val build() const {
    return guarded([&] { return jsString(dumpJson(libraryToJson(buildLibrary(takes_)))); });
  }

 private:
  static TakeSegments describe(const MotionHandle& motion, const std::string& name) {
    TakeSegments take;
    take.take = {name, motion.frameCount(), motion.fps()};
    take.context = describeTake(motion.motion());
    return take;
  }
  std::vector<TakeSegments> takes_;
};

// One take named by a library (`segment --library`): {threshold, nearest_ratio, loose_ratio, loose_distance,
// behaviours, segments}; with a truth, also names: its scores (`eval --library`). finer: the
// segmentation's finer segments ("[]": none).
val applyLibrary(const std::string& libraryText, const std::string& libraryName, const MotionHandle& motion,
                 const std::string& segmentsJson, const std::string& finerJson, const std::string& truthCsv,
                 const std::string& truthName) {
  return guarded([&] {
    const Library library = libraryFromText(libraryText, libraryName);
    const std::vector<Segment> segments = segmentsFromJson(segmentsJson, "segments");
    requireTiling(segments, motion.frameCount(), "segments");
    const std::vector<Segment> finer = segmentsFromJson(finerJson, "finer");
    if (!finer.empty()) requireTiling(finer, motion.frameCount(), "finer");
    const std::vector<NamedSegment> named =
        motionseg::applyLibrary(library, describeTake(motion.motion()), segments, finer);
    nlohmann::json out = namedSegmentsJson(library, named);
    if (!truthCsv.empty()) {
      const std::vector<TruthSegment> truth = parseLabelsCsv(truthCsv, truthName);
      requireLabelsCoverMotion(truth, truthName, motion.frameCount(), motion.sourceName());
      out["names"] = nameScoresJson(evaluateNames(namedStretches(library, named), truth, libraryNames(library)));
    }
    return jsString(dumpJson(out));
  });
}

// `motionseg library show`: what a library holds.
val librarySummary(const std::string& text, const std::string& name) {
  return guarded([&] { return jsString(dumpJson(librarySummaryJson(libraryFromText(text, name)))); });
}

// `motionseg library merge`: two libraries as one (the file's text).
val mergeLibraries(const std::string& aText, const std::string& aName, const std::string& bText,
                   const std::string& bName) {
  return guarded([&] {
    return jsString(dumpJson(
        libraryToJson(motionseg::mergeLibraries(libraryFromText(aText, aName), libraryFromText(bText, bName)))));
  });
}

// The user's edits of a library (library.h): the file's text after the edit.
val renameBehaviour(const std::string& text, const std::string& name, int behaviour, const std::string& newName) {
  return guarded([&] {
    Library library = libraryFromText(text, name);
    motionseg::renameBehaviour(library, behaviour, newName);
    return jsString(dumpJson(libraryToJson(library)));
  });
}
val joinBehaviours(const std::string& text, const std::string& name, int keep, int other) {
  return guarded([&] {
    Library library = libraryFromText(text, name);
    motionseg::joinBehaviours(library, keep, other);
    return jsString(dumpJson(libraryToJson(library)));
  });
}

// The built-in sample: the texts `motionseg synth` writes.
// seedText: decimal digits, 0..2^64-1 (a string, since a JS number cannot hold every seed).
// frames: 0 = the default length.
val synth(const std::string& seedText, int frames) {
  return guarded([&] {
    SynthOptions options;
    options.seed = parseSeed(seedText, "synth", "the seed");
    options.frames = frames;
    const SynthSample sample = synthesize(options);
    val out = val::object();
    out.set("bvh", jsString(writeBvh(sample.motion)));
    out.set("labels", jsString(writeLabelsCsv(sample.truth)));
    return out;
  });
}

// Bytes handed out by malloc and not yet freed: the leak test watches it.
double heapBytesInUse() { return double(mallinfo().uordblks); }

}  // namespace
}  // namespace motionseg::wasm

EMSCRIPTEN_BINDINGS(motionseg) {
  using namespace emscripten;
  using namespace motionseg::wasm;
  class_<MotionHandle>("Motion")
      .function("frameCount", &MotionHandle::frameCount)
      .function("jointCount", &MotionHandle::jointCount)
      .function("fps", &MotionHandle::fps)
      .function("format", &MotionHandle::format)
      .function("sourceName", &MotionHandle::sourceName)
      .function("info", &MotionHandle::info)
      .function("positionsJson", &MotionHandle::positionsJson)
      .function("restHeight", &MotionHandle::restHeight)
      .function("worldPositions", &MotionHandle::worldPositions)
      .function("clips", &MotionHandle::clips)
      .function("clipsInFormat", &MotionHandle::clipsInFormat);
  function("loadMotionBytes", &loadMotionBytes);
  function("defaultParams", &defaultParams);
  function("describeParameters", &describeParameters);
  function("fileKind", &fileKind);
  function("fileKinds", &fileKinds);
  function("checkParams", &checkParams);
  function("segment", &segment);
  function("evaluate", &evaluate);
  function("parseLabels", &parseLabels);
  function("synth", &synth);
  function("heapBytesInUse", &heapBytesInUse);
  class_<LibraryBuilderHandle>("LibraryBuilder")
      .constructor<>()
      .function("addSegmented", &LibraryBuilderHandle::addSegmented)
      .function("addLabelled", &LibraryBuilderHandle::addLabelled)
      .function("takes", &LibraryBuilderHandle::takes)
      .function("build", &LibraryBuilderHandle::build);
  function("applyLibrary", &applyLibrary);
  function("librarySummary", &librarySummary);
  function("mergeLibraries", &mergeLibraries);
  function("renameBehaviour", &renameBehaviour);
  function("joinBehaviours", &joinBehaviours);
}
