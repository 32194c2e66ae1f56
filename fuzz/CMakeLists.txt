# libFuzzer targets (clang only; the top-level CMakeLists includes this folder when the
# compiler is clang and SOLVERLAB_FUZZ=ON, i.e. `cmake --preset fuzz`). The preset builds
# the whole core with -fsanitize=fuzzer-no-link,address,undefined so coverage guides the
# fuzzer into the parsers. Run: build/fuzz/fuzz/fuzz_parse_csv -max_total_time=30 NEW_DIR
# fuzz/corpus/parse_csv (new inputs go to the first folder; the committed corpus is read).
foreach(target parse_arguments parse_csv)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE solverlab_core solverlab_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
