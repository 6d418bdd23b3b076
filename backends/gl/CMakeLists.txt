# OpenGL through OSMesa (gl-llvmpipe, gl-softpipe). libOSMesa carries the GL entry points
# itself: link nothing else for GL here (a libOpenGL ahead of it would take the gl* calls).
add_library(shadecheck_gl STATIC osmesa_backend.cpp)
target_include_directories(shadecheck_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_gl PUBLIC shadecheck_reference PRIVATE PkgConfig::OSMESA)
