// The fixed-function path every GL backend shares (fixed_function_path.h).

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "fixed_function_path.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "camera.h"
#include "gl_core.h"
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

// One texture object holding `tex`, bound to GL_TEXTURE_2D, with its wrap modes, filters and
// environment, and texturing enabled: GL 2.1 sections 3.8.1 (glTexImage2D from client memory
// laid out by GL_UNPACK_ALIGNMENT, 3.6.4), 3.8.4 (parameters), 3.8.13 (environment), 3.8.15
// (enable). The caller deletes it after the draw. An Error when the driver keeps fewer than
// 8 bits a channel: the reference assumes the texels exactly.
Result<void> bindTexture(const Texture& tex, GLuint& name) {
    Result<void> stored = createTexture2D(tex, TextureStorage::unsized, name);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
              tex.envMode == TextureEnvMode::modulate ? GL_MODULATE : GL_REPLACE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glEnable(GL_TEXTURE_2D);
    return stored;
}

void unbindTexture(GLuint& name) {
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (name != 0) glDeleteTextures(1, &name);
    name = 0;
}

}  // namespace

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

Result<void> drawFixedFunction(const Case& c, const SceneGeometry& geometry) {
    clearGlErrors();
    setFixedState();

    // Viewport and clear (GL 2.1 sections 2.11.1 and 4.2.3), depth test (4.1.6), front face
    // (2.14.1), shade model (2.14.7).
    clearAndSetRasterState(c);
    glShadeModel(c.render.shadeModel == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
    setGlEnabled(GL_LIGHTING, c.render.lighting);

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
        setGlEnabled(lightEnum(i), i < lightCount);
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
    Result<void> textured;
    for (const Draw& draw : geometry.draws) {
        const Object& object = c.objects[draw.objectIndex];
        setMaterial(GL_FRONT, object.material);
        setMaterial(GL_BACK, object.backMaterial ? *object.backMaterial : object.material);
        GLuint texture = 0;
        if (object.texture) textured = bindTexture(*object.texture, texture);
        if (draw.vertexCount > 0 && textured)
            glDrawArrays(GL_TRIANGLES, static_cast<GLint>(draw.firstVertex),
                         static_cast<GLsizei>(draw.vertexCount));
        if (object.texture) unbindTexture(texture);
        if (!textured) break;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    // A client buffer (OSMesa) holds the image only after glFinish (platform-notes.md).
    glFinish();
    if (Result<void> drawn = takeGlError(""); !drawn) return drawn;
    return textured;
}

}  // namespace shadecheck
