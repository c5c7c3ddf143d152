cmake_minimum_required(VERSION 3.25)
project(vomcts VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(VOMCTS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VOMCTS_BUILD_RENDER "Build the OSMesa renderer" ON)
# The Python package (python/, docs/python.md): on when pybind11 and NumPy
# are found for Python_EXECUTABLE. Debian's interpreter by default: `python3`
# on PATH may be another one without NumPy (a pyenv shim, say).
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the vomcts package is built for")
find_package(Python 3.9 COMPONENTS Interpreter Development NumPy)
find_package(pybind11 CONFIG QUIET)
set(VOMCTS_PYTHON_DEFAULT OFF)
if(Python_FOUND AND Python_NumPy_FOUND AND pybind11_FOUND)
  set(VOMCTS_PYTHON_DEFAULT ON)
endif()
option(VOMCTS_PYTHON "Build the vomcts Python package into build/python/vomcts" ${VOMCTS_PYTHON_DEFAULT})

# Warnings apply to our targets only (third-party headers are SYSTEM includes).
add_library(vomcts_warnings INTERFACE)
target_compile_options(vomcts_warnings INTERFACE -Wall -Wextra -Wpedantic)
option(VOMCTS_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments everything)" OFF)
if(VOMCTS_FUZZ)
  # Coverage instrumentation for every target; libFuzzer's main links only into fuzz/.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VOMCTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Lets a test run a smaller sample of a pure-arithmetic sweep under the
  # sanitizers (same code paths, a tenth of the repetitions).
  add_compile_definitions(VOMCTS_SANITIZED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

add_compile_definitions(VOMCTS_VERSION="${PROJECT_VERSION}")
# The same version for installed headers (core/version.hpp).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/core/version.hpp @ONLY)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(VomctsInstall)

add_subdirectory(core)
add_subdirectory(planners)
add_subdirectory(sim)
add_subdirectory(plugin)
add_subdirectory(sweep)
if(VOMCTS_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(render/web)  # the browser viewer (no OpenGL: built with or without the renderer)
add_subdirectory(tools)
if(VOMCTS_PYTHON)
  if(VOMCTS_SANITIZE)
    message(STATUS "vomcts: the Python package is not built with the sanitizers (an ASan extension cannot load into an uninstrumented interpreter)")
    set(VOMCTS_PYTHON OFF)
  else()
    add_subdirectory(python)
  endif()
endif()
if(VOMCTS_FUZZ)
  add_subdirectory(fuzz)
endif()
# The out-of-tree example, built here too against the in-tree targets.
add_subdirectory(examples/cpp_planner)

# The CMake package: find_package(vomcts 0.2 CONFIG) from an install prefix.
include(CMakePackageConfigHelpers)
set(VOMCTS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vomcts)
install(EXPORT vomctsTargets NAMESPACE vomcts:: DESTINATION ${VOMCTS_CMAKE_DIR})
configure_package_config_file(cmake/vomctsConfig.cmake.in ${PROJECT_BINARY_DIR}/vomctsConfig.cmake
                              INSTALL_DESTINATION ${VOMCTS_CMAKE_DIR})
# 0.2.x promises the same API within a minor series only while the major is 0.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vomctsConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vomctsConfig.cmake ${PROJECT_BINARY_DIR}/vomctsConfigVersion.cmake
        DESTINATION ${VOMCTS_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/include/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vomcts/core)
install(FILES docs/sdk.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/cpp_planner DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

include(VomctsPackage)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
