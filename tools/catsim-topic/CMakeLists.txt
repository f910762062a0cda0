add_executable(catsim-topic catsim_topic.cpp)
target_link_libraries(catsim-topic PRIVATE catsim_client)
install(TARGETS catsim-topic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
