# render/web: the browser replay viewer (docs/viewer.md). The page's sources
# (viewer.html, .css, .js) and uPlot, pinned by package-lock.json and
# installed by `npm ci` (scripts/setup.sh), are inlined into one template at
# build time; `vomcts view` fills in a record's data. Reads records
# (sim/record.hpp) only: no OpenGL, no Box2D.
set(VOMCTS_UPLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot)
if(NOT EXISTS ${VOMCTS_UPLOT_DIR}/dist/uPlot.iife.min.js)
  message(FATAL_ERROR "render/web: uPlot is not installed: run `npm ci` in ${CMAKE_CURRENT_SOURCE_DIR} "
                      "(scripts/setup.sh does; it needs nodejs and npm)")
endif()
set(VOMCTS_VIEWER_TEMPLATE ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp)
add_custom_command(
  OUTPUT ${VOMCTS_VIEWER_TEMPLATE}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DUPLOT=${VOMCTS_UPLOT_DIR}
          -DOUT=${VOMCTS_VIEWER_TEMPLATE} -P ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer.css
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.html ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.js
          ${VOMCTS_UPLOT_DIR}/dist/uPlot.iife.min.js ${VOMCTS_UPLOT_DIR}/dist/uPlot.min.css
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Inlining the viewer pages (render/web)" VERBATIM)
add_library(web_viewer STATIC viewer_data.cpp ${VOMCTS_VIEWER_TEMPLATE})
target_link_libraries(web_viewer PUBLIC core sim PRIVATE $<BUILD_INTERFACE:vomcts_warnings>)
