// What every GL backend (OSMesa, EGL) and both GL paths (fixed function, GLSL) share on the
// current context, whichever made it current: its strings and errors, the state both paths
// fix, its limits and precision, and the read-back of what a case drew (8-bit and float).
#pragma once

#include <string>

#include "case.h"
#include "drawability.h"
#include "float_readback.h"
#include "image.h"
#include "precision.h"
#include "result.h"

namespace shadecheck {

// glEnable(capability) or glDisable(capability).
void setGlEnabled(unsigned int capability, bool enabled);

// glGetString(name) of the current context, "" where it returns NULL.
std::string glString(unsigned int name);

// GL_INVALID_VALUE and the like, or the error's number in hex.
std::string glErrorName(unsigned int error);

// Errors left by an earlier case are not this case's: glGetError returns and resets one
// recorded error a call, and there are at most a few (GL 2.1 section 2.5).
void clearGlErrors();

// The first error recorded since the last call, as "<GL_* name> <during>" ("GL_INVALID_VALUE
// while starting"); nothing when there is none.
Result<void> takeGlError(const std::string& during);

// The state both GL paths fix each case, at GL's initial values (GL 2.1 chapter 6) except
// dithering, which is off: an enabled dither may choose either neighbouring value (4.1.9)
// and the suite compares exact images. Per-fragment tests off, filled polygons, every mask
// open, depth range [0, 1] and GL_LESS, and the unpack layout paddedRows() writes.
void setSharedFixedState();

// What both paths do first for a case: the viewport (GL 2.1 section 2.11.1), cleared to the
// background and depth 1 (4.2.3), the depth test (4.1.6: glEnable(GL_DEPTH_TEST),
// glDepthFunc) and the front face (2.14.1, glFrontFace).
void clearAndSetRasterState(const Case& c);

// The limits of the current context for a color buffer of at most bufferWidth x bufferHeight:
// GL_MAX_VIEWPORT_DIMS within the buffer's, GL_MAX_TEXTURE_SIZE (at least GL 2.1's 64),
// GL_MAX_LIGHTS and glDrawArrays' GLsizei count.
DrawLimits queryGlDrawLimits(int bufferWidth, int bufferHeight);

// The precision the current context advertises: subpixel bits from GL_SUBPIXEL_BITS, color
// bits the least of GL_RED/GREEN/BLUE_BITS of the bound draw buffer, subtexel 8 (GL has no
// query; the caller's reason says why 8), the filtered value at the formats' 8 bits, relative
// error 1e-5, GL's last provoking vertex. The reasons the caller knows best (subpixel,
// subtexel, color: they depend on the driver and its buffer) are left empty; the others given.
PrecisionProfile queryGlPrecision();

// The bound read buffer's width x height RGBA8 pixels, row 0 the top (GL's row 0 is the
// bottom, 4.3.2); an Error names a GL error.
Result<Image> readImage8(int width, int height);

// The bound read buffer's color and depth as float, unrounded, row 0 the top.
Result<FloatReadback> readFloatImage(int width, int height);

}  // namespace shadecheck
