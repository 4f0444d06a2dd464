# The libFuzzer target (tests/fuzz/input_fuzz.cpp), built by scripts/fuzz.sh with clang:
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DMOTIONSEG_FUZZ=ON
# The core gets coverage instrumentation and both sanitizers; undefined behaviour aborts, so
# the fuzzer keeps the input that caused it.
set(MOTIONSEG_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
target_compile_options(motionseg_core PRIVATE -fsanitize=fuzzer-no-link ${MOTIONSEG_SANITIZERS} -g)

add_executable(motionseg_fuzz ${CMAKE_CURRENT_LIST_DIR}/input_fuzz.cpp)
target_link_libraries(motionseg_fuzz PRIVATE motionseg_core)
target_compile_options(motionseg_fuzz PRIVATE -fsanitize=fuzzer ${MOTIONSEG_SANITIZERS} -g)
target_link_options(motionseg_fuzz PRIVATE -fsanitize=fuzzer ${MOTIONSEG_SANITIZERS})
