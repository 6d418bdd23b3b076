// Google Benchmark microbenchmarks of the reference's kernels (issue 13, deliverable 6): the
// lighting equation per vertex, the fragment stage per pixel, a bilinear sample, triangle
// setup and the judge. Each reports items per second in the unit it names (vertices, pixels,
// samples, triangles), and the two variants of a kernel (double and Interval, nominal and
// band) are registered next to each other, so that one run shows their ratio.
// docs/design.md, "Microbenchmarks", says how to run it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "case_loader.h"
#include "case_parser.h"
#include "fragment.h"
#include "geometry.h"
#include "heap.h"
#include "judge.h"
#include "lighting.h"
#include "pipeline.h"
#include "raster.h"
#include "texture.h"
#include "vertex_stage.h"

namespace shadecheck {
namespace {

// Inputs cycle through this many precomputed values, so that no result is known to the
// compiler and the working set stays in the cache.
constexpr std::size_t kInputs = 1024;

// Every feature of the lighting equation on: a positional spotlight with attenuation, a
// specular material, two lights, separate specular color.
constexpr const char* kLitPlane = R"(summary = "microbench: every lighting feature"
[image]
width = 64
height = 64
[camera]
projection = "perspective"
fovy = 50
near = 0.5
far = 20
eye = [0, 0, 3]
center = [0, 0, 0]
[render]
lighting = true
shade_model = "phong"
[light_model]
color_control = "separate_specular"
[[lights]]
space = "world"
position = [0.2, 0.1, 1.5, 1]
spot_direction = [0.1, 0.05, -1]
spot_cutoff = 40
spot_exponent = 4
linear_attenuation = 0.3
specular = [1, 1, 1, 1]
[[lights]]
space = "world"
position = [-1, 1, 1, 0]
[[objects]]
shape = "plane"
size = [3, 3]
cells = [8, 8]
[objects.material]
specular = [1, 1, 1, 1]
shininess = 20
[objects.texture]
source = "checker"
width = 64
height = 64
squares = [8, 8]
)";

// A case from its TOML text, its procedural textures generated; aborts on a bad text (the
// texts are this file's own).
Case caseOf(const std::string& text) {
    Result<Case> c = parseCaseText(text, "microbench.toml", "microbench");
    if (c) {
        if (Result<void> t = loadTextures(*c); !t) c = t.error();
    }
    if (!c) {
        fprintf(stderr, "microbench: %s\n", formatError(c.error()).c_str());
        std::abort();
    }
    return *c;
}

// Eye-space points on the plane z = -3 facing the camera, spread over [-1.5, 1.5]^2, with
// normals tilted a little differently at each.
struct EyePoints {
    std::vector<Vec3d> p, n;
    EyePoints() {
        for (std::size_t i = 0; i < kInputs; ++i) {
            const double u = std::fmod(0.618034 * static_cast<double>(i), 1.0);
            const double v = static_cast<double>(i) / kInputs;
            p.push_back({3 * u - 1.5, 3 * v - 1.5, -3.0});
            n.push_back(normalize(Vec3d{0.2 * (u - 0.5), 0.2 * (v - 0.5), 1.0}));
        }
    }
};

// The lighting equation of one vertex (GL 2.1 section 2.14.1), nominal or as its band.
template <class T>
void lightVertexOf(benchmark::State& state) {
    const Case c = caseOf(kLitPlane);
    const SceneGeometry g = buildGeometry(c);
    const PrecisionProfile profile;
    const VertexStage stage = runVertexStage(c, g, profile);
    const EyePoints points;
    const double eps = profile.relativeError;
    std::vector<Vec3<T>> p, n;
    for (std::size_t i = 0; i < kInputs; ++i) {
        auto L = [eps](const Vec3d& x) {
            return Vec3<T>{lift<T>(x.x, eps), lift<T>(x.y, eps), lift<T>(x.z, eps)};
        };
        p.push_back(L(points.p[i]));
        n.push_back(L(points.n[i]));
    }
    const Material& m = c.objects[0].material;
    const LightingOptions options = LightingOptions::of(c.render);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            lightVertex<T>(m, c.lightModel, stage.lights, p[i], n[i], eps, options));
        i = (i + 1) % kInputs;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("per vertex, 2 lights");
}
void lightVertexDouble(benchmark::State& s) {
    lightVertexOf<double>(s);
}
void lightVertexInterval(benchmark::State& s) {
    lightVertexOf<Interval>(s);
}
BENCHMARK(lightVertexDouble);
BENCHMARK(lightVertexInterval);

// The fragment stage of a Phong-shaded, textured fragment: per-pixel lighting, the bilinear
// sample, the texture environment and the color sum.
struct PhongFragments {
    Case c = caseOf(kLitPlane);
    SceneGeometry g = buildGeometry(c);
    PrecisionProfile profile;
    VertexStage stage = runVertexStage(c, g, profile);
    FragmentStage fragments{c, stage.lights, profile};
    std::vector<FragmentInputs> f, fx, fy;
    PhongFragments() {
        const EyePoints points;
        for (std::size_t i = 0; i < kInputs; ++i) {
            FragmentInputs in;
            in.pEye = points.p[i];
            in.nEye = points.n[i];
            in.texcoord = {(points.p[i].x + 1.5) / 3, (points.p[i].y + 1.5) / 3};
            in.weights = {1.0 / 3, 1.0 / 3, 1.0 / 3};
            FragmentInputs right = in, up = in;
            right.pEye.x += 3.0 / 64;  // one pixel of the 64 x 64 image
            right.texcoord.x += 1.0 / 64;
            up.pEye.y += 3.0 / 64;
            up.texcoord.y += 1.0 / 64;
            f.push_back(in);
            fx.push_back(right);
            fy.push_back(up);
        }
    }
};

void phongFragmentNominal(benchmark::State& state) {
    const PhongFragments s;
    const Object& o = s.c.objects[0];
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(s.fragments.nominal(o, true, s.f[i], s.fx[i], s.fy[i]));
        i = (i + 1) % kInputs;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("per pixel, 2 lights, textured");
}
void phongFragmentBand(benchmark::State& state) {
    const PhongFragments s;
    const Object& o = s.c.objects[0];
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(s.fragments.band(o, true, s.f[i], s.fx[i], s.fy[i], 1.0 / 256));
        i = (i + 1) % kInputs;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("per pixel, 2 lights, textured");
}
BENCHMARK(phongFragmentNominal);
BENCHMARK(phongFragmentBand);

// One bilinear sample of a 64 x 64 texture (GL 2.1 equation 3.26), magnified, and its band
// with the default profile's 8 subtexel bits and 8-bit filtered values.
struct Samples {
    Texture texture = *caseOf(kLitPlane).objects[0].texture;
    std::vector<Vec2d> st;
    Samples() {
        texture.magFilter = TextureFilter::linear;
        for (std::size_t i = 0; i < kInputs; ++i)
            st.push_back({std::fmod(0.618034 * static_cast<double>(i), 1.0),
                          (static_cast<double>(i) + 0.37) / kInputs});
    }
};

void bilinearSample(benchmark::State& state) {
    const Samples s;
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sampleTexture(s.texture, s.st[i].x, s.st[i].y, 0.5));
        i = (i + 1) % kInputs;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("per sample");
}
void bilinearSampleBand(benchmark::State& state) {
    const Samples s;
    const double error = 1.0 / (64 * 256);  // a 256th of a texel
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            sampleTextureBand(s.texture, s.st[i].x, s.st[i].y, error, error, 0.5, {8, 8}));
        i = (i + 1) % kInputs;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("per sample");
}
BENCHMARK(bilinearSample);
BENCHMARK(bilinearSampleBand);

// Rasterizing one unlit, flat-colored plane into 256 x 256 pixels: cut into 128 x 128 cells
// (32768 triangles of half a pixel each, setup dominates) or into one cell (two triangles,
// per-pixel work dominates). Items are triangles; pixels_per_second puts the two side by
// side per pixel, since they cover the same pixels.
std::string unlitPlane(int cells) {
    return "summary = \"microbench: an unlit plane\"\n[image]\nwidth = 256\nheight = 256\n"
           "[camera]\nprojection = \"ortho\"\nleft = -1\nright = 1\nbottom = -1\n"
           "top = 1\nnear = 0.5\nfar = 10\neye = [0, 0, 2]\ncenter = [0, 0, 0]\n"
           "[[objects]]\nshape = \"plane\"\nsize = [1.9, 1.9]\ncells = [" +
           std::to_string(cells) + ", " + std::to_string(cells) + "]\ncolor = [0.25, 0.5, 0.75]\n";
}

void triangleSetup(benchmark::State& state) {
    const int cells = static_cast<int>(state.range(0));
    const Case c = caseOf(unlitPlane(cells));
    const SceneGeometry g = buildGeometry(c);
    const PrecisionProfile profile;
    const VertexStage stage = runVertexStage(c, g, profile);
    for (auto _ : state) benchmark::DoNotOptimize(rasterize(c, g, stage, profile));
    const auto triangles = static_cast<std::int64_t>(2 * cells * cells);
    state.SetItemsProcessed(state.iterations() * triangles);
    state.counters["pixels_per_second"] =
        benchmark::Counter(256.0 * 256.0, benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel("per triangle, " + std::to_string(triangles) + " triangles");
}
BENCHMARK(triangleSetup)->Arg(128)->Arg(1)->Unit(benchmark::kMillisecond);

// The reference's whole image of bench study b's scene: the lecture's torus of 128 x 64
// segments, Gouraud, one positional light with specular, at Arg x Arg pixels; the nominal
// image alone (renderNominal) and with its band (renderReference). Items are pixels.
std::string lectureTorus(int size) {
    return "summary = \"microbench: the lecture's torus\"\n[image]\nwidth = " +
           std::to_string(size) + "\nheight = " + std::to_string(size) +
           "\n[camera]\nprojection = \"perspective\"\nfovy = 40\nnear = 1\nfar = 20\n"
           "eye = [0, 3, 4]\ncenter = [0, 0, 0]\n[render]\nlighting = true\n"
           "depth_test = true\n[[lights]]\nspace = \"world\"\nposition = [2, 3, 2, 1]\n"
           "[[objects]]\nshape = \"torus\"\nR1 = 1\nR2 = 0.35\nN1 = 128\nN2 = 64\n"
           "[objects.material]\ndiffuse = [0.8, 0.5, 0.3, 1]\nspecular = [0.5, 0.5, 0.5, 1]\n"
           "shininess = 20\n";
}

// The issue's target torus (bench study f's case, cases/texture/modulate_lit_torus.toml):
// 256 x 256 segments, Gouraud-lit and textured by a checker with MODULATE, at Arg x Arg.
std::string targetTorus(int size) {
    return "summary = \"microbench: the target torus\"\n[image]\nwidth = " + std::to_string(size) +
           "\nheight = " + std::to_string(size) +
           "\n[camera]\nprojection = \"perspective\"\nfovy = 40\nnear = 1\nfar = 20\n"
           "eye = [0, 3, 4]\ncenter = [0, 0, 0]\n[render]\nlighting = true\n"
           "depth_test = true\n[[lights]]\nspace = \"world\"\nposition = [2, 3, 2, 1]\n"
           "[[objects]]\nshape = \"torus\"\nR1 = 1\nR2 = 0.4\nN1 = 256\nN2 = 256\n"
           "[objects.texture]\nsource = \"checker\"\nwidth = 64\nheight = 16\n"
           "squares = [16, 4]\ncolor0 = [1, 0.9019607843137255, 0.6, 1]\n"
           "color1 = [0.30196078431372547, 0.4, 0.9019607843137255, 1]\n";
}

template <bool Band>
void referenceImage(benchmark::State& state, std::string (*scene)(int)) {
    const int size = static_cast<int>(state.range(0));
    const Case c = caseOf(scene(size));
    const SceneGeometry g = buildGeometry(c);
    const PrecisionProfile profile;
    for (auto _ : state) {
        if constexpr (Band)
            benchmark::DoNotOptimize(renderReference(c, g, profile));
        else
            benchmark::DoNotOptimize(renderNominal(c, g, profile));
    }
    state.SetItemsProcessed(state.iterations() * size * size);
    state.SetLabel(std::string("per pixel, ") + (Band ? "nominal + band" : "nominal"));
}
void torusNominal(benchmark::State& s) {
    referenceImage<false>(s, lectureTorus);
}
void torusBand(benchmark::State& s) {
    referenceImage<true>(s, lectureTorus);
}
void targetTorusNominal(benchmark::State& s) {
    referenceImage<false>(s, targetTorus);
}
void targetTorusBand(benchmark::State& s) {
    referenceImage<true>(s, targetTorus);
}
BENCHMARK(torusNominal)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(torusBand)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(targetTorusNominal)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(targetTorusBand)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// The judge of a 256 x 256 image against its band (band and strict modes).
void judgeImage(benchmark::State& state) {
    const Case c = caseOf(kLitPlane);
    const SceneGeometry g = buildGeometry(c);
    Case big = c;
    big.width = big.height = 256;
    const BandImage band = renderReference(big, buildGeometry(big), PrecisionProfile{});
    const Image driver = band.nominalImage();
    const JudgeMode mode = state.range(0) == 0 ? JudgeMode::band : JudgeMode::strict;
    for (auto _ : state) benchmark::DoNotOptimize(judge(band, driver, mode));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(band.size()));
    state.SetLabel(std::string("per pixel, ") + (mode == JudgeMode::band ? "band" : "strict"));
}
BENCHMARK(judgeImage)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace shadecheck

// BENCHMARK_MAIN, with the heap kept as shadecheck keeps it (heap.h): the renders measured
// here reuse their memory as a run's cases do.
int main(int argc, char** argv) {
    shadecheck::keepFreedMemory();
    shadecheck::adviseHugePages();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
