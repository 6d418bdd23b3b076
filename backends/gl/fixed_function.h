// OpenGL 2.1 fixed-function drawing of a case, shared by every GL backend (OSMesa, EGL): the
// same calls (glLightfv, glMaterialfv, glShadeModel, glTexImage2D) on whatever context is
// current, so that a difference between two GL backends is a difference of their drivers.
// The caller makes a compatibility-profile context current on an RGBA8 color buffer with a
// depth buffer of the case's size, and reads the pixels back afterwards.
#pragma once

#include <optional>
#include <string>

#include "case.h"
#include "geometry.h"
#include "precision.h"
#include "result.h"

namespace shadecheck {

// What a context can draw: the largest viewport (or buffer) and texture it takes.
struct GlLimits {
    int maxWidth = 1;
    int maxHeight = 1;
    int maxTextureSize = 64;  // GL 2.1's minimum
};

// Why fixed function cannot express `c` (it needs the GLSL path), if it cannot.
std::optional<std::string> fixedFunctionUnsupported(const Case& c);

// Why `c` with `geometry` cannot be drawn under `limits` as given, on either path (fixed
// function or GLSL), if it cannot: checked before any GL call.
std::optional<std::string> fixedFunctionInvalid(const Case& c, const SceneGeometry& geometry,
                                                const GlLimits& limits);

// Draws `c` on the current context: clears errors left by earlier cases, sets every piece of
// state a case controls (and the fixed state it does not), clears, draws, and finishes. An
// Error names the first GL error or a texture the driver would not store in 8 bits.
Result<bool> drawFixedFunction(const Case& c, const SceneGeometry& geometry);

// The state both GL paths fix each case, at GL's initial values (GL 2.1 chapter 6) except
// dithering, which is off: an enabled dither may choose either neighbouring value (4.1.9)
// and the suite compares exact images. Per-fragment tests off, filled polygons, every mask
// open, depth range [0, 1] and GL_LESS, and the unpack layout paddedRows() writes.
void setSharedFixedState();

// The case's depth test (GL 2.1 section 4.1.6: glEnable(GL_DEPTH_TEST), glDepthFunc) and
// front face (2.14.1, glFrontFace), the same on both GL paths.
void setCaseRasterState(const RenderState& render);

// glGetString(name) of the current context, "" where it returns NULL.
std::string glString(unsigned int name);

// GL_INVALID_VALUE and the like, or the error's number in hex.
std::string glErrorName(unsigned int error);

// The first error recorded since the last call, as a GL_* name; nullopt when there is none.
std::optional<std::string> takeGlError();

// GL_MAX_TEXTURE_SIZE, at least GL 2.1's 64.
int queryMaxTextureSize();

// The precision the current context advertises: subpixel bits from GL_SUBPIXEL_BITS, color
// bits the least of GL_RED/GREEN/BLUE_BITS of the bound draw buffer, subtexel 8 (GL has no
// query; the caller's reason says why 8), the filtered value at the formats' 8 bits, relative
// error 1e-5, GL's last provoking vertex. The reasons the caller knows best (subpixel,
// subtexel, color: they depend on the driver and its buffer) are left empty; the others given.
PrecisionProfile queryFixedFunctionPrecision();

}  // namespace shadecheck
