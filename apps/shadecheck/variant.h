// The ways the harness draws a case: as written (its conformance rows), and the Gouraud and
// Phong shadings of a lit mesh that the report's interpolation artefacts compare. A closed
// set, carried by every render request as a field.
#pragma once

#include <cstdint>

#include "case.h"

namespace shadecheck {

enum class Variant : std::uint8_t { asWritten, gouraud, phong };

// "as written", "gouraud", "phong".
const char* variantName(Variant v);

// The shade model of the case drawn as `v`: its own as written, else smooth (Gouraud) or
// phong.
ShadeModel shadeModelOf(const Case& c, Variant v);
// Whether drawing the case as `v` draws it as written: a view that is the case's own row.
bool drawsAsWritten(const Case& c, Variant v);
// The case drawn as `v`, with shadeModelOf(c, v). The shade model does not change the
// tessellation: the case's geometry serves every variant.
Case caseForVariant(const Case& c, Variant v);

// Whether the Gouraud/Phong comparison means something for the case: lighting on, a lit
// tessellated surface (torus, sphere or plane grid), no normal map (which Gouraud cannot
// express) and a positive case (a negative case's reference is perturbed on purpose).
bool hasInterpolationVariants(const Case& c);

}  // namespace shadecheck
