add_subdirectory(catsim-topic)
add_subdirectory(catsim-bag)
