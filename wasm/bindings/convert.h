// Conversions between the core's C++ types and JavaScript values for the embind bindings.
// Nothing here computes anything: it copies, parses and formats.
//
// Error protocol: no binding function lets a C++ exception or a JS exception cross the
// C++/JS boundary. A JS throw out of C++ would skip every C++ destructor on the way (and
// embind's own clean-up of the argument copies), leaking the file text on every rejected file.
// Instead each binding catches, returns a JS Error object, and post.js turns that into a throw
// once control is back in JS.
#pragma once
#include <emscripten/val.h>

#include <exception>
#include <new>
#include <string>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/segmentation/pipeline.h"

namespace motionseg::wasm {

// Thrown inside the pipeline's progress callback when the JS callback threw; post.js rethrows
// the JS callback's own error.
struct ProgressCallbackFailed {};

// A JS Error whose message is the CLI's stderr line for the same failure. name tells callers
// (bin/motionseg.cjs) which exit code the native CLI uses: "InputError" 2, the others 1.
emscripten::val jsError(const std::string& message, const char* name);

// Runs body() and turns every failure into the returned JS Error, with the messages of the
// native CLI (wasm/cli/main.cpp): InputError's "file:line: message", "motionseg: out of memory",
// "motionseg: internal error: ...".
template <class Body>
emscripten::val guarded(Body&& body) {
  try {
    return body();
  } catch (const InputError& error) {
    return jsError(error.what(), "InputError");
  } catch (const ProgressCallbackFailed&) {
    return jsError("motionseg: the progress callback threw", "Error");
  } catch (const std::bad_alloc&) {
    return jsError("motionseg: out of memory", "OutOfMemory");
  } catch (const std::exception& error) {
    return jsError(std::string("motionseg: internal error: ") + error.what(), "InternalError");
  }
}

// New JS typed arrays owning a copy of the data (never a view into the wasm heap, which
// detaches when memory grows).
emscripten::val float32Array(const float* data, std::size_t count);
emscripten::val float32Array(const std::vector<float>& values);
emscripten::val float64Array(const std::vector<double>& values);
emscripten::val int32Array(const std::vector<int>& values);
// A file's bytes exactly as they are, whatever their encoding.
emscripten::val uint8Array(const std::string& bytes);

emscripten::val jsString(const std::string& utf8);

// Segments from JSON text [{start, end, cluster}, ...] (0-based, end exclusive); throws
// InputError(sourceName, 0, ...) on malformed input.
std::vector<Segment> segmentsFromJson(const std::string& text, const std::string& sourceName);

}  // namespace motionseg::wasm
