# libFuzzer targets (clang only), built in a separate tree:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DVOMCTS_FUZZ=ON
# tools/fuzz.sh does that, builds the corpus from the shipped scenarios and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VOMCTS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(name scenario playback record recorded)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE sim vomcts_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    VOMCTS_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/scenarios/regression")
endforeach()
foreach(name sweep_spec expect rows)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE sweep sim vomcts_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    VOMCTS_FUZZ_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endforeach()
# Plugin declarations as the loader checks them (no plugin file is loaded).
add_executable(fuzz_plugin_decl fuzz_plugin_decl.cpp)
target_link_libraries(fuzz_plugin_decl PRIVATE plugin vomcts_warnings)
target_link_options(fuzz_plugin_decl PRIVATE -fsanitize=fuzzer)
