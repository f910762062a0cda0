find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
catsim_add_plugin(NAME camera SOURCES src/camera.cpp src/renderer.cpp LINK catsim::scene OpenGL::OpenGL OpenGL::EGL)
