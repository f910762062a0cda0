catsim_add_plugin(NAME follower_stopper SOURCES src/follower_stopper.cpp)
