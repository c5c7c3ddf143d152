# core: geometry, snapshot, actions, reward, RNG, errors. Depends on nothing of ours.
file(GLOB VOMCTS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(core STATIC ${VOMCTS_CORE_SOURCES})
target_include_directories(core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(core PUBLIC Eigen3::Eigen PRIVATE vomcts_warnings)
