// Fixed-function GL's vertex stage: transform, GL_NORMALIZE, per-vertex lighting of both
// faces, and, for Vulkan, GL's clip-space depth [-w, w] mapped to Vulkan's [0, w]. Follows
// scene.glsl and the API's prologue (README.md).

layout(location = 0) in vec3 inPosition;  // world space
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec4 inColor;

SHADECHECK_VARYING(0) out vec4 frontPrimary;
SHADECHECK_VARYING(1) out vec4 frontSecondary;
SHADECHECK_VARYING(2) out vec4 backPrimary;
SHADECHECK_VARYING(3) out vec4 backSecondary;
SHADECHECK_VARYING(4) flat out vec4 flatFrontPrimary;
SHADECHECK_VARYING(5) flat out vec4 flatFrontSecondary;
SHADECHECK_VARYING(6) flat out vec4 flatBackPrimary;
SHADECHECK_VARYING(7) flat out vec4 flatBackSecondary;
SHADECHECK_VARYING(8) out vec2 texcoord;
SHADECHECK_VARYING(9) noperspective out vec2 affineTexcoord;
SHADECHECK_VARYING(10) out vec3 eyePosition;
SHADECHECK_VARYING(11) out vec3 eyeNormal;

void main() {
    vec4 eye = scene.eyeFromWorld * vec4(inPosition, 1.0);
    vec3 n = unitOrZero(mat3(scene.normalFromWorld) * inNormal);
    vec4 clip = scene.clipFromEye * vec4(eye.xyz, 1.0);
#if SHADECHECK_CLIP_DEPTH_ZERO_TO_ONE
    clip.z = (clip.z + clip.w) * 0.5;
#endif
    gl_Position = clip;

    LitColor front = LitColor(clamp(inColor, 0.0, 1.0), vec4(0.0, 0.0, 0.0, 1.0));
    LitColor back = front;
    if (scene.mode0.y != 0 && scene.mode0.z != 2) {
        front = lightColor(0, eye.xyz, n);
        back = scene.mode0.w != 0 ? lightColor(1, eye.xyz, -n) : front;
    }
    frontPrimary = front.primary;
    frontSecondary = front.secondary;
    backPrimary = back.primary;
    backSecondary = back.secondary;
    flatFrontPrimary = front.primary;
    flatFrontSecondary = front.secondary;
    flatBackPrimary = back.primary;
    flatBackSecondary = back.secondary;
    texcoord = inTexcoord;
    affineTexcoord = inTexcoord;
    eyePosition = eye.xyz;
    eyeNormal = n;
}
