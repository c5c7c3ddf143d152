# The vomcts command line: one file per command, registered in main.cpp.
file(GLOB VOMCTS_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vomcts ${VOMCTS_TOOL_SOURCES})
target_link_libraries(vomcts PRIVATE sim planners sweep CLI11::CLI11 Threads::Threads vomcts_warnings)
if(VOMCTS_BUILD_RENDER)
  target_link_libraries(vomcts PRIVATE render)
  target_compile_definitions(vomcts PRIVATE VOMCTS_HAVE_RENDER=1)
endif()
