# plugins that exist only to prove the kernel (never installed); tests of the real plugins
# are in ../plugins/<name>/
set(CATSIM_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/kernel_plugins CACHE INTERNAL "")
foreach(p counter probe noop bad_api no_symbol state_dump slow listener spread)
  catsim_add_plugin(NAME ${p} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${p}/${p}.cpp
                    MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/${p}/manifest.yaml
                    OUTPUT_DIR ${CATSIM_TEST_PLUGIN_DIR} NO_INSTALL)
endforeach()
# the noop class behind a manifest that asks for another phase
add_library(catsim_noop_as_sensor MODULE ${CMAKE_CURRENT_SOURCE_DIR}/noop/noop.cpp)
target_link_libraries(catsim_noop_as_sensor PRIVATE catsim::sdk)
set_target_properties(catsim_noop_as_sensor PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CATSIM_TEST_PLUGIN_DIR}/wrong_phase
                      CXX_VISIBILITY_PRESET hidden)
configure_file(wrong_phase/manifest.yaml ${CATSIM_TEST_PLUGIN_DIR}/wrong_phase/manifest.yaml COPYONLY)
# a "library" that is a text file
configure_file(corrupt/manifest.yaml ${CATSIM_TEST_PLUGIN_DIR}/corrupt/manifest.yaml COPYONLY)
file(WRITE ${CATSIM_TEST_PLUGIN_DIR}/corrupt/libcatsim_corrupt.so "this is not an ELF file\n")
