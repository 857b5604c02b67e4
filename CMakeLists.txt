cmake_minimum_required(VERSION 3.22)
project(terradyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TERRADYN_WERROR "Treat compiler warnings as errors" OFF)
option(TERRADYN_BUILD_TESTS "Build the tests" ON)
option(TERRADYN_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(TERRADYN_BUILD_APPS "Build the apps (build/bin)" ON)
# The Python package (pyproject.toml, scikit-build-core): only the plugin library and the package
# files, installed into site-packages/terradyn, linked to the build environment's mujoco wheel.
option(TERRADYN_PACKAGE "Build the Python package terradyn (skips apps, tests, benchmarks)" OFF)
if(TERRADYN_PACKAGE)
  set(TERRADYN_BUILD_APPS OFF)
  set(TERRADYN_BUILD_TESTS OFF)
  set(TERRADYN_BUILD_BENCHMARKS OFF)
  # scikit-build-core passes the build environment's interpreter, whose mujoco pyproject.toml pins.
  if(NOT Python_EXECUTABLE)
    message(FATAL_ERROR "terradyn: TERRADYN_PACKAGE needs Python_EXECUTABLE (set by scikit-build-core)")
  endif()
  set(TERRADYN_PYTHON "${Python_EXECUTABLE}" CACHE FILEPATH "" FORCE)
endif()

option(TERRADYN_SANITIZE "Build with AddressSanitizer (leak detection included) and UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(TERRADYN_WERROR)
  add_compile_options(-Werror)
endif()
# Every report is fatal (-fno-sanitize-recover), so a test with one fails; debug info and frame
# pointers for readable stacks. libmujoco itself is not instrumented, but ASan intercepts its
# allocations, so its leaks are reported too. scripts/test.sh runs the C++ tests with it.
if(TERRADYN_SANITIZE)
  set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all)
  # GCC 12's instrumentation makes -Wmaybe-uninitialized fire inside libstdc++ (std::regex's
  # std::function states): false positives; the -Werror build keeps checking the warning.
  add_compile_options(${_sanitize} -fno-omit-frame-pointer -g -Wno-maybe-uninitialized)
  add_link_options(${_sanitize})
endif()

# Everything lands in build/bin and build/lib; apps find the plugin as ../lib/libterradyn.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/TerradynMuJoCo.cmake)
include(cmake/TerradynEmbed.cmake)
# Binaries find exactly the libmujoco they were linked against without LD_LIBRARY_PATH.
set(CMAKE_BUILD_RPATH "${TERRADYN_MUJOCO_LIBDIR}")
set(CMAKE_INSTALL_RPATH "${TERRADYN_MUJOCO_LIBDIR}")
if(TERRADYN_PACKAGE)
  # site-packages/terradyn/libterradyn.so next to site-packages/mujoco/libmujoco.so.X.Y.Z (Python
  # has loaded that very file already when `import terradyn` imports mujoco first).
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../mujoco")
endif()

add_subdirectory(plugin)
if(TERRADYN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(TERRADYN_PACKAGE)
  add_subdirectory(python)
endif()
if(TERRADYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
