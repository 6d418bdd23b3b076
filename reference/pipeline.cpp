#include "pipeline.h"

#include "perturbation.h"
#include "raster.h"
#include "vertex_stage.h"

namespace shadecheck {

BandImage renderReference(const Case& c, const SceneGeometry& geometry,
                          const PrecisionProfile& precision) {
    return rasterize(c, geometry, runVertexStage(c, geometry, precision), precision);
}

Image renderNominal(const Case& c, const SceneGeometry& geometry,
                    const PrecisionProfile& precision) {
    return rasterizeNominal(c, geometry, runVertexStage(c, geometry, precision, Bands::off),
                            precision);
}

BandImage renderPerturbedReference(const Case& c, const SceneGeometry& geometry,
                                   const PrecisionProfile& precision) {
    if (c.perturbations.empty()) return renderReference(c, geometry, precision);
    BandImage band =
        renderReference(perturbedReference(c), geometry, perturbedPrecision(c, precision));
    if (flipsViewport(c)) flipRows(band);
    return band;
}

}  // namespace shadecheck
