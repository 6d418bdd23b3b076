#include "bench_target.h"

#include <filesystem>

#include "bench_stats.h"
#include "case_loader.h"
#include "csv_table.h"
#include "number_format.h"
#include "pipeline.h"

namespace shadecheck {

namespace {

constexpr const char* kTargetCase = "texture/modulate_lit_torus.toml";

}  // namespace

TargetPlan planTarget(const BenchSettings& s, DriverJobs& jobs) {
    TargetPlan p;
    const std::string path = (std::filesystem::path(s.casesDir) / kTargetCase).string();
    Result<Case> c = loadCase(path, "texture.modulate_lit_torus", {s.casesDir, false});
    if (!c) {
        p.failure = formatError(c.error());
        return p;
    }
    Torus* torus = c->objects.empty() ? nullptr : std::get_if<Torus>(&c->objects[0].shape);
    if (!torus) {
        p.failure = path + ": its first object is not a torus";
        return p;
    }
    const int segments = s.quick ? 64 : 256, size = s.quick ? 256 : 1024;
    torus->N1 = torus->N2 = segments;
    c->width = c->height = size;
    p.c = *c;
    p.job = jobs.add(*p.c, "", s.repetitions, false);
    return p;
}

BenchStudy finishTarget(const TargetPlan& p, const BenchSettings& s, const DriverJobs& jobs) {
    BenchStudy st;
    st.id = "f_target_torus";
    st.title = "f. The targets' torus: the reference against the drivers";
    st.table.header = {"backend", "path",        "mode",    "width",
                       "height",  "repetitions", "time_ms", "ratio_to_gl_llvmpipe"};
    if (!p.c) {
        st.what = std::string("The catalogue's ") + kTargetCase + ": not read.";
        st.findings.push_back(p.failure);
        return st;
    }
    const Case& c = *p.c;
    const Torus& torus = std::get<Torus>(c.objects[0].shape);
    st.what = std::string("The catalogue's ") + kTargetCase + " (MODULATE with lighting, a " +
              "checker texture) with " + std::to_string(torus.N1) + " x " +
              std::to_string(torus.N2) + " segments at " + std::to_string(c.width) + " x " +
              std::to_string(c.height) + " pixels, the case issue 13's targets name: the " +
              "median of " + std::to_string(s.repetitions) +
              " renders by the reference (its nominal image alone, and with its band) and by " +
              "each backend (its first path), each in process, and each time's ratio to " +
              "gl-llvmpipe's.";
    st.findings.push_back(referenceNominalNote());
    const SceneGeometry g = buildGeometry(c);
    struct Timed {
        std::string backend, path, mode;
        double ms;
    };
    std::vector<Timed> times = {
        {kReference, "nominal", "nominal",
         timed(s.repetitions, [&] { return referenceNominal(c, g, PrecisionProfile{}); }).first},
        {kReference, "band", "nominal + band",
         timed(s.repetitions, [&] { return renderReference(c, g, PrecisionProfile{}); }).first}};
    std::optional<double> llvmpipe;
    for (const DriverRun& run : jobs.runs) {
        if (!run.info) continue;
        const JobResult& r = run.results[p.job];
        if (!r.drawn) {
            st.findings.push_back(run.backend + ": not drawn: " + r.failure);
            continue;
        }
        times.push_back({run.backend, r.path, "render", median(r.timesMs)});
        if (run.backend == "gl-llvmpipe") llvmpipe = times.back().ms;
    }
    for (const Timed& t : times)
        st.table.rows.push_back({t.backend, t.path, t.mode, std::to_string(c.width),
                                 std::to_string(c.height), std::to_string(s.repetitions),
                                 csvNumber(t.ms),
                                 llvmpipe && *llvmpipe > 0.0 ? csvNumber(t.ms / *llvmpipe) : ""});
    if (llvmpipe && *llvmpipe > 0.0)
        st.findings.push_back("the reference's nominal image takes " +
                              formatFixed(times[0].ms / *llvmpipe, 2) +
                              " x gl-llvmpipe's render (target: at most 0.5), nominal + band " +
                              formatFixed(times[1].ms / *llvmpipe, 2) + " x (target: at most 1.5)");
    else
        st.findings.push_back("no ratio: gl-llvmpipe did not draw the case");
    return st;
}

}  // namespace shadecheck
