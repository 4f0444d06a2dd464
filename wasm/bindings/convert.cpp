#include "convert.h"

#include <emscripten/val.h>

#include <nlohmann/json.hpp>

namespace motionseg::wasm {

using emscripten::typed_memory_view;
using emscripten::val;

val jsError(const std::string& message, const char* name) {
  val error = val::global("Error").new_(jsString(message));
  error.set("name", val(name));
  return error;
}

// embind decodes std::string as UTF-8 (EMBIND_STD_STRING_IS_UTF8, the default).
val jsString(const std::string& utf8) { return val(utf8); }

// `new T(view)` copies the view's elements into a fresh buffer before anything can grow the heap.
val uint8Array(const std::string& bytes) {
  return val::global("Uint8Array")
      .new_(typed_memory_view(bytes.size(), reinterpret_cast<const unsigned char*>(bytes.data())));
}
val float32Array(const float* data, std::size_t count) {
  return val::global("Float32Array").new_(typed_memory_view(count, data));
}
val float32Array(const std::vector<float>& values) { return float32Array(values.data(), values.size()); }
val float64Array(const std::vector<double>& values) {
  return val::global("Float64Array").new_(typed_memory_view(values.size(), values.data()));
}
val int32Array(const std::vector<int>& values) {
  return val::global("Int32Array").new_(typed_memory_view(values.size(), values.data()));
}

namespace {

int intField(const nlohmann::json& object, const char* key, std::size_t index, const std::string& sourceName) {
  auto it = object.find(key);
  if (it == object.end() || !it->is_number_integer())
    throw InputError(sourceName, 0, "segment " + std::to_string(index) + ": expected an integer '" + key + "'");
  long long value = it->get<long long>();
  if (value < 0 || value > kMaxFrames)
    throw InputError(
        sourceName, 0,
        "segment " + std::to_string(index) + ": '" + key + "' out of range (" + std::to_string(value) + ")");
  return int(value);
}

}  // namespace

std::vector<Segment> segmentsFromJson(const std::string& text, const std::string& sourceName) {
  nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_array())
    throw InputError(sourceName, 0, "expected a JSON array of {start, end, cluster}");
  std::vector<Segment> segments;
  segments.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    const auto& item = json[i];
    if (!item.is_object()) throw InputError(sourceName, 0, "segment " + std::to_string(i) + ": expected an object");
    Segment segment;
    segment.start = intField(item, "start", i, sourceName);
    segment.end = intField(item, "end", i, sourceName);
    segment.cluster = intField(item, "cluster", i, sourceName);
    segments.push_back(segment);
  }
  return segments;
}

}  // namespace motionseg::wasm
