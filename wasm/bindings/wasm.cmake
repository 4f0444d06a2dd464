# The WebAssembly module: the core plus the embind bindings, built by Emscripten into
# web/generated/motionseg_core.{mjs,wasm} (gitignored), where the web app, the Web Worker and
# the Vitest suite load it from; and the CLI for Node (web/generated/cli/, at the end).
#
# One ES module for browsers, workers and Node 20: ENVIRONMENT=web,worker keeps Node-only code
# (which breaks in Emscripten 3.1.6's ES6 output: "__dirname is not defined") out of the glue;
# Node callers pass the .wasm bytes as `wasmBinary` instead of letting the glue fetch them.

# nlohmann_json's package config points at /usr/include, and putting that directory on an
# Emscripten compile line makes the host's libc headers shadow the sysroot's. Give the target
# a directory that holds nothing but the nlohmann headers instead.
get_target_property(MOTIONSEG_JSON_INCLUDES nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
set(MOTIONSEG_JSON_ONLY_INCLUDE ${CMAKE_BINARY_DIR}/nlohmann-only-include)
foreach(dir IN LISTS MOTIONSEG_JSON_INCLUDES)
  if(EXISTS ${dir}/nlohmann/json.hpp AND NOT EXISTS ${MOTIONSEG_JSON_ONLY_INCLUDE}/nlohmann)
    file(MAKE_DIRECTORY ${MOTIONSEG_JSON_ONLY_INCLUDE})
    file(CREATE_LINK ${dir}/nlohmann ${MOTIONSEG_JSON_ONLY_INCLUDE}/nlohmann SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS ${MOTIONSEG_JSON_ONLY_INCLUDE}/nlohmann/json.hpp)
  message(FATAL_ERROR "nlohmann/json.hpp not found in nlohmann_json's include directories "
                      "(${MOTIONSEG_JSON_INCLUDES}); pass -Dnlohmann_json_DIR=/usr/share/cmake/nlohmann_json")
endif()
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES ${MOTIONSEG_JSON_ONLY_INCLUDE})

# Exceptions must be on in the core too: the bindings catch InputError thrown deep inside the
# loaders and the pipeline, and only code compiled with -fexceptions has the landing pads that
# run destructors on the way out (otherwise every rejected file would leak its buffers).
# (Measured: building the core without it did not make segmentation faster.)
target_compile_options(motionseg_core PUBLIC -fexceptions)

# Optimisation, measured with scripts/bench-wasm.mjs and by CPU time of segmenting 86_09 after
# a warm-up run, all variants built from the same sources: -O3 alone ~0.85 s; -O3 -msimd128
# ~0.4 s (kept); -O2 -msimd128, or adding -mbulk-memory -mnontrapping-fptoint: no measurable
# change; adding -flto: slower (~0.48 s). Eigen 3.4 has no WebAssembly SIMD backend, so the
# gain is clang's autovectorisation and the vector types in aca.cpp. SIMD128 runs in every
# current browser (Chrome 91+, Firefox 89+, Safari 16.4+) and in Node 20.
# What closed the rest of the gap to native (86_09 from 1.65x to ~1.3x) was in the sources:
# float32 cells and register-blocked lanes in the ACA table (aca.cpp), and noexcept scanning
# functions (text_scan.h), which removed ~440,000 exception-trampoline calls per 86_09 load;
# then FrameDistances (features.h), feature-major distance rows for the bandwidth and CFSFDP
# loops that had called frameDistance once per pair (86_01 from 1.53x to 1.22x wall-clock).
set(MOTIONSEG_WASM_FLAGS "-O3 -msimd128" CACHE STRING
    "Optimisation flags for the WebAssembly module (compile and link)")
separate_arguments(MOTIONSEG_WASM_OPT_LIST UNIX_COMMAND "${MOTIONSEG_WASM_FLAGS}")
target_compile_options(motionseg_core PRIVATE ${MOTIONSEG_WASM_OPT_LIST})
# Binaryen (wasm-opt, after LLVM) inlines every function that has one caller, whatever its size
# and its noinline. V8 cannot replace a running call with its optimised code, so a long loop
# inlined into a function called once runs in the baseline tier to its end. Left to LLVM's
# choices, advanceTables (called once per frame by the ACA's DP) is optimised after a few calls:
# the 10-minute take's ACA in Node 2.69 s -> 2.31 s.
set(MOTIONSEG_WASM_BINARYEN_FLAGS -sBINARYEN_EXTRA_PASSES=--one-caller-inline-max-function-size=0)

set(MOTIONSEG_WASM_OUTPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/web/generated CACHE PATH
    "Where the glue (.mjs) and the .wasm are written (benchmark variants use other folders)")
file(GLOB MOTIONSEG_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
set(MOTIONSEG_POST_JS ${CMAKE_CURRENT_LIST_DIR}/post.js)

# The hand-written declarations of the module, beside the glue so TypeScript finds them.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/web/src/core/motionseg_core.d.ts
               ${MOTIONSEG_WASM_OUTPUT_DIR}/motionseg_core.d.mts COPYONLY)

add_executable(motionseg_wasm ${MOTIONSEG_BINDING_SOURCES})
target_link_libraries(motionseg_wasm PRIVATE motionseg_core)
target_compile_options(motionseg_wasm PRIVATE ${MOTIONSEG_WASM_OPT_LIST} -Wall -Wextra)
set_target_properties(motionseg_wasm PROPERTIES
  OUTPUT_NAME motionseg_core
  SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${MOTIONSEG_WASM_OUTPUT_DIR}
  LINK_DEPENDS ${MOTIONSEG_POST_JS})
target_link_options(motionseg_wasm PRIVATE
  ${MOTIONSEG_WASM_OPT_LIST}
  ${MOTIONSEG_WASM_BINARYEN_FLAGS}
  -fexceptions
  --bind
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createMotionsegCore
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=16MB
  -sMAXIMUM_MEMORY=2GB
  -sFILESYSTEM=0
  -sEXPORTED_FUNCTIONS=[_malloc,_free]
  -sEXPORTED_RUNTIME_METHODS=[]
  --post-js ${MOTIONSEG_POST_JS})

# The command-line interface in Node: the native CLI's own sources (wasm/cli) compiled to
# WebAssembly with direct access to the file system, so `node bin/motionseg.cjs` runs the very
# code of build/native/motionseg — same commands, flags, messages and JSON — on the WASM core.
# CommonJS glue (3.1.6's ES6 output cannot run Node code), in a folder marked as CommonJS.
# Compiled synchronously: main runs at once either way, and a command's start is ~3 ms sooner
# without the promise's round trips (docs/cli.md, "Start-up in Node").
set(MOTIONSEG_WASM_CLI_DIR ${MOTIONSEG_WASM_OUTPUT_DIR}/cli)
file(GLOB MOTIONSEG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wasm/cli/*.cpp)
file(WRITE ${MOTIONSEG_WASM_CLI_DIR}/package.json "{\"type\": \"commonjs\"}\n")
add_executable(motionseg_wasm_cli ${MOTIONSEG_CLI_SOURCES})
target_link_libraries(motionseg_wasm_cli PRIVATE motionseg_core)
target_compile_options(motionseg_wasm_cli PRIVATE ${MOTIONSEG_WASM_OPT_LIST} -fexceptions)
set_target_properties(motionseg_wasm_cli PROPERTIES
  OUTPUT_NAME motionseg
  SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${MOTIONSEG_WASM_CLI_DIR}
  LINK_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/cli_pre.js)
target_link_options(motionseg_wasm_cli PRIVATE
  ${MOTIONSEG_WASM_OPT_LIST}
  ${MOTIONSEG_WASM_BINARYEN_FLAGS}
  -fexceptions
  -sENVIRONMENT=node
  -sNODERAWFS=1
  -sEXIT_RUNTIME=1
  -sWASM_ASYNC_COMPILATION=0
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=16MB
  -sMAXIMUM_MEMORY=2GB
  --pre-js ${CMAKE_CURRENT_LIST_DIR}/cli_pre.js)
