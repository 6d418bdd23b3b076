// The GLSL path of every GL backend (OSMesa, EGL): a case drawn by one GLSL 3.30 program that
// implements fixed-function GL 2.1's lighting and texturing, and what fixed function cannot
// express (Phong shading, normal maps, affine texture coordinates, the lecture's variants).
// The program is the Vulkan backend's (backends/shaders: scene.glsl, fixed_vertex.glsl,
// fixed_fragment.glsl) under a GL prologue of macros, fed the same std140 block
// (scene_block.h), so that the two APIs draw the same state with the same code.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "case.h"
#include "geometry.h"
#include "result.h"

namespace shadecheck {

// One linked program on the current context, deleted with the context.
struct GlslProgram {
    unsigned int name = 0;
};

// Compiles the vertex and fragment stages, each the concatenation of its sources, and links
// them; vertex inputs 0..3 are position, normal, texcoord and color, the block "Scene" is at
// uniform buffer binding 0, colorTexture on texture unit 0 and normalTexture on unit 1. An
// Error carries the stage and the info log; nothing is left behind on failure.
Result<GlslProgram> compileGlslProgram(const std::vector<std::string>& vertexSources,
                                       const std::vector<std::string>& fragmentSources);

// The shared GLSL under the GL prologue: the sources compileGlslProgram takes for this path.
std::vector<std::string> glslVertexSources();
std::vector<std::string> glslFragmentSources();

// The GLSL path of one context: the program, compiled and linked on the first draw and kept
// for every later case (a failure is kept too, and returned for every case); the buffers and
// textures of a case are created and deleted within draw().
class GlslPath {
  public:
    // Draws `c` on the current context, which the caller made current on an RGBA8 color
    // buffer with a depth buffer of the case's size (checkDrawable passed first): sets
    // every piece of state a case controls and the fixed state it does not, clears, draws,
    // and finishes; leaves program, vertex array, buffers and textures unbound for the
    // fixed-function path. An Error names the first GL error.
    Result<void> draw(const Case& c, const SceneGeometry& geometry);

  private:
    std::optional<Result<GlslProgram>> program_;
};

}  // namespace shadecheck
