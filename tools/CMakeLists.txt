add_subdirectory(catsim-topic)
add_subdirectory(catsim-bag)
add_subdirectory(catsim-plot)
add_subdirectory(catsim-sweep)
