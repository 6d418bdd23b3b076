// A conformance case: one declarative scene, as read from cases/<topic>/<name>.toml.
// Every default is OpenGL's initial state (GL 2.1 table 2.10 and chapter 6), so that a case
// that leaves a key out means what a GL program that never sets that state means.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "result.h"
#include "transform.h"

namespace shadecheck {

constexpr int kMaxLights = 8;

struct Material {
    Vec4d ambient{0.2, 0.2, 0.2, 1.0};
    Vec4d diffuse{0.8, 0.8, 0.8, 1.0};
    Vec4d specular{0.0, 0.0, 0.0, 1.0};
    Vec4d emission{0.0, 0.0, 0.0, 1.0};
    double shininess = 0.0;  // [0, 128]
};

// Which modelview is current when glLightfv(GL_POSITION) is issued (lecture section 6):
// `eye` sets the position under the identity, so the light moves with the camera; `world`
// sets it after the camera transform, so it stays fixed in the scene.
enum class LightSpace { eye, world };

struct Light {
    LightSpace space = LightSpace::eye;
    Vec4d position{0.0, 0.0, 1.0, 0.0};
    Vec4d ambient{0.0, 0.0, 0.0, 1.0};
    Vec4d diffuse{0.0, 0.0, 0.0, 1.0};   // light 0: (1, 1, 1, 1)
    Vec4d specular{0.0, 0.0, 0.0, 1.0};  // light 0: (1, 1, 1, 1)
    Vec3d spotDirection{0.0, 0.0, -1.0};
    double spotExponent = 0.0;  // [0, 128]
    double spotCutoff = 180.0;  // [0, 90] or 180
    double constantAttenuation = 1.0;
    double linearAttenuation = 0.0;
    double quadraticAttenuation = 0.0;

    // GL's initial state of light i.
    static Light defaults(int index);
};

enum class ColorControl { singleColor, separateSpecular };

struct LightModel {
    Vec4d ambient{0.2, 0.2, 0.2, 1.0};
    bool localViewer = false;
    bool twoSide = false;
    ColorControl colorControl = ColorControl::singleColor;
};

// flat: the provoking vertex's color; smooth: Gouraud (lighting per vertex, colors
// interpolated); phong: the normal and eye position interpolated, lighting per pixel
// (lecture section 7), from a normal map where the object has one (section 8).
enum class ShadeModel { flat, smooth, phong };

// The lecture's own variants of the lighting equation, reference-only until a backend can
// express them (the GLSL path). Each defaults to what OpenGL computes.
enum class SpecularModel { blinnPhong, phong };              // (n . h)^s, or the classic (r . e)^s
enum class DiffuseFalloff { attenuation, inverseDistance };  // GL's att_i, or the lecture's 1/d
enum class SpotFactor { exponent, lecture };                 // (v . -l)^spot_exponent, or (v . -l)

// How texture coordinates are interpolated across a triangle (lecture section 9).
enum class TexcoordInterpolation { perspective, affine };

// --- Textures: GL 2.1 sections 3.8.7 (wrap), 3.8.8-3.8.9 (filters), 3.8.13 (environment).
enum class TextureFilter { nearest, linear };
enum class TextureWrap { repeat, clampToEdge, mirroredRepeat };
enum class TextureEnvMode { modulate, replace };
enum class TexelFormat { rgb, rgba };

// A checkerboard of squaresX x squaresY squares, color0 at texel (0, 0).
struct CheckerImage {
    int squaresX = 2;
    int squaresY = 2;
    Vec4d color0{0.0, 0.0, 0.0, 1.0};
    Vec4d color1{1.0, 1.0, 1.0, 1.0};
};
// Corners interpolated bilinearly over the texel centers.
struct GradientImage {
    Vec4d bottomLeft{0.0, 0.0, 0.0, 1.0};   // texel (0, 0)
    Vec4d bottomRight{1.0, 0.0, 0.0, 1.0};  // texel (width - 1, 0)
    Vec4d topLeft{0.0, 1.0, 0.0, 1.0};      // texel (0, height - 1)
    Vec4d topRight{1.0, 1.0, 0.0, 1.0};
};
// A PNG file, its path relative to the case file (loadTextures, case_loader.h, reads it).
struct FileImage {
    std::string path;
    SourceLocation where = {};  // the `path` key's value in the case file: where errors point
};
using TextureSource = std::variant<CheckerImage, GradientImage, FileImage>;

// The texel array as glTexImage2D receives it: row 0 is t = 0 (the bottom), each texel
// channels() bytes, rows packed without padding (backends pad rows to the alignment).
struct TexelImage {
    int width = 0;
    int height = 0;
    TexelFormat format = TexelFormat::rgba;
    std::vector<std::uint8_t> texels;

    int channels() const { return format == TexelFormat::rgb ? 3 : 4; }
};

struct Texture {
    TextureSource source = CheckerImage{};
    int width = 8;  // procedural sources only; a file gives its own size
    int height = 8;
    TexelFormat format = TexelFormat::rgba;
    int unpackAlignment = 4;  // glPixelStorei(GL_UNPACK_ALIGNMENT): 1, 2, 4 or 8
    // GL's initial minification filter, NEAREST_MIPMAP_LINEAR, needs mipmaps, which the
    // suite does not cover yet: without them the texture would be incomplete. So linear.
    TextureFilter minFilter = TextureFilter::linear;
    TextureFilter magFilter = TextureFilter::linear;
    TextureWrap wrapS = TextureWrap::repeat;
    TextureWrap wrapT = TextureWrap::repeat;
    TextureEnvMode envMode = TextureEnvMode::modulate;
    TexelImage image;  // filled by loadTextures (image_io.h) or generateTexels (texture.h)
};

struct Perspective {
    double fovyDegrees = 45.0;
    double near = 0.1;
    double far = 100.0;
};
struct Orthographic {
    double left = -1.0, right = 1.0, bottom = -1.0, top = 1.0, near = -1.0, far = 1.0;
};

struct Camera {
    std::variant<Perspective, Orthographic> projection = Orthographic{};
    Vec3d eye{0.0, 0.0, 0.0};
    Vec3d center{0.0, 0.0, -1.0};
    Vec3d up{0.0, 1.0, 0.0};
};

// The lecture's torus (section 4): P(phi) = (R1 cos phi, 0, R1 sin phi), tube radius R2,
// an (N1 + 1) x (N2 + 1) grid of vertices.
struct Torus {
    double R1 = 1.0;
    double R2 = 0.25;
    int N1 = 32;
    int N2 = 16;
};
struct Sphere {
    double radius = 1.0;
    int slices = 32;  // around the y axis
    int stacks = 16;  // from pole to pole
};
// Which diagonal splits the quad into two triangles.
enum class Diagonal { bottomLeftToTopRight, topLeftToBottomRight };
struct Quad {
    Vec2d size{2.0, 2.0};  // in the xy plane, centered at the origin, normal +z
    Diagonal diagonal = Diagonal::bottomLeftToTopRight;
};
struct PlaneGrid {
    Vec2d size{2.0, 2.0};  // in the xy plane, centered at the origin, normal +z
    int cellsX = 8;
    int cellsY = 8;
};
using Shape = std::variant<Torus, Sphere, Quad, PlaneGrid>;

struct Transform {
    Vec3d translate{0.0, 0.0, 0.0};
    double rotateDegrees = 0.0;  // glRotate(angle, axis)
    Vec3d rotateAxis{0.0, 0.0, 1.0};
    Vec3d scale{1.0, 1.0, 1.0};

    // T * R * S, the order of glTranslate; glRotate; glScale.
    glm::dmat4 worldFromObject() const;
};

struct Object {
    Shape shape;
    Transform transform;
    Material material;                     // front (and back unless two-sided)
    std::optional<Material> backMaterial;  // two-sided lighting only
    Vec4d color{1.0, 1.0, 1.0, 1.0};       // the current color, used when lighting is off
    // The shape's own texture coordinates (u, v) become offset + scale * (u, v).
    Vec2d texcoordScale{1.0, 1.0};
    Vec2d texcoordOffset{0.0, 0.0};
    std::optional<Texture> texture;    // GL_TEXTURE_2D enabled while drawing it
    std::optional<Texture> normalMap;  // phong only: tangent-space normals, RGB = (n + 1) / 2
};

// glDepthFunc (GL 2.1 section 4.1.6), Vulkan's VkCompareOp: a fragment passes when its depth
// compares so with the stored depth.
enum class DepthFunc { never, less, equal, lequal, greater, notequal, gequal, always };
// Whether a fragment at depth z passes the test against the stored depth.
bool depthPasses(DepthFunc f, double z, double stored);

// glFrontFace (section 2.14.1): which winding in window coordinates is the front face. It
// decides which side two-sided lighting lights (the suite never culls).
enum class FrontFace { ccw, cw };

// The case file's names of these (docs/cases.md), shared by the parser and [perturb].
const std::vector<std::pair<std::string, DepthFunc>>& depthFuncNames();
const std::vector<std::pair<std::string, FrontFace>>& frontFaceNames();
const char* nameOf(DepthFunc f);
const char* nameOf(FrontFace f);

struct RenderState {
    bool lighting = false;
    bool depthTest = false;
    DepthFunc depthFunc = DepthFunc::less;
    FrontFace frontFace = FrontFace::ccw;
    ShadeModel shadeModel = ShadeModel::smooth;
    TexcoordInterpolation texcoordInterpolation = TexcoordInterpolation::perspective;
    SpecularModel specularModel = SpecularModel::blinnPhong;
    DiffuseFalloff diffuseFalloff = DiffuseFalloff::attenuation;
    SpotFactor spotFactor = SpotFactor::exponent;
};

enum class Expectation { pass, fail };

// One entry of a negative case's [perturb] table: the driver draws the case as written, the
// reference is rendered with this parameter changed (reference/perturbation.h lists the keys).
struct Perturbation {
    std::string key;  // "objects.0.material.shininess", "provoking_vertex"
    // A number, a name ("nearest", "first"), a truth value, or numbers (a color, a vector).
    std::variant<double, std::string, bool, std::vector<double>> value;
    SourceLocation where;  // the entry in its file, for messages
};

struct Case {
    std::string id;    // the dotted path below cases/: lighting/torus.toml is "lighting.torus"
    std::string path;  // the file it came from
    std::string summary;
    Expectation expect = Expectation::pass;
    std::vector<Perturbation> perturbations;  // expect = "fail" only; applied in order

    int width = 64;
    int height = 64;
    Vec4d background{0.0, 0.0, 0.0, 0.0};  // glClearColor

    Camera camera;
    RenderState render;
    LightModel lightModel;
    std::vector<Light> lights;  // light i is GL_LIGHTi, enabled
    std::vector<Object> objects;
};

}  // namespace shadecheck
