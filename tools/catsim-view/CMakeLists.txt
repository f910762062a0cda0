# catsim-view: the server (C++, Boost.Beast) and its page (built by esbuild from the
# npm packages that tools/setup.sh installs into web/node_modules).
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_executable(catsim-view main.cpp server.cpp live.cpp bag.cpp)
target_link_libraries(catsim-view PRIVATE catsim_client catsim::bag catsim::world nlohmann_json::nlohmann_json Boost::headers
                                          Threads::Threads)
install(TARGETS catsim-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the page: into <build>/share/catsim/view, where catsim-view looks beside its bin/
set(CATSIM_VIEW_PAGE ${CMAKE_BINARY_DIR}/share/catsim/view)
set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
find_program(NODE node)
if(NODE AND EXISTS ${web}/node_modules/three)
  file(GLOB page_sources CONFIGURE_DEPENDS ${web}/src/*)
  add_custom_command(
    OUTPUT ${CATSIM_VIEW_PAGE}/index.html ${CATSIM_VIEW_PAGE}/main.js
    COMMAND ${NODE} ${web}/build.mjs ${CATSIM_VIEW_PAGE}
    DEPENDS ${page_sources} ${web}/build.mjs ${web}/package-lock.json
    WORKING_DIRECTORY ${web}
    COMMENT "catsim-view: building the page (esbuild)")
  add_custom_target(catsim-view-page ALL DEPENDS ${CATSIM_VIEW_PAGE}/index.html)
  install(DIRECTORY ${CATSIM_VIEW_PAGE}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/catsim/view)
  set(CATSIM_VIEW_PAGE_BUILT ON CACHE INTERNAL "")
else()
  message(STATUS "catsim-view: no page (node or ${web}/node_modules missing: npm ci there, as tools/setup.sh does)")
  set(CATSIM_VIEW_PAGE_BUILT OFF CACHE INTERNAL "")
endif()
