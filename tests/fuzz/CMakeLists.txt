# libFuzzer harnesses (clang only): configure with CC=clang CXX=clang++ -DDM_BUILD_FUZZ=ON.
# The whole build is instrumented for coverage (-fsanitize=fuzzer-no-link, set in the top CMakeLists);
# each harness links the fuzzer driver. tests/fuzz/run-fuzzers.sh runs them on the seed corpora.
foreach(name FuzzRecordReader FuzzCsvImport FuzzProjectFile FuzzLoadTestReader)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE DeltaMatch::core dm_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
