# The vomcts command line: one file per command, registered in main.cpp.
file(GLOB VOMCTS_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vomcts ${VOMCTS_TOOL_SOURCES})
target_link_libraries(vomcts PRIVATE sim planners plugin sweep web_viewer CLI11::CLI11 Threads::Threads vomcts_warnings)
install(TARGETS vomcts RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `vomcts --version` names the commit of a checkout: regenerated at every
# build (cmake/git_commit.cmake), rewritten only when it changes.
set(VOMCTS_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/vomcts_commit.hpp)
add_custom_target(vomcts_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${VOMCTS_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${VOMCTS_COMMIT_HEADER} VERBATIM)
add_dependencies(vomcts vomcts_commit)
target_include_directories(vomcts PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
if(VOMCTS_BUILD_RENDER)
  target_link_libraries(vomcts PRIVATE render)
  target_compile_definitions(vomcts PRIVATE VOMCTS_HAVE_RENDER=1)
endif()
