// Negative cases (expect = "fail"): the driver draws the case as written, while the reference
// and its band are rendered from a copy with one parameter changed by a small amount. A
// driver image that still falls inside the band shows that the suite cannot tell the two
// apart (an unexpected pass); one outside it shows that the change is detected.
//
// The keys of a case's [perturb] table are listed, with their values, in docs/cases.md, and
// perturbableKeys() names them; docs/coverage.md proves each one matters. A key is a path into
// the case ("lights.<i>.diffuse", "objects.<i>.texture.wrap_s", "depth_func") or into the
// API's conventions ("provoking_vertex", "viewport_flip_y"). The values are the case file's.
#pragma once

#include <string>
#include <vector>

#include "case.h"
#include "precision.h"
#include "result.h"

namespace shadecheck {

// Every key's pattern, "<i>" standing for an index into the case's lights or objects.
std::vector<std::string> perturbableKeys();
// A key's pattern: "lights.2.diffuse" -> "lights.<i>.diffuse"; other keys unchanged.
std::string keyPattern(const std::string& key);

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

// Whether the reference is drawn upside down (viewport_flip_y): renderPerturbedReference
// (pipeline.h) mirrors its band image top to bottom.
bool flipsViewport(const Case& c);

}  // namespace shadecheck
