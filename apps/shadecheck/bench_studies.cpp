#include "bench_studies.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "analytic.h"
#include "artefacts.h"
#include "bench_scenes.h"
#include "bench_stats.h"
#include "coverage_regions.h"
#include "error_images.h"
#include "number_format.h"
#include "pipeline.h"
#include "variant.h"

namespace shadecheck {

Image referenceNominal(const Case& c, const SceneGeometry& geometry,
                       const PrecisionProfile& precision) {
    return renderNominal(c, geometry, precision);
}

std::string referenceNominalNote() {
    return "The reference's \"nominal\" is renderNominal: the vertex stage without the band's "
           "intervals and the nominal pass alone; \"nominal + band\" is renderReference, both "
           "passes with shared edges and interval lighting.";
}

std::size_t DriverJobs::add(const Case& c, const std::string& path, int repetitions, bool keepImage,
                            bool warmUp) {
    cases_.push_back(c);
    jobs_.push_back({&cases_.back(), path, repetitions, keepImage, warmUp});
    return jobs_.size() - 1;
}

void DriverJobs::run(const BenchSettings& s) {
    runs.clear();
    for (const std::string& d : s.drivers)
        runs.push_back(measureDriver(d, jobs_,
                                     (std::filesystem::path(s.outDir) / (".scratch-" + d)).string(),
                                     s.timeoutSeconds));
}

std::string medianMs(const JobResult& r) {
    return r.drawn ? csvNumber(median(r.timesMs)) : "";
}

namespace {

std::string num(double v) {
    return csvNumber(v);
}
std::string count(std::size_t v) {
    return std::to_string(v);
}

struct Level {
    int n1, n2;
};

std::vector<Level> tessellationLevels(bool quick) {
    if (quick) return {{4, 3}, {16, 8}, {64, 32}};
    return {{4, 3}, {8, 4}, {16, 8}, {32, 16}, {64, 32}, {128, 64}, {256, 128}, {512, 256}};
}

int tessellationSize(bool quick) {
    return quick ? 96 : 256;
}

// The study-a error columns of an image against the truth.
std::vector<std::string> errorColumns(const Image& image, const Image& truth,
                                      const CoverageRegions& regions) {
    std::vector<float> d = differenceLsb(image, truth);
    CoverageSplit split = splitByRegion(d, regions);
    DifferenceStats all = differenceStats(d);
    return {count(split.interior.pixels),
            count(split.silhouette.pixels),
            count(split.backgroundPixels),
            num(split.interior.maxLsb),
            num(split.interior.meanLsb),
            num(split.interior.fractionOver1Lsb),
            num(split.silhouette.maxLsb),
            num(split.silhouette.meanLsb),
            num(split.silhouette.fractionOver1Lsb),
            num(all.maxLsb),
            num(all.meanLsb)};
}

double field(const CsvTable& t, const std::vector<std::string>& row, const char* name) {
    int k = t.column(name);
    return k < 0 || row[k].empty() ? std::nan("") : std::stod(row[k]);
}

}  // namespace

TessellationPlan planTessellation(const BenchSettings& s, DriverJobs& jobs) {
    TessellationPlan p;
    const int size = tessellationSize(s.quick);
    for (Level l : tessellationLevels(s.quick)) {
        Case c = lectureTorus(l.n1, l.n2, size, size);
        p.gouraud.push_back(caseForVariant(c, Variant::gouraud));
        p.phong.push_back(caseForVariant(c, Variant::phong));
        p.gouraudJob.push_back(jobs.add(p.gouraud.back(), "", s.repetitions, true));
        p.phongJob.push_back(jobs.add(p.phong.back(), "", s.repetitions, true));
    }
    return p;
}

BenchStudy finishTessellation(const TessellationPlan& p, const BenchSettings& s,
                              const DriverJobs& jobs) {
    BenchStudy st;
    st.id = "a_tessellation";
    st.title = "a. The lecture's torus, tessellated: time against error";
    st.what =
        "The lecture's torus (R1 = 1, R2 = 0.35) from " + std::to_string(p.gouraud.front().width) +
        " x " + std::to_string(p.gouraud.front().height) +
        " pixels, at segment counts N1 x N2 in a geometric series (N1 : N2 about 2 : 1), drawn "
        "Gouraud (smooth) and Phong shaded by each backend (the first of its paths that can "
        "express the view) and by the reference (its nominal image). time_ms: the median of " +
        std::to_string(s.repetitions) +
        " render() calls in process (after one untimed), the drivers each in a forked child. "
        "Error: per pixel the largest channel's |image - analytic truth| in LSB (the truth ray-"
        "cast at the pixel centers, lit per pixel), split into the interior (both the "
        "tessellated and the exact surface surely cover the pixel: shading) and the silhouette "
        "(they cover it differently, or the tessellated outline passes within the snapping "
        "distance of its center: geometry). fraction_over_1_lsb: of the region's pixels. At coarse "
        "segment counts the interior error includes geometry too: both surfaces cover the "
        "pixel, but at different points.";
    st.table.header = {"backend",
                       "path",
                       "view",
                       "n1",
                       "n2",
                       "triangles",
                       "width",
                       "height",
                       "repetitions",
                       "time_ms",
                       "interior_pixels",
                       "silhouette_pixels",
                       "background_pixels",
                       "interior_max_lsb",
                       "interior_mean_lsb",
                       "interior_fraction_over_1_lsb",
                       "silhouette_max_lsb",
                       "silhouette_mean_lsb",
                       "silhouette_fraction_over_1_lsb",
                       "max_lsb",
                       "mean_lsb"};
    const Image truth = renderAnalytic(p.gouraud.front());  // the same for every level
    for (std::size_t l = 0; l < p.gouraud.size(); ++l) {
        const Case& g = p.gouraud[l];
        const Torus& torus = std::get<Torus>(g.objects[0].shape);
        const SceneGeometry geometry = buildGeometry(g);
        const CoverageRegions regions = caseRegions(g, geometry);
        auto row = [&](const std::string& backend, const std::string& path, const char* view,
                       const std::string& ms, const Image& image) {
            std::vector<std::string> r = {backend,
                                          path,
                                          view,
                                          std::to_string(torus.N1),
                                          std::to_string(torus.N2),
                                          std::to_string(2 * torus.N1 * torus.N2),
                                          std::to_string(g.width),
                                          std::to_string(g.height),
                                          std::to_string(s.repetitions),
                                          ms};
            for (std::string& e : errorColumns(image, truth, regions)) r.push_back(std::move(e));
            st.table.rows.push_back(std::move(r));
        };
        for (const auto& [view, c] :
             {std::pair<const char*, const Case*>{"gouraud", &g}, {"phong", &p.phong[l]}}) {
            const Case& viewCase = *c;  // Clang 14 cannot capture a structured binding
            auto [ms, image] = timed(s.repetitions, [&] {
                return referenceNominal(viewCase, geometry, PrecisionProfile{});
            });
            row(kReference, "nominal", view, num(ms), image);
        }
        for (const DriverRun& run : jobs.runs) {
            if (!run.info) continue;
            for (const auto& [view, job] :
                 {std::pair<const char*, std::size_t>{"gouraud", p.gouraudJob[l]},
                  {"phong", p.phongJob[l]}}) {
                const JobResult& r = run.results[job];
                if (!r.drawn || !r.image) {
                    st.findings.push_back(run.backend + " " + view + " " +
                                          std::to_string(torus.N1) + "x" +
                                          std::to_string(torus.N2) + ": not drawn: " + r.failure);
                    continue;
                }
                row(run.backend, r.path, view, medianMs(r), *r.image);
            }
        }
    }
    // The plots: time against interior error per view with its Pareto front, and the
    // interior error against N1 (the order of convergence).
    for (const char* view : {"gouraud", "phong"}) {
        Plot time{std::string("Time against interior error, ") + view,
                  "render time (ms)",
                  "interior mean error (LSB)",
                  true,
                  true,
                  {},
                  {},
                  "Pareto front"};
        Plot order{std::string("Interior error against segments, ") + view,
                   "N1 (segments)",
                   "interior mean error (LSB)",
                   true,
                   true,
                   {},
                   {},
                   ""};
        std::vector<TimeError> points;
        std::string orders;
        struct Source {
            std::vector<double> n1, ms, err;
        };
        std::map<std::string, Source> bySource;
        std::vector<std::string> sources;
        for (const std::vector<std::string>& r : st.table.rows) {
            if (r[2] != view) continue;
            std::string name = r[0] + " " + r[1];
            if (!bySource.count(name)) sources.push_back(name);
            Source& source = bySource[name];
            source.n1.push_back(field(st.table, r, "n1"));
            source.ms.push_back(field(st.table, r, "time_ms"));
            source.err.push_back(field(st.table, r, "interior_mean_lsb"));
            points.push_back({source.ms.back(), source.err.back()});
        }
        for (const std::string& name : sources) {
            const Source& source = bySource[name];
            PlotSeries t{name, {}, true}, o{name, {}, true};
            for (std::size_t i = 0; i < source.n1.size(); ++i) {
                t.points.push_back({source.ms[i], source.err[i]});
                o.points.push_back({source.n1[i], source.err[i]});
            }
            time.series.push_back(t);
            order.series.push_back(o);
            std::optional<double> slope = convergenceOrder(source.n1, source.err);
            orders += (orders.empty() ? "" : ", ") + name + " " +
                      (slope ? formatFixed(*slope, 2) : std::string("(too few points)"));
        }
        st.findings.push_back(std::string("Fitted order of convergence, ") + view +
                              " (the least-squares slope of log interior mean error against "
                              "log N1; -2 is second order; it flattens where the error reaches "
                              "the 8-bit rounding): " +
                              orders);
        for (std::size_t i : paretoFront(points))
            time.marked.push_back({points[i].timeMs, points[i].errorLsb});
        st.plots.push_back(time);
        st.plots.push_back(order);
    }
    return st;
}

SizesPlan planSizes(const BenchSettings& s, DriverJobs& jobs) {
    SizesPlan p;
    std::vector<int> sizes =
        s.quick ? std::vector<int>{128, 256} : std::vector<int>{128, 256, 512, 1024, 2048};
    for (int size : sizes) {
        p.cases.push_back(s.quick ? lectureTorus(32, 16, size, size)
                                  : lectureTorus(128, 64, size, size));
        p.job.push_back(jobs.add(p.cases.back(), "", s.repetitions, false));
    }
    return p;
}

BenchStudy finishSizes(const SizesPlan& p, const BenchSettings& s, const DriverJobs& jobs) {
    BenchStudy st;
    st.id = "b_sizes";
    st.title = "b. Image size: time per pixel";
    const Torus& torus = std::get<Torus>(p.cases.front().objects[0].shape);
    st.what = "The lecture's torus of " + std::to_string(torus.N1) + " x " +
              std::to_string(torus.N2) +
              " segments, Gouraud, at square sizes in powers of two: the median of " +
              std::to_string(s.repetitions) +
              " render() calls per backend (its first path that can draw it), and the "
              "reference's nominal image alone and with its band (renderReference at the spec's "
              "minimum precision), per pixel.";
    st.findings.push_back(referenceNominalNote());
    st.table.header = {"backend",     "path",    "mode",
                       "width",       "height",  "pixels",
                       "repetitions", "time_ms", "time_per_pixel_ns"};
    auto row = [&](const std::string& backend, const std::string& path, const std::string& mode,
                   const Case& c, double ms) {
        const double pixels = static_cast<double>(c.width) * c.height;
        st.table.rows.push_back({backend, path, mode, std::to_string(c.width),
                                 std::to_string(c.height), num(pixels),
                                 std::to_string(s.repetitions), num(ms), num(ms * 1e6 / pixels)});
    };
    for (std::size_t i = 0; i < p.cases.size(); ++i) {
        const Case& c = p.cases[i];
        const SceneGeometry g = buildGeometry(c);
        const double nominalMs =
            timed(s.repetitions, [&] { return referenceNominal(c, g, PrecisionProfile{}); }).first;
        const double bandMs =
            timed(s.repetitions, [&] { return renderReference(c, g, PrecisionProfile{}); }).first;
        row(kReference, "nominal", "nominal", c, nominalMs);
        row(kReference, "band", "nominal + band", c, bandMs);
        for (const DriverRun& run : jobs.runs) {
            if (!run.info) continue;
            const JobResult& r = run.results[p.job[i]];
            if (!r.drawn) {
                st.findings.push_back(run.backend + " " + std::to_string(c.width) +
                                      ": not drawn: " + r.failure);
                continue;
            }
            const double ms = median(r.timesMs);
            row(run.backend, r.path, "render", c, ms);
            // The targets compare the reference with llvmpipe, side by side.
            if (run.backend == "gl-llvmpipe" && ms > 0.0)
                st.findings.push_back(
                    std::to_string(c.width) + " x " + std::to_string(c.height) +
                    ": the reference's nominal takes " + formatFixed(nominalMs / ms, 2) +
                    " x gl-llvmpipe's time, nominal + band " + formatFixed(bandMs / ms, 2) + " x");
        }
    }
    Plot plot{"Time per pixel against image size",
              "pixels",
              "time per pixel (ns)",
              true,
              true,
              {},
              {},
              ""};
    std::map<std::string, std::size_t> seriesOf;
    for (const std::vector<std::string>& r : st.table.rows) {
        std::string name = r[0] + " " + r[2];
        if (!seriesOf.count(name)) {
            seriesOf[name] = plot.series.size();
            plot.series.push_back({name, {}, true});
        }
        plot.series[seriesOf[name]].points.push_back(
            {field(st.table, r, "pixels"), field(st.table, r, "time_per_pixel_ns")});
    }
    st.plots.push_back(plot);
    return st;
}

}  // namespace shadecheck
