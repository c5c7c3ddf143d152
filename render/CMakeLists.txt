# render: OSMesa off-screen drawing, PNG and GIF writers. Reads episode records;
# never touches Box2D.
file(GLOB VOMCTS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(VOMCTS_RENDER_SOURCES)
  add_library(render STATIC ${VOMCTS_RENDER_SOURCES})
else()
  add_library(render INTERFACE)
endif()
