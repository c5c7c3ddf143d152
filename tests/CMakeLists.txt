# One GoogleTest binary per source folder; test files mirror the sources
# (tests/core/geometry_test.cpp tests core/geometry.cpp, and so on).
include(GoogleTest)

function(vomcts_test_binary folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main vomcts_warnings)
  target_compile_definitions(${target} PRIVATE
    VOMCTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOMCTS_BINARY="$<TARGET_FILE:vomcts>")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endfunction()

vomcts_test_binary(core core)
vomcts_test_binary(planners planners sim)
vomcts_test_binary(sim sim planners)
if(VOMCTS_BUILD_RENDER)
  vomcts_test_binary(render render sim)
endif()
vomcts_test_binary(tools sim planners)
vomcts_test_binary(sweep sweep)
vomcts_test_binary(viewer web_viewer)

# Plugins that must be refused, one per mistake (tests/plugin/plugins/).
set(VOMCTS_BAD_PLUGINS old_abi no_entry clash factory_throws register_throws partly_bad
    plan_throws bad_param_name doc_control)
set(VOMCTS_BAD_PLUGIN_DEFS "")
foreach(kind ${VOMCTS_BAD_PLUGINS})
  add_library(bad_plugin_${kind} MODULE plugin/plugins/bad_plugins.cpp)
  string(TOUPPER ${kind} upper)
  target_compile_definitions(bad_plugin_${kind} PRIVATE VOMCTS_TEST_${upper}=1)
  target_link_libraries(bad_plugin_${kind} PRIVATE core)
  list(APPEND VOMCTS_BAD_PLUGIN_DEFS "VOMCTS_BAD_PLUGIN_${upper}=\"$<TARGET_FILE:bad_plugin_${kind}>\"")
endforeach()
vomcts_test_binary(plugin plugin)
target_compile_definitions(plugin_tests PRIVATE ${VOMCTS_BAD_PLUGIN_DEFS}
  VOMCTS_EXAMPLE_PLUGIN="$<TARGET_FILE:example_planner>")
add_dependencies(plugin_tests vomcts example_planner)
# The sweep's rerun commands are checked on a plugin planner's cells too.
target_compile_definitions(sweep_tests PRIVATE VOMCTS_EXAMPLE_PLUGIN="$<TARGET_FILE:example_planner>")
add_dependencies(sweep_tests vomcts example_planner)
foreach(kind ${VOMCTS_BAD_PLUGINS})
  add_dependencies(plugin_tests bad_plugin_${kind})
endforeach()

# The SDK as a user meets it (docs/sdk.md): install the build into a
# temporary prefix, build examples/cpp_planner there as a separate project,
# run it through the installed vomcts; build the .deb, unpack it, run it.
# Labelled sdk: `ctest -L sdk` runs just these, `-LE sdk` everything else.
add_test(NAME sdk_install_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/install_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME sdk_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk_install_example sdk_deb PROPERTIES LABELS sdk TIMEOUT 600 RESOURCE_LOCK sdk_cpu)

# The link lines keep Box2D out of core and planners; this keeps its headers out too.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)

# The shipped regression cases (scenarios/regression/*.yaml, docs/regression.md):
# `vomcts test` as a user's CI would run it.
add_test(NAME regression
         COMMAND vomcts test ${PROJECT_SOURCE_DIR}/scenarios/regression --jobs 2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression PROPERTIES LABELS regression TIMEOUT 600)

# The hostile-input suite (tests/hostile/run.sh, docs/hardening.md): every
# case file through every command that reads it, under a memory and a time limit.
# The second argument: the folder of the test plugins (tests/plugin/plugins), for the plugin cases.
add_test(NAME hostile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run.sh $<TARGET_FILE:vomcts>
         $<TARGET_FILE_DIR:bad_plugin_plan_throws> $<TARGET_FILE:example_planner>)
set_tests_properties(hostile PROPERTIES LABELS hostile TIMEOUT 900)
if(VOMCTS_SANITIZE)
  set_tests_properties(hostile PROPERTIES ENVIRONMENT VOMCTS_HOSTILE_NO_VLIMIT=1)
endif()

# The docs as a test (tests/docs/run_docs.py, docs/docs_tests.md): the examples of README.md, docs/*.md
# and examples/*/README.md marked `sh test` run in a scratch copy of the checkout, spec and expect: YAML
# blocks load, links resolve, defaults tables match `vomcts planners`. Label docs: `ctest -L docs`.
add_test(NAME docs
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_docs.py --source ${PROJECT_SOURCE_DIR}
                 --build ${PROJECT_BINARY_DIR} --vomcts $<TARGET_FILE:vomcts>)
set_tests_properties(docs PROPERTIES LABELS docs TIMEOUT 300)
if(VOMCTS_SANITIZE)  # the same examples, 5-10 times slower
  set_tests_properties(docs PROPERTIES TIMEOUT 900 ENVIRONMENT VOMCTS_DOCS_TIMEOUT_SCALE=8)
endif()

# The Python package (python/, docs/python.md): pytest with the interpreter
# the extension was built for, and the two examples at quick settings.
# Labelled python; the sanitizer run leaves the label out (an ASan-built
# extension cannot load into an uninstrumented interpreter).
if(VOMCTS_PYTHON)
  set(VOMCTS_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "VOMCTS_BINARY=$<TARGET_FILE:vomcts>"
      "VOMCTS_BUILD_DIR=${PROJECT_BINARY_DIR}")
  add_test(NAME python
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME python_example_my_planner
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/my_planner.py
                   --seeds 2 --max-steps 15 --jobs 2
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME python_example_gym_loop
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/gym_loop.py
                   --steps 8 --size 160 --out ${PROJECT_BINARY_DIR}/python_example_gym_loop.gif
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python python_example_my_planner python_example_gym_loop PROPERTIES
                       LABELS python TIMEOUT 300 ENVIRONMENT "${VOMCTS_PY_ENV}")
  set_tests_properties(python_example_my_planner PROPERTIES PASS_REGULAR_EXPRESSION "repulsive")
  set_tests_properties(python_example_gym_loop PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*gif")
endif()

# The browser viewer (tests/viewer, docs/viewer.md): `vomcts view` pages in
# headless Chromium (scripts/setup.sh installs it, so this never skips).
add_test(NAME viewer COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/viewer
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer PROPERTIES LABELS viewer TIMEOUT 600 ENVIRONMENT "VOMCTS_BINARY=$<TARGET_FILE:vomcts>")
