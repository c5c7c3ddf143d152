# Google Benchmark binaries: speed targets live here, not in tests.
file(GLOB VOMCTS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${VOMCTS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sim planners benchmark::benchmark vomcts_warnings)
  target_compile_definitions(${name} PRIVATE VOMCTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
