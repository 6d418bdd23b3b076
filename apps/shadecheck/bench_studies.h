// The studies of `shadecheck bench` (docs/bench.md): each planned first (the scenes and the
// renders it asks of the drivers), then, once every driver has drawn its renders in its own
// process (bench_driver.h), finished into a table and its plots (bench_page.h).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "bench_driver.h"
#include "bench_page.h"
#include "case.h"
#include "geometry.h"
#include "image.h"
#include "precision.h"

namespace shadecheck {

// The reference's name in the studies' tables, beside the backends' names.
inline constexpr const char* kReference = "reference";

struct BenchSettings {
    bool quick = false;
    int repetitions = 3;               // timed renders per measurement (the median is reported)
    std::vector<std::string> drivers;  // the backends besides the reference
    std::string casesDir;              // the catalogue (study e)
    std::string outDir;
    double timeoutSeconds = 600.0;  // per driver process
};

// The reference's correctly rounded nominal image alone, as the run's reference row draws it.
// The one place bench asks for it, so that a faster nominal path replaces it here.
Image referenceNominal(const Case& c, const SceneGeometry& geometry,
                       const PrecisionProfile& precision);
// What referenceNominal computes, for the page (changes with it).
std::string referenceNominalNote();

// The renders the studies ask of every driver, and, once drawn, what each driver gave.
class DriverJobs {
  public:
    // A render of a copy of c; its index into results.
    std::size_t add(const Case& c, const std::string& path, int repetitions, bool keepImage,
                    bool warmUp = true);
    const std::vector<RenderJob>& jobs() const { return jobs_; }
    // Every driver's renders, each driver in a process of its own, one after the other.
    void run(const BenchSettings& s);
    std::vector<DriverRun> runs;  // by BenchSettings::drivers

  private:
    std::deque<Case> cases_;  // stable addresses for the jobs
    std::vector<RenderJob> jobs_;
};

// The median of a job's times, "" where it was not drawn (its failure goes to `notes`).
std::string medianMs(const JobResult& r);

// a. The lecture's torus over segment counts: time against the error of Gouraud and Phong
// from the analytic truth, split into silhouette and interior.
struct TessellationPlan {
    std::vector<Case> gouraud, phong;  // by level
    std::vector<std::size_t> gouraudJob, phongJob;
};
TessellationPlan planTessellation(const BenchSettings& s, DriverJobs& jobs);
BenchStudy finishTessellation(const TessellationPlan& p, const BenchSettings& s,
                              const DriverJobs& jobs);

// b. Image sizes: time per pixel of each backend, and of the reference with and without
// bands.
struct SizesPlan {
    std::vector<Case> cases;  // by size
    std::vector<std::size_t> job;
};
SizesPlan planSizes(const BenchSettings& s, DriverJobs& jobs);
BenchStudy finishSizes(const SizesPlan& p, const BenchSettings& s, const DriverJobs& jobs);

// c. The reference's modes: nominal alone against nominal with the band.
BenchStudy referenceModes(const BenchSettings& s);

// d. The cost of each feature.
struct FeaturesPlan {
    std::vector<std::string> names;
    std::vector<Case> cases;
    std::vector<std::size_t> job;
};
FeaturesPlan planFeatures(const BenchSettings& s, DriverJobs& jobs);
BenchStudy finishFeatures(const FeaturesPlan& p, const BenchSettings& s, const DriverJobs& jobs);

// e. The catalogue's default run, stage by stage (bench_stages.cpp).
BenchStudy runStages(const BenchSettings& s);

}  // namespace shadecheck
