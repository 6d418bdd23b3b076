// Fixed-function GL's fragment stage: the Gouraud (or flat) color of the face, or Phong
// shading with an optional normal map; the texture environment on the primary color; the
// color sum with the secondary color (GL 2.1 sections 3.8.13, 3.9). Follows scene.glsl and
// the API's prologue (README.md).

SHADECHECK_VARYING(0) in vec4 frontPrimary;
SHADECHECK_VARYING(1) in vec4 frontSecondary;
SHADECHECK_VARYING(2) in vec4 backPrimary;
SHADECHECK_VARYING(3) in vec4 backSecondary;
SHADECHECK_VARYING(4) flat in vec4 flatFrontPrimary;
SHADECHECK_VARYING(5) flat in vec4 flatFrontSecondary;
SHADECHECK_VARYING(6) flat in vec4 flatBackPrimary;
SHADECHECK_VARYING(7) flat in vec4 flatBackSecondary;
SHADECHECK_VARYING(8) in vec2 texcoord;
SHADECHECK_VARYING(9) noperspective in vec2 affineTexcoord;
SHADECHECK_VARYING(10) in vec3 eyePosition;
SHADECHECK_VARYING(11) in vec3 eyeNormal;

SHADECHECK_SAMPLER(1) uniform sampler2D colorTexture;
SHADECHECK_SAMPLER(2) uniform sampler2D normalTexture;

layout(location = 0) out vec4 outColor;

// The normal map's normal in the frame of n and the triangle's dp/du, dp/dv, which the
// screen derivatives of the eye position and texcoord give exactly in a planar triangle.
vec3 mappedNormal(vec3 n, vec3 tangent, vec3 bitangent, vec3 texel) {
    vec3 tb = cross(tangent, bitangent);
    if (length(tangent) == 0.0 || length(tb) == 0.0) return n;
    vec3 t = unitOrZero(tangent - n * dot(n, tangent));
    float handedness = dot(tb, n) < 0.0 ? -1.0 : 1.0;
    vec3 b = cross(n, t) * handedness;
    return unitOrZero(t * texel.x + b * texel.y + n * texel.z);
}

void main() {
    // Sampled and differentiated in uniform control flow.
    vec2 uv = scene.mode3.y != 0 ? affineTexcoord : texcoord;
    vec4 texel = texture(colorTexture, uv);
    vec4 normalTexel = texture(normalTexture, uv);
    vec3 dpdx = dFdx(eyePosition), dpdy = dFdy(eyePosition);
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);

    bool front = gl_FrontFacing || scene.mode0.w == 0;
    vec4 primary;
    vec4 secondary;
    if (scene.mode0.y != 0 && scene.mode0.z == 2) {
        vec3 n = unitOrZero(eyeNormal) * (front ? 1.0 : -1.0);
        if (scene.mode3.x != 0) {
            // [dp/dx dp/dy] = [T B] [du/dx du/dy; dv/dx dv/dy]
            float det = duvdx.x * duvdy.y - duvdy.x * duvdx.y;
            vec3 tangent = vec3(0.0), bitangent = vec3(0.0);
            if (det != 0.0) {
                tangent = (dpdx * duvdy.y - dpdy * duvdx.y) / det;
                bitangent = (dpdy * duvdx.x - dpdx * duvdy.x) / det;
            }
            n = mappedNormal(n, tangent, bitangent, normalTexel.rgb * 2.0 - 1.0);
        }
        LitColor lit = lightColor(front ? 0 : 1, eyePosition, n);
        primary = lit.primary;
        secondary = lit.secondary;
    } else if (scene.mode0.z == 0) {
        primary = front ? flatFrontPrimary : flatBackPrimary;
        secondary = front ? flatFrontSecondary : flatBackSecondary;
    } else {
        primary = front ? frontPrimary : backPrimary;
        secondary = front ? frontSecondary : backSecondary;
    }

    if (scene.mode2.y != 0) {
        bool rgb = scene.mode2.w != 0;
        if (scene.mode2.z != 0) {
            primary = vec4(texel.rgb, rgb ? primary.a : texel.a);  // REPLACE
        } else {
            primary = vec4(primary.rgb * texel.rgb, rgb ? primary.a : primary.a * texel.a);
        }
    }
    outColor = vec4(clamp(primary.rgb + secondary.rgb, 0.0, 1.0), primary.a);
}
