# planners: every planner behind one interface. Links core only: no Box2D, no sim.
file(GLOB_RECURSE VOMCTS_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(planners STATIC ${VOMCTS_PLANNER_SOURCES})
target_link_libraries(planners PUBLIC core PRIVATE NLopt::nlopt vomcts_warnings)
