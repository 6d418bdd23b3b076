// The vertex stage of the reference: transform, per-vertex lighting (nominal and band),
// and clipping. Everything a vertex carries is linear in clip space, so clipping and
// perspective-correct interpolation treat all attributes alike.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "camera.h"
#include "case.h"
#include "edges.h"
#include "geometry.h"
#include "lighting.h"
#include "precision.h"
#include "shade.h"

namespace shadecheck {

struct ClipVertex {
    Vec4d clip;
    Shade front, back;  // lit per vertex (flat, smooth); unused by phong
    Vec3d pEye;         // phong: interpolated and lit per fragment
    Vec3d nEye;
    Vec2d texcoord;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t);

// Clips a polygon against the near (z >= -w) and far (z <= w) planes (GL 2.1 section 2.12).
// With affine texture coordinates a new vertex takes the coordinate that keeps it linear in
// screen space along the original edge (Vulkan's and GL 3's rule for noperspective).
std::vector<ClipVertex> clipNearFar(
    std::vector<ClipVertex> polygon,
    TexcoordInterpolation texcoords = TexcoordInterpolation::perspective);

struct VertexStage {
    // Moved, never copied: `window` points into `vertices`.
    VertexStage() = default;
    VertexStage(VertexStage&&) = default;
    VertexStage& operator=(VertexStage&&) = default;
    VertexStage(const VertexStage&) = delete;
    VertexStage& operator=(const VertexStage&) = delete;

    CameraMatrices camera;
    std::vector<EyeSpaceLight> lights;  // in eye space
    // One per distinct vertex of an object: the triangles of a mesh share most of their
    // vertices (a torus's grid point is in six), and each is transformed and lit once.
    std::vector<ClipVertex> vertices;
    std::vector<std::uint32_t> vertexOf;  // per geometry vertex, into `vertices`
    // Per distinct vertex, where it lies in window space (windowFromClip of its clip
    // position, the case's viewport), its attributes those of `vertices`: once per vertex
    // rather than once for each of its triangles. A vertex clipping makes has its own.
    std::vector<WindowVertex> window;

    const ClipVertex& at(std::size_t geometryVertex) const {
        return vertices[vertexOf[geometryVertex]];
    }
};

// Whether the vertex stage computes the band (Interval lighting) beside the nominal value.
enum class Bands : bool { off, on };

// A vertex as the lighting equation takes it: its eye-space position and unit normal
// (GL_NORMALIZE), nominal and as the band's intervals.
struct EyeVertex {
    Vec3d p, n;
    Vec3<Interval> pBand, nBand;
};
EyeVertex eyeVertex(const Vertex& v, const glm::dmat4& eyeFromWorld,
                    const glm::dmat3& normalFromWorld, double eps);

// With Bands::off each Shade's band is left empty: only the nominal values are computed.
VertexStage runVertexStage(const Case& c, const SceneGeometry& geometry,
                           const PrecisionProfile& precision, Bands bands = Bands::on);

}  // namespace shadecheck
