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
  ['loadMotion', 'defaultParams', 'checkParams', 'evaluate', 'parseLabels', 'synth'].forEach(function (name) {
    throwing(Module, name);
  });
  ['info', 'positionsJson', 'restHeight', 'worldPositions'].forEach(function (name) {
    throwing(Module['Motion'].prototype, name);
  });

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
