// The reference pipeline, stage after stage: the vertex stage (per-vertex lighting and
// clipping, vertex_stage.h), rasterization with its coverage and depth decisions (raster.h)
// and the fragment stage (fragment.h), giving for every pixel the nominal value and the band
// of values a conformant implementation with the given precision may produce.
#pragma once

#include "band.h"
#include "case.h"
#include "geometry.h"
#include "precision.h"

namespace shadecheck {

BandImage renderReference(const Case& c, const SceneGeometry& geometry,
                          const PrecisionProfile& precision);

// The correctly rounded nominal image alone: the pixels of renderReference(...).nominalImage(),
// without the band's interval arithmetic, shared edges or band pass.
Image renderNominal(const Case& c, const SceneGeometry& geometry,
                    const PrecisionProfile& precision);

// renderReference of the case and profile a negative case's reference is drawn from (every
// perturbation applied, perturbation.h), mirrored top to bottom under viewport_flip_y; the
// same as renderReference for a case without perturbations. No perturbable key changes the
// geometry, so the case's own geometry serves.
BandImage renderPerturbedReference(const Case& c, const SceneGeometry& geometry,
                                   const PrecisionProfile& precision);

}  // namespace shadecheck
