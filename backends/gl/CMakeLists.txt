# OpenGL through OSMesa (gl-llvmpipe, gl-softpipe) and through EGL (gl-zink): both are a
# GlBackend (gl_backend.cpp, on gl_core.cpp), drawing with fixed_function_path.cpp (path
# "fixed-function") and glsl_path.cpp (path "glsl", the GLSL it shares with Vulkan:
# backends/shaders); each keeps only how it makes its context current. libOSMesa carries the GL entry points itself and shares libglapi
# with Mesa's EGL driver: it must come BEFORE libEGL and libOpenGL on the link line, or a
# libOpenGL ahead of it takes the gl* calls and those on the OSMesa context silently do
# nothing (platform-notes.md). The gl* calls of the EGL backend resolve to libOSMesa's entry
# points too, which dispatch to whichever context is current in the thread.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_library(shadecheck_gl STATIC gl_core.cpp gl_framebuffer.cpp gl_texture.cpp
            fixed_function_path.cpp glsl_path.cpp gl_backend.cpp osmesa_backend.cpp egl_backend.cpp)
target_include_directories(shadecheck_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_gl PUBLIC shadecheck_reference shadecheck_drawability
                      PRIVATE shadecheck_shaders PkgConfig::OSMESA OpenGL::EGL OpenGL::OpenGL)
