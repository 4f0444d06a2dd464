// Appended to the Emscripten glue (--post-js), inside the module factory.
//
// The C++ bindings never throw across the boundary (see convert.h): a failing call returns an
// Error object. Here every such function is replaced by one that throws that Error, so callers
// see ordinary JS functions. The progress callback given to segment() is wrapped so that, if it
// throws, the pipeline unwinds through C++ normally and its error is rethrown here.
addOnPostRun(function motionsegWrapBindings() {
  function unwrap(result) {
    if (result instanceof Error) throw result;
    return result;
  }
  function throwing(owner, name) {
    var raw = owner[name];
    owner[name] = function () {
      return unwrap(raw.apply(this, arguments));
    };
  }
  ['defaultParams', 'checkParams', 'evaluate', 'parseLabels', 'synth', 'applyLibrary', 'librarySummary',
    'mergeLibraries', 'renameBehaviour', 'joinBehaviours'].forEach(function (name) {
    throwing(Module, name);
  });
  ['addSegmented', 'addLabelled', 'build'].forEach(function (name) {
    throwing(Module['LibraryBuilder'].prototype, name);
  });
  ['info', 'positionsJson', 'restHeight', 'worldPositions', 'clips'].forEach(function (name) {
    throwing(Module['Motion'].prototype, name);
  });

  // Motion files are large (megabytes): their bytes go into the heap with one set() and are
  // read there in place, instead of through embind's std::string conversion (a JS loop per
  // byte, then a second copy in C++).
  var loadMotionBytes = Module['loadMotionBytes'];
  delete Module['loadMotionBytes'];
  var encoder = new TextEncoder();
  function toBytes(data) {
    if (typeof data === 'string') return encoder.encode(data);
    if (data instanceof ArrayBuffer) return new Uint8Array(data);
    if (data instanceof Uint8Array) return data;
    throw new TypeError('motionseg: file data must be a string, a Uint8Array or an ArrayBuffer');
  }
  function copyIn(bytes) {
    var pointer = bytes.length ? Module['_malloc'](bytes.length) : 0;
    if (bytes.length && !pointer) throw new Error('motionseg: out of memory');
    if (bytes.length) HEAPU8.set(bytes, pointer); // the current view: malloc may have grown memory
    return pointer;
  }
  Module['loadMotion'] = function loadMotion(text, fileName, asfText, asfName) {
    var motionBytes = toBytes(text);
    var asfBytes = toBytes(asfText === undefined ? '' : asfText);
    var motionPointer = 0;
    var asfPointer = 0;
    try {
      motionPointer = copyIn(motionBytes);
      asfPointer = copyIn(asfBytes);
      return unwrap(
        loadMotionBytes(motionPointer, motionBytes.length, fileName, asfPointer, asfBytes.length, asfName || ''),
      );
    } finally {
      if (motionPointer) Module['_free'](motionPointer);
      if (asfPointer) Module['_free'](asfPointer);
    }
  };

  // The take's clips cut from its own text (the file's data as given to loadMotion).
  var rawClipsInFormat = Module['Motion'].prototype['clipsInFormat'];
  Module['Motion'].prototype['clipsInFormat'] = function clipsInFormat(rangesJson, inPlace, only, text) {
    var bytes = toBytes(text);
    var pointer = 0;
    try {
      pointer = copyIn(bytes);
      return unwrap(rawClipsInFormat.call(this, rangesJson, inPlace, only, pointer, bytes.length));
    } finally {
      if (pointer) Module['_free'](pointer);
    }
  };

  var rawSegment = Module['segment'];
  Module['segment'] = function segment(motion, paramsJson, parseMs, onProgress) {
    var callbackError = null;
    var guard;
    if (typeof onProgress === 'function') {
      guard = function (stage, fraction) {
        try {
          onProgress(stage, fraction);
          return false;
        } catch (error) {
          callbackError = error;
          return true;
        }
      };
    }
    var result = rawSegment(motion, paramsJson || '', parseMs || 0, guard);
    if (callbackError !== null) throw callbackError;
    return unwrap(result);
  };
});
