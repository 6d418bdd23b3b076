#include "trace.h"

#include "camera.h"
#include "perturbation.h"

namespace shadecheck {

namespace {

// The first vertex of primitive `sequence` (a triangle of GL_TRIANGLES in draw order, as
// renderReference numbers them), or none.
std::optional<std::size_t> firstVertexOf(const SceneGeometry& geometry, std::size_t sequence) {
    std::size_t n = 0;
    for (const Draw& d : geometry.draws)
        for (std::size_t i = d.firstVertex; i + 2 < d.firstVertex + d.vertexCount; i += 3)
            if (n++ == sequence) return i;
    return std::nullopt;
}

// A vertex's lighting for the fragment's facing, through lightVertex itself.
VertexTrace vertexTrace(const Case& c, const VertexStage& stage, const Object& object,
                        const Vertex& v, std::size_t index, bool front,
                        const PrecisionProfile& precision) {
    VertexTrace t;
    t.index = index;
    const double eps = precision.relativeError;
    t.eye = eyeVertex(v, stage.camera.eyeFromWorld, normalMatrix(stage.camera.eyeFromWorld), eps);
    const ClipVertex& cv = stage.at(index);
    t.shade = front ? cv.front : cv.back;
    t.clip = cv.clip;
    t.lit = c.render.lighting && c.render.shadeModel != ShadeModel::phong;
    if (!t.lit) return t;
    // As runVertexStage lights it: the back face with the back material and -n (2.14.1).
    const Material& m = front || !object.backMaterial ? object.material : *object.backMaterial;
    const double sign = front ? 1.0 : -1.0;
    const LightingOptions options = LightingOptions::of(c.render);
    lightVertex<double>(m, c.lightModel, stage.lights, t.eye.p, t.eye.n * sign, 0.0, options,
                        &t.terms);
    lightVertex<Interval>(m, c.lightModel, stage.lights, t.eye.pBand, t.eye.nBand * Interval(sign),
                          eps, options, &t.termsBand);
    return t;
}

}  // namespace

Result<PixelTrace> tracePixel(const Case& original, const SceneGeometry& geometry,
                              const PrecisionProfile& profile, int x, int y) {
    if (x < 0 || y < 0 || x >= original.width || y >= original.height)
        return Error{"pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") is outside the " + std::to_string(original.width) + "x" +
                     std::to_string(original.height) + " image"};
    // The band `run` judges by: the perturbed case and profile (renderPerturbedReference).
    const Case c = perturbedReference(original);
    PixelTrace t;
    t.x = x;
    t.y = y;
    t.width = c.width;
    t.height = c.height;
    t.precision = perturbedPrecision(original, profile);
    t.perturbation = perturbationDescription(original);

    const VertexStage stage = runVertexStage(c, geometry, t.precision);
    t.raster = traceReferencePixel(c, geometry, stage, t.precision, x, c.height - 1 - y);
    const FragmentStage fragments(c, stage.lights, t.precision);
    for (const TracedFragment& f : t.raster.fragments) {
        FragmentExplanation e;
        e.raster = f;
        const Object& object = c.objects[f.objectIndex];
        if (std::optional<std::size_t> first = firstVertexOf(geometry, f.sequence))
            for (std::size_t k = 0; k < 3; ++k)
                e.vertices[k] = vertexTrace(c, stage, object, geometry.vertices[*first + k],
                                            *first + k, f.front, t.precision);
        e.provoking =
            t.precision.provokingVertex == PrecisionProfile::ProvokingVertex::last ? 2 : 0;
        // The fragment stage again on the rasterizer's own inputs, with its trace.
        fragments.nominal(object, f.front, f.f, f.fx, f.fy, &e.stages);
        fragments.band(object, f.front, f.f, f.fx, f.fy, t.raster.positionError, &e.stages);
        t.fragments.push_back(std::move(e));
    }
    t.reference = c;
    return t;
}

}  // namespace shadecheck
