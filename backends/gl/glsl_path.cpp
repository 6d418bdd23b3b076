// The GLSL path every GL backend shares (glsl_path.h).

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "glsl_path.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gl_core.h"
#include "gl_texture.h"
#include "glsl_sources.h"
#include "scene_block.h"
#include "texture.h"

namespace shadecheck {
namespace {

// GL's definitions of the macros the shared GLSL leaves to each API (vulkan_prologue.glsl is
// Vulkan's): GLSL 3.30, which every GL driver here has (softpipe's compatibility profile
// stops at 3.3), has no descriptor sets, no explicit varying locations and no sampler
// bindings: varyings match by name, the block and samplers are bound by compileGlslProgram.
// GL's window depth is the clip depth's [-w, w] as it is.
constexpr const char* kGlPrologue = R"glsl(#version 330
#define SHADECHECK_SCENE_LAYOUT layout(std140)
#define SHADECHECK_VARYING(n)
#define SHADECHECK_SAMPLER(n)
#define SHADECHECK_CLIP_DEPTH_ZERO_TO_ONE 0
)glsl";

constexpr GLuint kSceneBinding = 0;  // the uniform buffer binding of the block "Scene"

// The info log of a shader or program object.
std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    GLsizei written = 0;
    if (isProgram)
        glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), &written, log.data());
    else
        glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), &written, log.data());
    log.resize(static_cast<std::size_t>(std::max(written, 0)));
    while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log.empty() ? "(empty info log)" : log;
}

// One shader object of `stage` from the concatenation of `sources` (GL 3.3 section 2.11.1).
Result<GLuint> compileStage(GLenum stage, const char* stageName,
                            const std::vector<std::string>& sources) {
    std::vector<const GLchar*> strings;
    std::vector<GLint> lengths;
    for (const std::string& s : sources) {
        if (s.size() > static_cast<std::size_t>(std::numeric_limits<GLint>::max()))
            return Error{std::string(stageName) + " shader source too long"};
        strings.push_back(s.data());
        lengths.push_back(static_cast<GLint>(s.size()));
    }
    const GLuint shader = glCreateShader(stage);
    if (shader == 0) return Error{std::string("glCreateShader(") + stageName + ") failed"};
    glShaderSource(shader, static_cast<GLsizei>(strings.size()), strings.data(), lengths.data());
    glCompileShader(shader);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        std::string log = infoLog(shader, false);
        glDeleteShader(shader);
        return Error{std::string("the ") + stageName + " shader did not compile: " + log};
    }
    return shader;
}

// Binds the block and the samplers of a linked program to the units draw() uses.
Result<void> bindInterface(GLuint program) {
    const GLuint block = glGetUniformBlockIndex(program, "Scene");
    if (block == GL_INVALID_INDEX) return Error{"the program has no uniform block Scene"};
    glUniformBlockBinding(program, block, kSceneBinding);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "colorTexture"), 0);  // -1 (unused) is ignored
    glUniform1i(glGetUniformLocation(program, "normalTexture"), 1);
    glUseProgram(0);
    return {};
}

// A texture object on texture unit `unit` holding `tex` with its wrap modes and filters, one
// level (GL 3.3 sections 3.8.3, 3.8.7, 3.8.10: a non-mipmap minification filter keeps it
// complete); the caller deletes it after the draw. An Error when the driver keeps fewer than
// 8 bits a channel: the reference assumes the texels exactly.
Result<void> makeTexture(const Texture& tex, GLenum unit, GLuint& name) {
    glActiveTexture(unit);
    Result<void> stored = createTexture2D(tex, TextureStorage::sized, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    return stored;
}

void deleteTexture(GLenum unit, GLuint& name) {
    glActiveTexture(unit);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (name != 0) glDeleteTextures(1, &name);
    name = 0;
}

// What fixed function may have set that reaches a program's fragments is reset by
// setSharedFixedState (alpha test, dither, ...); flat shading takes the last vertex of a
// triangle, GL's convention (GL 3.3 section 2.19).
void setFixedState() {
    setSharedFixedState();
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
}

// The per-case objects: deleted, and unbound, whatever happens in the draw.
struct CaseObjects {
    GLuint vertexArray = 0;
    GLuint vertexBuffer = 0;
    GLuint uniformBuffer = 0;
    CaseObjects() {
        glGenVertexArrays(1, &vertexArray);
        glGenBuffers(1, &vertexBuffer);
        glGenBuffers(1, &uniformBuffer);
    }
    ~CaseObjects() {
        glBindBufferBase(GL_UNIFORM_BUFFER, kSceneBinding, 0);
        glBindBuffer(GL_UNIFORM_BUFFER, 0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindVertexArray(0);
        glDeleteBuffers(1, &uniformBuffer);
        glDeleteBuffers(1, &vertexBuffer);
        glDeleteVertexArrays(1, &vertexArray);
        glUseProgram(0);
        glActiveTexture(GL_TEXTURE0);
    }
    CaseObjects(const CaseObjects&) = delete;
    CaseObjects& operator=(const CaseObjects&) = delete;
};

// Generic attribute `location` from the interleaved vertex list at `offset` (GL 3.3 2.8).
void vertexAttribute(GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
}

}  // namespace

std::vector<std::string> glslVertexSources() {
    return {kGlPrologue, kSceneGlsl, kFixedVertexGlsl};
}

std::vector<std::string> glslFragmentSources() {
    return {kGlPrologue, kSceneGlsl, kFixedFragmentGlsl};
}

Result<GlslProgram> compileGlslProgram(const std::vector<std::string>& vertexSources,
                                       const std::vector<std::string>& fragmentSources) {
    Result<GLuint> vertex = compileStage(GL_VERTEX_SHADER, "vertex", vertexSources);
    if (!vertex) return vertex.error();
    Result<GLuint> fragment = compileStage(GL_FRAGMENT_SHADER, "fragment", fragmentSources);
    if (!fragment) {
        glDeleteShader(*vertex);
        return fragment.error();
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, *vertex);
    glAttachShader(program, *fragment);
    glLinkProgram(program);
    // The program keeps what it linked; the shader objects are no longer needed.
    glDetachShader(program, *vertex);
    glDetachShader(program, *fragment);
    glDeleteShader(*vertex);
    glDeleteShader(*fragment);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    Result<void> made = linked == GL_TRUE
                            ? bindInterface(program)
                            : Error{"the program did not link: " + infoLog(program, true)};
    if (made) made = takeGlError("while making the program");
    if (!made) {
        glDeleteProgram(program);
        return made.error();
    }
    return GlslProgram{program};
}

Result<void> GlslPath::draw(const Case& c, const SceneGeometry& geometry) {
    clearGlErrors();
    if (!program_) program_ = compileGlslProgram(glslVertexSources(), glslFragmentSources());
    if (!*program_) return Error{"the GLSL program: " + program_->error().message};
    setFixedState();

    // Viewport and clear (GL 3.3 sections 2.13.1 and 4.2.3), depth test (4.1.5) and front
    // face (2.14.1), which gl_FrontFacing follows.
    clearAndSetRasterState(c);

    CaseObjects objects;
    glUseProgram((*program_)->name);

    // The shared interleaved vertex list, world space: inputs 0..3 of fixed_vertex.glsl.
    glBindVertexArray(objects.vertexArray);
    glBindBuffer(GL_ARRAY_BUFFER, objects.vertexBuffer);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(geometry.vertices.size() * sizeof(Vertex)),
                 geometry.vertices.data(), GL_STATIC_DRAW);
    vertexAttribute(0, 3, offsetof(Vertex, position));
    vertexAttribute(1, 3, offsetof(Vertex, normal));
    vertexAttribute(2, 2, offsetof(Vertex, texcoord));
    vertexAttribute(3, 4, offsetof(Vertex, color));

    // One block per draw at the offsets the driver allows (GL 3.3 section 2.11.4).
    GLint alignment = 1;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const std::size_t align = static_cast<std::size_t>(std::max(alignment, 1));
    const std::size_t stride = (sizeof(SceneBlock) + align - 1) / align * align;
    std::vector<std::uint8_t> blocks(stride * std::max<std::size_t>(geometry.draws.size(), 1));
    for (std::size_t i = 0; i < geometry.draws.size(); ++i) {
        const SceneBlock block = sceneBlock(c, c.objects[geometry.draws[i].objectIndex]);
        std::memcpy(blocks.data() + i * stride, &block, sizeof block);
    }
    glBindBuffer(GL_UNIFORM_BUFFER, objects.uniformBuffer);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(blocks.size()), blocks.data(),
                 GL_STATIC_DRAW);

    // Each draw with its object's block and textures, the textures in objects of their own,
    // deleted after the draw, so that nothing of one draw's textures reaches the next.
    Result<void> textured;
    for (std::size_t i = 0; i < geometry.draws.size() && textured; ++i) {
        const Draw& draw = geometry.draws[i];
        const Object& object = c.objects[draw.objectIndex];
        glBindBufferRange(GL_UNIFORM_BUFFER, kSceneBinding, objects.uniformBuffer,
                          static_cast<GLintptr>(i * stride), sizeof(SceneBlock));
        GLuint color = 0, normal = 0;
        if (object.texture) textured = makeTexture(*object.texture, GL_TEXTURE0, color);
        if (object.normalMap && textured)
            textured = makeTexture(*object.normalMap, GL_TEXTURE1, normal);
        if (draw.vertexCount > 0 && textured)
            glDrawArrays(GL_TRIANGLES, static_cast<GLint>(draw.firstVertex),
                         static_cast<GLsizei>(draw.vertexCount));
        if (object.normalMap) deleteTexture(GL_TEXTURE1, normal);
        if (object.texture) deleteTexture(GL_TEXTURE0, color);
    }
    for (GLuint location = 0; location < 4; ++location) glDisableVertexAttribArray(location);

    // A client buffer (OSMesa) holds the image only after glFinish (platform-notes.md).
    glFinish();
    if (Result<void> drawn = takeGlError(""); !drawn) return drawn;
    return textured;
}

}  // namespace shadecheck
