// Studies c and d of `shadecheck bench` (bench_studies.h): what the reference's band and
// each feature of a scene cost.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench_scenes.h"
#include "bench_stats.h"
#include "bench_studies.h"
#include "number_format.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

std::string num(double v) {
    return csvNumber(v);
}

struct Level {
    int n1, n2;
};

}  // namespace

BenchStudy referenceModes(const BenchSettings& s) {
    BenchStudy st;
    st.id = "c_reference_modes";
    st.title = "c. The reference's modes: time against error";
    const int size = s.quick ? 128 : 512;
    st.what =
        "The reference on the lecture's torus at " + std::to_string(size) + " x " +
        std::to_string(size) +
        " pixels, Gouraud, in its two modes: the nominal image alone (its error: the "
        "rounding of the exact value to 8 bits, |255 v - round(255 v)|) and the nominal image "
        "with the band (its error column: the band's width, per pixel the widest channel's "
        "255 (hi - lo), the latitude the band gives a driver). The median of " +
        std::to_string(s.repetitions) + " renders each.";
    st.findings.push_back(referenceNominalNote());
    st.findings.push_back(
        "There is no float mode: the reference evaluates in double precision only (the band "
        "accounts for a float32 implementation), so float against double is not measured.");
    st.table.header = {"mode",        "n1",      "n2",    "width",   "height",
                       "repetitions", "time_ms", "error", "max_lsb", "mean_lsb"};
    std::vector<Level> levels = s.quick ? std::vector<Level>{{8, 4}, {32, 16}}
                                        : std::vector<Level>{{16, 8}, {64, 32}, {256, 128}};
    Plot plot{"Reference: time against error",
              "time (ms)",
              "mean error or band width (LSB)",
              true,
              true,
              {{"nominal", {}, false}, {"nominal + band", {}, false}},
              {},
              ""};
    for (Level l : levels) {
        const Case c = lectureTorus(l.n1, l.n2, size, size);
        const SceneGeometry g = buildGeometry(c);
        double nominalMs =
            timed(s.repetitions, [&] { return referenceNominal(c, g, PrecisionProfile{}); }).first;
        auto [bandMs, band] =
            timed(s.repetitions, [&] { return renderReference(c, g, PrecisionProfile{}); });
        double roundMax = 0.0, roundSum = 0.0, widthMax = 0.0, widthSum = 0.0;
        for (std::size_t p = 0; p < band.size(); ++p) {
            double r = 0.0, w = 0.0;
            for (int ch = 0; ch < 4; ++ch) {
                double v = 255.0 * band.nominal[p * 4 + ch];
                r = std::max(r, std::abs(v - std::round(v)));
                w = std::max(w, 255.0 * (band.hi[p * 4 + ch] - band.lo[p * 4 + ch]));
            }
            roundMax = std::max(roundMax, r);
            roundSum += r;
            widthMax = std::max(widthMax, w);
            widthSum += w;
        }
        const double n = static_cast<double>(std::max<std::size_t>(band.size(), 1));
        auto common = [&](const char* mode) {
            return std::vector<std::string>{mode,
                                            std::to_string(l.n1),
                                            std::to_string(l.n2),
                                            std::to_string(size),
                                            std::to_string(size),
                                            std::to_string(s.repetitions)};
        };
        std::vector<std::string> a = common("nominal");
        for (std::string v :
             {num(nominalMs), std::string("rounding to 8 bits"), num(roundMax), num(roundSum / n)})
            a.push_back(v);
        std::vector<std::string> b = common("nominal + band");
        for (std::string v :
             {num(bandMs), std::string("band width"), num(widthMax), num(widthSum / n)})
            b.push_back(v);
        st.table.rows.push_back(a);
        st.table.rows.push_back(b);
        plot.series[0].points.push_back({nominalMs, roundSum / n});
        plot.series[1].points.push_back({bandMs, widthSum / n});
    }
    st.plots.push_back(plot);
    return st;
}

FeaturesPlan planFeatures(const BenchSettings& s, DriverJobs& jobs) {
    FeaturesPlan p;
    const int size = s.quick ? 128 : 512;
    for (FeatureStep& f :
         s.quick ? featureLadder(32, 16, size, size) : featureLadder(128, 64, size, size)) {
        p.names.push_back(f.name);
        p.cases.push_back(f.c);
        p.job.push_back(jobs.add(f.c, "", s.repetitions, false));
    }
    return p;
}

BenchStudy finishFeatures(const FeaturesPlan& p, const BenchSettings& s, const DriverJobs& jobs) {
    BenchStudy st;
    st.id = "d_features";
    st.title = "d. The cost of each feature";
    const Case& first = p.cases.front();
    st.what = "The lecture's torus at " + std::to_string(first.width) + " x " +
              std::to_string(first.height) +
              " pixels with ambient and diffuse reflection only, then adding, one after the "
              "other, specular reflection, a spotlight, attenuation, a texture (MODULATE), Phong "
              "shading and a normal map (which only Phong shading reads): the median of " +
              std::to_string(s.repetitions) +
              " renders by the reference (nominal, and with the band) and each backend (its "
              "first path that can draw the step), and each time's ratio to the last step, "
              "every feature on.";
    st.findings.push_back(referenceNominalNote());
    st.table.header = {"backend", "path",        "mode",    "step_index",
                       "step",    "repetitions", "time_ms", "ratio_to_all_features"};
    struct Series {
        std::string backend;
        std::vector<std::string> paths;  // by step: the path that drew it
        std::string mode;
        std::vector<double> ms;  // by step; nan where not drawn
    };
    const std::size_t steps = p.cases.size();
    std::vector<Series> series = {
        {kReference, std::vector<std::string>(steps, "nominal"), "nominal", {}},
        {kReference, std::vector<std::string>(steps, "band"), "nominal + band", {}}};
    for (const Case& c : p.cases) {
        const SceneGeometry g = buildGeometry(c);
        series[0].ms.push_back(
            timed(s.repetitions, [&] { return referenceNominal(c, g, PrecisionProfile{}); }).first);
        series[1].ms.push_back(
            timed(s.repetitions, [&] { return renderReference(c, g, PrecisionProfile{}); }).first);
    }
    for (const DriverRun& run : jobs.runs) {
        if (!run.info) continue;
        Series d{run.backend, {}, "render", {}};
        for (std::size_t i = 0; i < p.cases.size(); ++i) {
            const JobResult& r = run.results[p.job[i]];
            d.ms.push_back(r.drawn ? median(r.timesMs) : std::nan(""));
            d.paths.push_back(r.path);
            if (!r.drawn) st.findings.push_back(run.backend + " " + p.names[i] + ": " + r.failure);
        }
        series.push_back(d);
    }
    Plot plot{"Render time per feature step (1: ambient + diffuse ... " +
                  std::to_string(p.cases.size()) + ": every feature)",
              "step",
              "time (ms)",
              false,
              true,
              {},
              {},
              ""};
    for (const Series& d : series) {
        PlotSeries ps{d.backend + " " + d.mode, {}, true};
        const double all = d.ms.back();
        for (std::size_t i = 0; i < d.ms.size(); ++i) {
            if (std::isnan(d.ms[i])) continue;
            st.table.rows.push_back({d.backend, d.paths[i], d.mode, std::to_string(i + 1),
                                     p.names[i], std::to_string(s.repetitions), num(d.ms[i]),
                                     std::isnan(all) ? "" : num(d.ms[i] / all)});
            ps.points.push_back({static_cast<double>(i + 1), d.ms[i]});
        }
        plot.series.push_back(ps);
        if (!std::isnan(all))
            st.findings.push_back(d.backend + " " + d.mode + ": ambient + diffuse costs " +
                                  formatFixed(100.0 * d.ms.front() / all, 1) +
                                  "% of every feature on");
    }
    st.plots.push_back(plot);
    return st;
}

}  // namespace shadecheck
