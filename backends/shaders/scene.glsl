// The state of one draw (scene_block.h writes it; keep the two in step) and the OpenGL 2.1
// lighting equation of section 2.14.1, term by term as reference/lighting.h has it. Shared by
// the Vulkan and the OpenGL GLSL paths: the API's prologue (README.md) defines the macros.

struct LightParams {
    vec4 position;       // eye space (eyeLight on the CPU)
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 spotDirection;  // xyz eye space; w: cos(cutoff)
    vec4 factors;        // spot exponent, constant, linear, quadratic attenuation
    ivec4 flags;         // x: a spot light (cutoff != 180)
};

struct MaterialParams {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 emission;
    vec4 shininess;  // x
};

SHADECHECK_SCENE_LAYOUT uniform Scene {
    mat4 eyeFromWorld;
    mat4 clipFromEye;
    mat4 normalFromWorld;  // inverse transpose of eyeFromWorld's upper 3x3
    vec4 modelAmbient;
    MaterialParams frontMaterial;
    MaterialParams backMaterial;
    LightParams lights[8];
    ivec4 mode0;  // light count, lighting, shade model (0 flat, 1 smooth, 2 phong), two-sided
    ivec4 mode1;  // local viewer, separate specular, classic Phong specular, 1/d diffuse
    ivec4 mode2;  // lecture spot factor, texture, REPLACE, RGB texture
    ivec4 mode3;  // normal map, affine texcoords
} scene;

// A zero vector has no direction: the zero vector, as the reference's nominal value.
vec3 unitOrZero(vec3 v) {
    float len = length(v);
    return len > 0.0 ? v / len : vec3(0.0);
}

// x^s with GL's 0^0 = 1.
float powGL(float x, float s) {
    if (s == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, s);
}

struct LitColor {
    vec4 primary;
    vec4 secondary;
};

// c_pri and c_sec at eye position v with unit normal n, with the front (face 0) or the back
// material. The block's members are read in place: copying a block struct to a local one
// makes glslang emit an OpStore of mismatched types (the validation layer rejects it).
LitColor lightColor(int face, vec3 v, vec3 n) {
    vec4 mAmbient = face == 0 ? scene.frontMaterial.ambient : scene.backMaterial.ambient;
    vec4 mDiffuse = face == 0 ? scene.frontMaterial.diffuse : scene.backMaterial.diffuse;
    vec4 mSpecular = face == 0 ? scene.frontMaterial.specular : scene.backMaterial.specular;
    vec4 mEmission = face == 0 ? scene.frontMaterial.emission : scene.backMaterial.emission;
    float shininess = face == 0 ? scene.frontMaterial.shininess.x : scene.backMaterial.shininess.x;
    vec3 primary = mEmission.rgb + mAmbient.rgb * scene.modelAmbient.rgb;
    vec3 secondary = vec3(0.0);
    for (int i = 0; i < scene.mode0.x; ++i) {
        vec4 position = scene.lights[i].position;
        vec4 factors = scene.lights[i].factors;
        vec3 toLight;
        float att = 1.0;
        float inverseDistance = 1.0;
        if (position.w != 0.0) {
            vec3 d = position.xyz / position.w - v;
            float dist = length(d);
            toLight = unitOrZero(d);
            att = 1.0 / (factors.y + factors.z * dist + factors.w * dist * dist);
            if (scene.mode1.w != 0) inverseDistance = 1.0 / dist;
        } else {
            toLight = unitOrZero(position.xyz);
        }
        float spot = 1.0;
        if (scene.lights[i].flags.x != 0) {
            vec4 spotDirection = scene.lights[i].spotDirection;
            float cosine = max(dot(-toLight, unitOrZero(spotDirection.xyz)), 0.0);
            float inside = scene.mode2.x != 0 ? cosine : powGL(cosine, factors.x);
            spot = cosine >= spotDirection.w ? inside : 0.0;
        }
        float nDotL = dot(n, toLight);
        float diffuse = max(nDotL, 0.0) * inverseDistance;
        vec3 toEye = scene.mode1.x != 0 ? unitOrZero(-v) : vec3(0.0, 0.0, 1.0);
        float specularCosine = scene.mode1.z != 0
                                   ? max(dot(n * (2.0 * nDotL) - toLight, toEye), 0.0)
                                   : max(dot(n, unitOrZero(toLight + toEye)), 0.0);
        float specular = nDotL > 0.0 ? powGL(specularCosine, shininess) : 0.0;
        float scale = att * spot;
        primary += (mAmbient.rgb * scene.lights[i].ambient.rgb +
                    mDiffuse.rgb * scene.lights[i].diffuse.rgb * diffuse) *
                   scale;
        vec3 s = mSpecular.rgb * scene.lights[i].specular.rgb * specular * scale;
        if (scene.mode1.y != 0)
            secondary += s;
        else
            primary += s;
    }
    return LitColor(vec4(clamp(primary, 0.0, 1.0), clamp(mDiffuse.a, 0.0, 1.0)),
                    vec4(clamp(secondary, 0.0, 1.0), 1.0));
}
