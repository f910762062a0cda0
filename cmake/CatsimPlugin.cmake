# catsim_add_plugin(NAME <name> SOURCES <src...> [MANIFEST <file>] [LINK <targets...>] [NO_INSTALL]
#                   [OUTPUT_DIR <dir>])
#
# Builds a plugin library `libcatsim_<name>.so` and puts it next to a copy of
# its manifest in <OUTPUT_DIR>/<name>/ (default: ${CATSIM_PLUGIN_BUILD_DIR},
# else ${CMAKE_BINARY_DIR}/plugins), which is a folder the host can search
# (CATSIM_PLUGIN_PATH). The manifest's `library:` must say catsim_<name>.
#
# Unless NO_INSTALL, `cmake --install` puts the library and its manifest in
# <prefix>/${CATSIM_PLUGIN_INSTALL_DIR}/<name>/ (<libdir>/catsim/plugins/<name>):
# installed into catsim's own prefix, the installed catsim-host finds it with no
# environment variable.
function(catsim_add_plugin)
  cmake_parse_arguments(P "NO_INSTALL" "NAME;MANIFEST;OUTPUT_DIR" "SOURCES;LINK" ${ARGN})
  if(NOT P_NAME OR NOT P_SOURCES)
    message(FATAL_ERROR "catsim_add_plugin needs NAME and SOURCES")
  endif()
  if(NOT P_MANIFEST)
    set(P_MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/manifest.yaml)
  endif()
  if(NOT P_OUTPUT_DIR)
    if(CATSIM_PLUGIN_BUILD_DIR)
      set(P_OUTPUT_DIR ${CATSIM_PLUGIN_BUILD_DIR})
    else()
      set(P_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
    endif()
  endif()
  if(NOT CATSIM_PLUGIN_INSTALL_DIR)
    message(FATAL_ERROR "catsim_add_plugin: CATSIM_PLUGIN_INSTALL_DIR is not set (use find_package(catsim))")
  endif()
  set(target catsim_${P_NAME})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE catsim::sdk ${P_LINK})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR}/${P_NAME}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib"
    # <libdir>/catsim/plugins/<name>/ -> <libdir>: catsim::bag, catsim::plot
    INSTALL_RPATH "$ORIGIN/../../..")
  if(CATSIM_IN_TREE_BUILD)
    # catsim's own plugins: build/plugins/<name>/ -> build/lib as well, and built with it (CMake's
    # build RUNPATH ends in empty entries, which the loader reads as the working directory)
    set_property(TARGET ${target} APPEND PROPERTY INSTALL_RPATH "$ORIGIN/../../lib")
    set_target_properties(${target} PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
  endif()
  configure_file(${P_MANIFEST} ${P_OUTPUT_DIR}/${P_NAME}/manifest.yaml COPYONLY)
  if(NOT P_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${CATSIM_PLUGIN_INSTALL_DIR}/${P_NAME})
    install(FILES ${P_MANIFEST} DESTINATION ${CATSIM_PLUGIN_INSTALL_DIR}/${P_NAME} RENAME manifest.yaml)
  endif()
endfunction()
