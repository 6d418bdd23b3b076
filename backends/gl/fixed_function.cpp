// The fixed-function drawing every GL backend shares (fixed_function.h).

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "fixed_function.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <vector>

#include "camera.h"
#include "gl_texture.h"
#include "texture.h"

namespace shadecheck {
namespace {

std::array<GLfloat, 4> toGl(const Vec4d& v) {
    return {static_cast<GLfloat>(v.x), static_cast<GLfloat>(v.y), static_cast<GLfloat>(v.z),
            static_cast<GLfloat>(v.w)};
}

std::array<GLfloat, 3> toGl(const Vec3d& v) {
    return {static_cast<GLfloat>(v.x), static_cast<GLfloat>(v.y), static_cast<GLfloat>(v.z)};
}

GLenum lightEnum(int index) {
    return static_cast<GLenum>(GL_LIGHT0 + index);
}

// Errors left by an earlier case are not this case's: glGetError returns and resets one
// recorded error a call, and there are at most a few (GL 2.1 section 2.5).
void clearErrors() {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) continue;
}

// The fixed-function state the suite never varies, beyond what both paths fix
// (setSharedFixedState), at GL's initial values (GL 2.1 chapter 6) except GL_NORMALIZE,
// which is on so that normals stay unit length whatever eyeFromWorld does to them (2.11.3).
void setFixedState() {
    setSharedFixedState();
    glDisable(GL_FOG);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_COLOR_MATERIAL);  // the material comes from glMaterial, not the color array
    glEnable(GL_NORMALIZE);
}

// Light i's position and spot direction go through the modelview current now (GL 2.1
// section 2.14.2): the caller chooses which by the light's space.
void setLightGeometry(int index, const Light& light) {
    const GLenum id = lightEnum(index);
    const auto position = toGl(light.position);
    const auto spotDirection = toGl(light.spotDirection);
    glLightfv(id, GL_POSITION, position.data());
    glLightfv(id, GL_SPOT_DIRECTION, spotDirection.data());
}

// The rest of light i (GL 2.1 section 2.14.2, table 2.10).
void setLightColors(int index, const Light& light) {
    const GLenum id = lightEnum(index);
    const auto ambient = toGl(light.ambient);
    const auto diffuse = toGl(light.diffuse);
    const auto specular = toGl(light.specular);
    glLightfv(id, GL_AMBIENT, ambient.data());
    glLightfv(id, GL_DIFFUSE, diffuse.data());
    glLightfv(id, GL_SPECULAR, specular.data());
    glLightf(id, GL_SPOT_EXPONENT, static_cast<GLfloat>(light.spotExponent));
    glLightf(id, GL_SPOT_CUTOFF, static_cast<GLfloat>(light.spotCutoff));
    glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<GLfloat>(light.constantAttenuation));
    glLightf(id, GL_LINEAR_ATTENUATION, static_cast<GLfloat>(light.linearAttenuation));
    glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<GLfloat>(light.quadraticAttenuation));
}

// The light model (GL 2.1 section 2.14.2, glLightModel).
void setLightModel(const LightModel& model) {
    const auto ambient = toGl(model.ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient.data());
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.localViewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.twoSide ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, model.colorControl == ColorControl::separateSpecular
                                                    ? GL_SEPARATE_SPECULAR_COLOR
                                                    : GL_SINGLE_COLOR);
}

// One face's material (GL 2.1 section 2.14.2, glMaterial).
void setMaterial(GLenum face, const Material& material) {
    const auto ambient = toGl(material.ambient);
    const auto diffuse = toGl(material.diffuse);
    const auto specular = toGl(material.specular);
    const auto emission = toGl(material.emission);
    glMaterialfv(face, GL_AMBIENT, ambient.data());
    glMaterialfv(face, GL_DIFFUSE, diffuse.data());
    glMaterialfv(face, GL_SPECULAR, specular.data());
    glMaterialfv(face, GL_EMISSION, emission.data());
    glMaterialf(face, GL_SHININESS, static_cast<GLfloat>(material.shininess));
}

void setEnabled(GLenum capability, bool enabled) {
    if (enabled)
        glEnable(capability);
    else
        glDisable(capability);
}

// Why `tex` cannot be given to glTexImage2D as it is, if it cannot.
std::optional<std::string> invalidTexture(const Texture& tex, int maxTextureSize) {
    const TexelImage& image = tex.image;
    if (image.width < 1 || image.height < 1)
        return "texture has no texels (loadTextures fills them)";
    if (image.width > maxTextureSize || image.height > maxTextureSize)
        return "texture size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               " exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(maxTextureSize);
    const std::size_t bytes = static_cast<std::size_t>(image.width) * image.height *
                              static_cast<std::size_t>(image.channels());
    if (image.texels.size() != bytes)
        return "texture holds " + std::to_string(image.texels.size()) + " bytes, not the " +
               std::to_string(bytes) + " of its size";
    if (image.format != tex.format) return "texture image format differs from the texture's";
    const int a = tex.unpackAlignment;
    if (a != 1 && a != 2 && a != 4 && a != 8)
        return "unpack alignment " + std::to_string(a) + " is not 1, 2, 4 or 8";
    return std::nullopt;
}

// One texture object holding `tex`, bound to GL_TEXTURE_2D, with its wrap modes, filters and
// environment, and texturing enabled: GL 2.1 sections 3.8.1 (glTexImage2D from client memory
// laid out by GL_UNPACK_ALIGNMENT, 3.6.4), 3.8.4 (parameters), 3.8.13 (environment), 3.8.15
// (enable). The caller deletes it after the draw. An Error when the driver keeps fewer than
// 8 bits a channel: the reference assumes the texels exactly.
std::optional<std::string> bindTexture(const Texture& tex, GLuint& name) {
    std::optional<std::string> why = createTexture2D(tex, TextureStorage::unsized, name);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
              tex.envMode == TextureEnvMode::modulate ? GL_MODULATE : GL_REPLACE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glEnable(GL_TEXTURE_2D);
    return why;
}

void unbindTexture(GLuint& name) {
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (name != 0) glDeleteTextures(1, &name);
    name = 0;
}

}  // namespace

void setSharedFixedState() {
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    glDepthFunc(GL_LESS);
    // Client memory is read as paddedRows() lays it out: only the alignment varies (3.6.4).
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

void setCaseRasterState(const RenderState& render) {
    setEnabled(GL_DEPTH_TEST, render.depthTest);
    GLenum func = GL_LESS;
    switch (render.depthFunc) {
        case DepthFunc::never:
            func = GL_NEVER;
            break;
        case DepthFunc::less:
            func = GL_LESS;
            break;
        case DepthFunc::equal:
            func = GL_EQUAL;
            break;
        case DepthFunc::lequal:
            func = GL_LEQUAL;
            break;
        case DepthFunc::greater:
            func = GL_GREATER;
            break;
        case DepthFunc::notequal:
            func = GL_NOTEQUAL;
            break;
        case DepthFunc::gequal:
            func = GL_GEQUAL;
            break;
        case DepthFunc::always:
            func = GL_ALWAYS;
            break;
    }
    glDepthFunc(func);
    glFrontFace(render.frontFace == FrontFace::ccw ? GL_CCW : GL_CW);
}

std::string glErrorName(unsigned int error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            break;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", error);
    return std::string("GL error ") + hex;
}

std::string glString(unsigned int name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::optional<std::string> fixedFunctionInvalid(const Case& c, const SceneGeometry& geometry,
                                                const GlLimits& limits) {
    const int maxWidth = limits.maxWidth, maxHeight = limits.maxHeight;
    const int maxTextureSize = limits.maxTextureSize;
    if (c.width < 1 || c.height < 1 || c.width > maxWidth || c.height > maxHeight)
        return "image size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
               " is outside 1x1 to " + std::to_string(maxWidth) + "x" + std::to_string(maxHeight);
    if (c.lights.size() > static_cast<std::size_t>(kMaxLights))
        return std::to_string(c.lights.size()) + " lights, more than GL_MAX_LIGHTS " +
               std::to_string(kMaxLights);
    constexpr auto kMaxCount = static_cast<std::size_t>(std::numeric_limits<GLsizei>::max());
    if (geometry.vertices.size() > kMaxCount) return "too many vertices for glDrawArrays";
    for (std::size_t i = 0; i < geometry.draws.size(); ++i) {
        const Draw& draw = geometry.draws[i];
        const std::string which = "draw " + std::to_string(i) + ": ";
        if (draw.objectIndex >= c.objects.size())
            return which + "object " + std::to_string(draw.objectIndex) + " does not exist";
        if (draw.vertexCount % 3 != 0)
            return which + std::to_string(draw.vertexCount) + " vertices, not whole triangles";
        if (draw.firstVertex > geometry.vertices.size() ||
            draw.vertexCount > geometry.vertices.size() - draw.firstVertex)
            return which + "vertices past the end of the vertex list";
    }
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
        if (const auto& tex = c.objects[i].texture)
            if (auto reason = invalidTexture(*tex, maxTextureSize))
                return "object " + std::to_string(i) + ": " + *reason;
        if (const auto& map = c.objects[i].normalMap)
            if (auto reason = invalidTexture(*map, maxTextureSize))
                return "object " + std::to_string(i) + ": normal map: " + *reason;
    }
    return std::nullopt;
}

// Fixed function draws GL's own lighting with at most one texture: the lecture's variants,
// per-pixel lighting, normal maps and affine texture coordinates need the GLSL path.
std::optional<std::string> fixedFunctionUnsupported(const Case& c) {
    const std::string glsl = " needs the GLSL path";
    if (c.render.shadeModel == ShadeModel::phong) return "phong shading" + glsl;
    if (c.render.texcoordInterpolation == TexcoordInterpolation::affine)
        return "affine texture coordinate interpolation" + glsl;
    if (c.render.specularModel != SpecularModel::blinnPhong)
        return "the classic Phong specular term (r . e)^s" + glsl;
    if (c.render.diffuseFalloff != DiffuseFalloff::attenuation)
        return "the lecture's 1/d diffuse falloff" + glsl;
    if (c.render.spotFactor != SpotFactor::exponent) return "the lecture's spot factor" + glsl;
    for (const Object& object : c.objects) {
        if (object.normalMap) return "a normal map" + glsl;
        // GL_SHININESS beyond [0, 128] is GL_INVALID_VALUE (GL 2.1 section 2.14.2).
        for (const Material* m :
             {&object.material, object.backMaterial ? &*object.backMaterial : nullptr})
            if (m && m->shininess > 128.0) return "a shininess above 128 (an extension)" + glsl;
    }
    return std::nullopt;
}

Result<bool> drawFixedFunction(const Case& c, const SceneGeometry& geometry) {
    clearErrors();
    setFixedState();

    // Viewport and clear (GL 2.1 sections 2.11.1 and 4.2.3).
    glViewport(0, 0, c.width, c.height);
    glClearColor(static_cast<GLfloat>(c.background.x), static_cast<GLfloat>(c.background.y),
                 static_cast<GLfloat>(c.background.z), static_cast<GLfloat>(c.background.w));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // Rasterization state: depth test (4.1.6), front face (2.14.1), shade model (2.14.7).
    setCaseRasterState(c.render);
    glShadeModel(c.render.shadeModel == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
    setEnabled(GL_LIGHTING, c.render.lighting);

    // Projection (2.11.2).
    const CameraMatrices camera = cameraMatrices(c.camera, c.width, c.height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(camera.clipFromEye));  // column-major doubles, as GL's

    // Lights: a position is transformed by the modelview current at glLightfv(GL_POSITION)
    // and stored in eye coordinates (2.14.2; lecture section 6). Eye-space lights are set
    // under the identity, world-space lights under the camera's eyeFromWorld.
    const int lightCount = static_cast<int>(c.lights.size());
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < lightCount; ++i)
        if (c.lights[i].space == LightSpace::eye) setLightGeometry(i, c.lights[i]);
    glLoadMatrixd(glm::value_ptr(camera.eyeFromWorld));
    for (int i = 0; i < lightCount; ++i)
        if (c.lights[i].space == LightSpace::world) setLightGeometry(i, c.lights[i]);
    for (int i = 0; i < kMaxLights; ++i) {
        if (i < lightCount) setLightColors(i, c.lights[i]);
        setEnabled(lightEnum(i), i < lightCount);
    }
    setLightModel(c.lightModel);

    // Vertex arrays over the shared interleaved list (2.8); positions and normals are in
    // world space, so eyeFromWorld stays the modelview while drawing.
    const GLsizei stride = sizeof(Vertex);
    const bool haveVertices = !geometry.vertices.empty();
    if (haveVertices) {
        const Vertex* v = geometry.vertices.data();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glVertexPointer(3, GL_FLOAT, stride, v->position);
        glNormalPointer(GL_FLOAT, stride, v->normal);
        glColorPointer(4, GL_FLOAT, stride, v->color);
        glTexCoordPointer(2, GL_FLOAT, stride, v->texcoord);
    }

    // Each draw with its object's material, back faces from backMaterial when given, and
    // its texture in a texture object of its own, deleted after the draw (3.8.12), so that
    // nothing of one draw's texture state reaches the next draw or case.
    std::optional<std::string> textureError;
    for (const Draw& draw : geometry.draws) {
        const Object& object = c.objects[draw.objectIndex];
        setMaterial(GL_FRONT, object.material);
        setMaterial(GL_BACK, object.backMaterial ? *object.backMaterial : object.material);
        GLuint texture = 0;
        if (object.texture) textureError = bindTexture(*object.texture, texture);
        if (draw.vertexCount > 0 && !textureError)
            glDrawArrays(GL_TRIANGLES, static_cast<GLint>(draw.firstVertex),
                         static_cast<GLsizei>(draw.vertexCount));
        if (object.texture) unbindTexture(texture);
        if (textureError) break;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    // A client buffer (OSMesa) holds the image only after glFinish (platform-notes.md).
    glFinish();
    if (GLenum error = glGetError(); error != GL_NO_ERROR) return Error{glErrorName(error)};
    if (textureError) return Error{*textureError};

    return true;
}

std::optional<std::string> takeGlError() {
    if (GLenum error = glGetError(); error != GL_NO_ERROR) return glErrorName(error);
    return std::nullopt;
}

int queryMaxTextureSize() {
    GLint maxTextureSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
    return std::max<GLint>(maxTextureSize, 64);
}

PrecisionProfile queryFixedFunctionPrecision() {
    GLint subpixelBits = 0, redBits = 0, greenBits = 0, blueBits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    glGetIntegerv(GL_RED_BITS, &redBits);
    glGetIntegerv(GL_GREEN_BITS, &greenBits);
    glGetIntegerv(GL_BLUE_BITS, &blueBits);
    PrecisionProfile p;
    p.subpixelBits = subpixelBits;
    p.subtexelBits = 8;
    p.filteredValueBits = 8;
    p.colorBits = std::min({redBits, greenBits, blueBits});
    p.relativeError = 1e-5;
    p.reasons.filteredValue = filteredValueReason(p.filteredValueBits);
    p.reasons.relativeError = relativeErrorReason();
    p.reasons.provokingVertex =
        "GL's last (GL 2.1 section 2.14.7); the GLSL path asks for it with "
        "glProvokingVertex(GL_LAST_VERTEX_CONVENTION)";
    return p;
}

}  // namespace shadecheck
