cmake_minimum_required(VERSION 3.20)
project(motionseg LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MOTIONSEG_TESTS "Build the GoogleTest suite" ON)
option(MOTIONSEG_FUZZ "Build only the libFuzzer target (clang; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# The core: plain C++ and Eigen, one source per pipeline stage; knows nothing of the browser.
file(GLOB_RECURSE MOTIONSEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wasm/src/*.cpp)
add_library(motionseg_core STATIC ${MOTIONSEG_CORE_SOURCES})
target_include_directories(motionseg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/wasm/include)
# The core's internal headers (wasm/src/<group>/*.h), included as "io/text_scan.h" and so on.
target_include_directories(motionseg_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/wasm/src)
target_link_libraries(motionseg_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# Same floating-point results natively and in WASM: no fused multiply-add contraction, no fast-math.
target_compile_options(motionseg_core PUBLIC -ffp-contract=off)
# Eigen has no WebAssembly SIMD backend, so its reductions run scalar there; running them
# scalar natively too keeps their summation order, and so the bits, the same on both. The hot
# loops (kernel distances, the ACA tables) are written out and vectorised by the compiler.
target_compile_definitions(motionseg_core PUBLIC EIGEN_DONT_VECTORIZE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(motionseg_core PRIVATE -Wall -Wextra)
endif()

if(EMSCRIPTEN)
  include(${CMAKE_CURRENT_SOURCE_DIR}/wasm/bindings/wasm.cmake)
elseif(MOTIONSEG_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/fuzz.cmake)
else()
  file(GLOB MOTIONSEG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wasm/cli/*.cpp)
  add_executable(motionseg ${MOTIONSEG_CLI_SOURCES})
  target_link_libraries(motionseg PRIVATE motionseg_core)

  if(MOTIONSEG_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
    file(GLOB_RECURSE MOTIONSEG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/native/*_test.cpp)
    # The fuzz target too, so that its promises are checked on every run (fuzz_target_test.cpp).
    add_executable(motionseg_tests ${MOTIONSEG_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/input_fuzz.cpp)
    target_link_libraries(motionseg_tests PRIVATE motionseg_core GTest::gtest_main)
    # The core's internal headers (wasm/src/<group>/*.h) are tested too; the shared test helpers
    # (tests/native/*.h) serve every group.
    target_include_directories(motionseg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/wasm/src ${CMAKE_CURRENT_SOURCE_DIR}/tests/native)
    target_compile_definitions(motionseg_tests PRIVATE
      MOTIONSEG_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
      MOTIONSEG_BENCH_MANIFEST="${CMAKE_CURRENT_SOURCE_DIR}/bench/manifest.json"
      MOTIONSEG_CLI="$<TARGET_FILE:motionseg>")
    gtest_discover_tests(motionseg_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endif()
