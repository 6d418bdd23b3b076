// Geometry generated once from a case: one list of float32 vertices that every backend
// draws unchanged, so that differences between images come from the pipelines alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "case.h"

namespace shadecheck {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Interleaved, 48 bytes: what glVertexPointer & co. and a Vulkan vertex buffer read.
struct Vertex {
    float position[3];  // world space (the object's transform is applied)
    float normal[3];    // world space, unit length
    float texcoord[2];
    float color[4];
};
static_assert(sizeof(Vertex) == 48);

// A run of independent triangles (GL_TRIANGLES) drawn with one object's state.
struct Draw {
    std::size_t firstVertex = 0;
    std::size_t vertexCount = 0;  // a multiple of 3
    std::size_t objectIndex = 0;  // into Case::objects
};

struct SceneGeometry {
    std::vector<Vertex> vertices;
    std::vector<Draw> draws;
    // Per vertex, where buildGeometry made them: the first vertex of its draw made from the
    // same surface point (itself for that one), a copy of its bytes. Empty for geometry made
    // otherwise, whose equal vertices the vertex stage finds itself.
    std::vector<std::uint32_t> firstCopy;
};

// The lecture's torus surface, section 4 (object space, double precision).
Vec3d torusPoint(const Torus& t, double phi, double psi);  // Q(phi, psi)
Vec3d torusNormal(double phi, double psi);                 // n(phi, psi)

SceneGeometry buildGeometry(const Case& c);

}  // namespace shadecheck
