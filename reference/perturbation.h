// Negative cases (expect = "fail"): the driver draws the case as written, while the reference
// and its band are rendered from a copy with one parameter changed by a small amount. A
// driver image that still falls inside the band shows that the suite cannot tell the two
// apart (an unexpected pass); one outside it shows that the change is detected.
//
// The keys of a case's [perturb] table (docs/cases.md):
//   "objects.<i>.material.shininess"        number, [0, 4096]
//   "objects.<i>.texture.min_filter"        "nearest" or "linear" (also mag_filter)
//   "lights.<i>.spot_cutoff"                number, [0, 90] or 180
//   "lights.<i>.spot_exponent"              number, [0, 128]
//   "lights.<i>.constant_attenuation"       number, >= 0 (also linear_, quadratic_)
//   "lights.<i>.position_scale"             number, > 0: the position's x, y, z times it
//   "provoking_vertex"                      "first" or "last": the vertex whose color a
//                                           flat-shaded triangle takes in the reference
#pragma once

#include <string>

#include "band.h"
#include "case.h"
#include "geometry.h"
#include "precision.h"
#include "result.h"

namespace shadecheck {

// Applies one perturbation to a case and to the precision profile that will judge it;
// returns what changed, "objects.0.material.shininess 32 -> 33", or an Error (an unknown
// key, an index past the case's lights or objects, a value of the wrong type or range).
Result<std::string> applyPerturbation(const Perturbation& p, Case& c, PrecisionProfile& precision);

// The case as the reference renders it: every perturbation applied, in order. The parser
// has checked them (parseCaseText), so none fails here; an unchecked one is skipped.
Case perturbedReference(const Case& c);
// The profile the reference renders with (only provoking_vertex changes it).
PrecisionProfile perturbedPrecision(const Case& c, const PrecisionProfile& precision);
// What the perturbations change, "; "-separated; "" for a case without any.
std::string perturbationDescription(const Case& c);

// renderReference (raster.h) of the perturbed case and profile; the same as renderReference
// for a case without perturbations. No perturbable key changes the geometry, so the case's
// own geometry serves.
BandImage renderPerturbedReference(const Case& c, const SceneGeometry& geometry,
                                   const PrecisionProfile& precision);

}  // namespace shadecheck
