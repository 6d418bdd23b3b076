#include "bench.h"

#include <unistd.h>

#include <filesystem>
#include <thread>

#include "atomic_file.h"
#include "bench_studies.h"
#include "bench_target.h"

namespace shadecheck {

std::vector<std::string> benchStudyIds() {
    return {"a_tessellation", "b_sizes",  "c_reference_modes",
            "d_features",     "e_stages", "f_target_torus"};
}

int benchCommand(const BenchOptions& o, std::ostream& out, std::ostream& err) {
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    if (ec) {
        err << o.outDir << ": " << ec.message() << "\n";
        return 2;
    }
    BenchSettings s;
    s.quick = o.quick;
    s.repetitions = o.quick ? 1 : std::max(1, o.repetitions);
    s.drivers = o.drivers;
    s.casesDir = o.casesDir;
    s.outDir = o.outDir;
    s.timeoutSeconds = o.timeoutSeconds;

    // Every driver's renders of studies a, b, d and f first, each driver in its own process,
    // before the reference's (which uses every core) runs in this one.
    DriverJobs jobs;
    TessellationPlan tessellation = planTessellation(s, jobs);
    SizesPlan sizes = planSizes(s, jobs);
    FeaturesPlan features = planFeatures(s, jobs);
    TargetPlan target = planTarget(s, jobs);
    out << "bench: " << jobs.jobs().size() << " renders on each of " << s.drivers.size()
        << " drivers\n";
    out.flush();
    jobs.run(s);
    bool failed = false;
    for (const DriverRun& r : jobs.runs) {
        if (!r.info) {
            out << "skip " << r.backend << ": " << r.startFailure << "\n";
            continue;
        }
        std::size_t drawn = 0;
        for (const JobResult& j : r.results) drawn += j.drawn;
        out << "backend " << r.backend << ": " << r.info->renderer << ", " << drawn << " of "
            << r.results.size() << " renders\n";
        failed = failed || drawn != r.results.size();
    }

    std::vector<BenchStudy> studies;
    out << "a. tessellation\n" << std::flush;
    studies.push_back(finishTessellation(tessellation, s, jobs));
    out << "b. image sizes\n" << std::flush;
    studies.push_back(finishSizes(sizes, s, jobs));
    out << "c. reference modes\n" << std::flush;
    studies.push_back(referenceModes(s));
    out << "d. features\n" << std::flush;
    studies.push_back(finishFeatures(features, s, jobs));
    out << "e. stages\n" << std::flush;
    studies.push_back(runStages(s));
    out << "f. the targets' torus\n" << std::flush;
    studies.push_back(finishTarget(target, s, jobs));

    for (const BenchStudy& st : studies) {
        std::string path = (std::filesystem::path(o.outDir) / (st.id + ".csv")).string();
        if (Result<void> w = writeFileAtomically(path, csvText(st.table)); !w) {
            err << formatError(w.error()) << "\n";
            return 2;
        }
    }
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    std::string machine = "Measured on " + std::string(host) + " (" +
                          std::to_string(std::thread::hardware_concurrency()) +
                          " hardware threads)" + (o.quick ? ", --quick" : "") +
                          "; times are medians of " + std::to_string(s.repetitions) +
                          " repetitions (std::chrono::steady_clock), errors in 8-bit LSB.";
    std::string page = (std::filesystem::path(o.outDir) / "bench.html").string();
    if (Result<void> w = writeFileAtomically(page, benchPage(studies, machine)); !w) {
        err << formatError(w.error()) << "\n";
        return 2;
    }
    out << "bench: " << std::filesystem::absolute(page).string() << "\n";
    return failed ? 1 : 0;
}

}  // namespace shadecheck
