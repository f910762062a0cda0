add_subdirectory(catsim-topic)
