# sim: the Box2D world, obstacle behaviours, scenarios, the episode loop and record.
# The only target that links Box2D.
file(GLOB VOMCTS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/crowd/*.cpp)
add_library(sim STATIC ${VOMCTS_SIM_SOURCES})
target_link_libraries(sim PUBLIC core nlohmann_json::nlohmann_json yaml-cpp
                      PRIVATE planners box2d::box2d $<BUILD_INTERFACE:vomcts_warnings>)
vomcts_export_library(sim)
