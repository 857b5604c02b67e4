# Locates MuJoCo and defines the imported target terradyn::mujoco plus TERRADYN_MUJOCO_LIBDIR
# (the folder holding the libmujoco that everything links to, used as the run-time search path).
#
# Looked for, first match wins:
#   1. MUJOCO_DIR=<folder>: an official release folder (include/mujoco/mujoco.h, lib/libmujoco.so*)
#      or an installed CMake package (a folder with mujocoConfig.cmake below it).
#   2. mujoco_DIR=<folder with mujocoConfig.cmake>: find_package(mujoco CONFIG).
#   3. The Python package of TERRADYN_PYTHON (default: the project's .venv): site-packages/mujoco
#      holds libmujoco.so.X.Y.Z and include/. Linking to that very file means the plugin and
#      Python share one libmujoco, so a plugin loaded from Python registers where Python looks.

set(MUJOCO_DIR "" CACHE PATH "MuJoCo release folder or CMake package prefix (optional)")
set(TERRADYN_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
    "Python whose mujoco package provides libmujoco and headers")

function(_terradyn_mujoco_from_files incdir lib origin)
  if(NOT EXISTS "${incdir}/mujoco/mujoco.h" OR NOT EXISTS "${incdir}/mujoco/mjplugin.h")
    message(FATAL_ERROR "terradyn: ${origin}: no mujoco/mujoco.h with mjplugin.h under ${incdir}")
  endif()
  add_library(terradyn::mujoco SHARED IMPORTED GLOBAL)
  set_target_properties(terradyn::mujoco PROPERTIES
    IMPORTED_LOCATION "${lib}"
    INTERFACE_INCLUDE_DIRECTORIES "${incdir}")
  get_filename_component(libdir "${lib}" DIRECTORY)
  set(TERRADYN_MUJOCO_LIBDIR "${libdir}" PARENT_SCOPE)
  set(TERRADYN_MUJOCO_INCLUDE "${incdir}" PARENT_SCOPE)
  message(STATUS "terradyn: MuJoCo from ${origin}: ${lib}")
endfunction()

function(_terradyn_mujoco_from_package)
  find_package(mujoco CONFIG REQUIRED ${ARGN})
  add_library(terradyn::mujoco INTERFACE IMPORTED GLOBAL)
  target_link_libraries(terradyn::mujoco INTERFACE mujoco::mujoco)
  get_target_property(loc mujoco::mujoco LOCATION)
  get_filename_component(libdir "${loc}" DIRECTORY)
  get_target_property(inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(TERRADYN_MUJOCO_LIBDIR "${libdir}" PARENT_SCOPE)
  set(TERRADYN_MUJOCO_INCLUDE "${inc}" PARENT_SCOPE)
  message(STATUS "terradyn: MuJoCo from CMake package: ${loc}")
endfunction()

if(MUJOCO_DIR)
  file(GLOB_RECURSE _cfg "${MUJOCO_DIR}/mujocoConfig.cmake")
  if(_cfg)
    list(GET _cfg 0 _cfg0)
    get_filename_component(_cfgdir "${_cfg0}" DIRECTORY)
    _terradyn_mujoco_from_package(PATHS "${_cfgdir}" NO_DEFAULT_PATH)
  else()
    file(GLOB _libs "${MUJOCO_DIR}/lib/libmujoco.so*" "${MUJOCO_DIR}/lib/libmujoco*.dylib")
    if(NOT _libs)
      message(FATAL_ERROR "terradyn: MUJOCO_DIR=${MUJOCO_DIR} has neither lib/libmujoco.so* "
                          "nor a mujocoConfig.cmake")
    endif()
    list(SORT _libs)
    list(GET _libs 0 _lib)
    _terradyn_mujoco_from_files("${MUJOCO_DIR}/include" "${_lib}" "MUJOCO_DIR")
  endif()
elseif(mujoco_DIR)
  _terradyn_mujoco_from_package()
else()
  if(NOT EXISTS "${TERRADYN_PYTHON}")
    message(FATAL_ERROR "terradyn: no MuJoCo found. Run scripts/setup.sh (creates .venv with the "
                        "pinned mujoco wheel), or pass -DMUJOCO_DIR=<release folder> or "
                        "-Dmujoco_DIR=<folder with mujocoConfig.cmake>.")
  endif()
  execute_process(
    COMMAND "${TERRADYN_PYTHON}" -c
      "import mujoco, os; print(os.path.dirname(mujoco.__file__)); print(mujoco.__version__)"
    OUTPUT_VARIABLE _out RESULT_VARIABLE _rc ERROR_VARIABLE _err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "terradyn: ${TERRADYN_PYTHON} cannot import mujoco: ${_err}")
  endif()
  string(REPLACE "\n" ";" _out "${_out}")
  list(GET _out 0 _pkgdir)
  list(GET _out 1 _ver)
  set(TERRADYN_MUJOCO_PY_VERSION "${_ver}")  # the mujoco wheel's version (python/CMakeLists.txt)
  # The wheel ships only the versioned file; its SONAME is that same name.
  set(_lib "${_pkgdir}/libmujoco.so.${_ver}")
  if(NOT EXISTS "${_lib}")
    file(GLOB _lib "${_pkgdir}/libmujoco.so.*" "${_pkgdir}/libmujoco.*.dylib")
    if(NOT _lib)
      message(FATAL_ERROR "terradyn: no libmujoco in ${_pkgdir} (mujoco ${_ver})")
    endif()
    list(GET _lib 0 _lib)
  endif()
  _terradyn_mujoco_from_files("${_pkgdir}/include" "${_lib}" "Python mujoco ${_ver}")
endif()
