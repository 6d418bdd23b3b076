#include "artefacts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <type_traits>
#include <variant>

#include "analytic.h"
#include "error_images.h"
#include "image_io.h"
#include "pipeline.h"
#include "run_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr const char* kGouraudSuffix = "~gouraud";
constexpr const char* kPhongSuffix = "~phong";
constexpr int kZoomRadius = 8;  // a 16 x 16 pixel region around the worst pixel
constexpr int kZoomScale = 12;  // each pixel 12 x 12 screen pixels

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The case a variant id came from.
std::string baseOf(const std::string& variantId) {
    return variantId.substr(0, variantId.rfind('~'));
}

// "backend path": the source of an image in the comparisons.
std::string sourceOf(const CaseResult& r) {
    return r.path.empty() ? r.backend : r.backend + " " + r.path;
}

double luma(const std::uint8_t* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

const Image* findImage(const std::vector<JudgedImage>& images, const std::string& source) {
    for (const JudgedImage& j : images)
        if (j.source == source) return &j.image;
    return nullptr;
}

}  // namespace

DifferenceStats differenceStats(const std::vector<float>& perPixelLsb) {
    DifferenceStats s;
    if (perPixelLsb.empty()) return s;
    std::vector<float> sorted = perPixelLsb;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0.0;
    for (float v : sorted) sum += v;
    s.maxLsb = sorted.back();
    s.meanLsb = sum / static_cast<double>(sorted.size());
    // The smallest value that at least 99% of the pixels do not exceed.
    auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size())));
    s.p99Lsb = sorted[std::max<std::size_t>(rank, 1) - 1];
    return s;
}

double highlightEnergyLost(const Image& gouraud, const Image& phong) {
    if (gouraud.width != phong.width || gouraud.height != phong.height) return 0.0;
    double lost = 0.0, total = 0.0;
    for (int y = 0; y < phong.height; ++y)
        for (int x = 0; x < phong.width; ++x) {
            double p = luma(phong.pixel(x, y)), g = luma(gouraud.pixel(x, y));
            lost += std::max(0.0, p - g);
            total += p;
        }
    return total > 0.0 ? lost / total : 0.0;
}

bool hasInterpolationVariants(const Case& c) {
    if (!c.render.lighting || c.expect != Expectation::pass) return false;
    bool mesh = false;
    for (const Object& o : c.objects) {
        if (o.normalMap) return false;
        mesh = mesh || std::holds_alternative<Torus>(o.shape) ||
               std::holds_alternative<Sphere>(o.shape) ||
               std::holds_alternative<PlaneGrid>(o.shape);
    }
    return mesh;
}

bool hasAnalyticTruth(const Case& c) {
    for (const Object& o : c.objects)
        if (o.texture || o.normalMap) return false;
    return true;
}

bool isVariantId(const std::string& id) {
    return endsWith(id, kGouraudSuffix) || endsWith(id, kPhongSuffix);
}

ReportExtras::ReportExtras(std::string outDir, std::ostream& err, double heatmapScaleLsb,
                           double bandWidthScaleLsb)
    : outDir_(std::move(outDir)),
      err_(err),
      heatmapScaleLsb_(heatmapScaleLsb),
      bandWidthScaleLsb_(bandWidthScaleLsb) {}

void ReportExtras::addVariants(std::vector<PreparedCase>& cases) {
    std::size_t n = cases.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!hasInterpolationVariants(cases[i].c)) continue;
        variantBases_.push_back(cases[i].c.id);
        // The shade model does not change the tessellation: the geometry is shared.
        for (auto [model, suffix] :
             {std::pair{ShadeModel::smooth, kGouraudSuffix}, {ShadeModel::phong, kPhongSuffix}}) {
            PreparedCase v = cases[i];
            v.c.id += suffix;
            v.c.render.shadeModel = model;
            v.c.summary = std::string(model == ShadeModel::smooth ? "Gouraud" : "Phong") +
                          " variant of " + cases[i].c.id;
            cases.push_back(std::move(v));
        }
    }
}

std::string ReportExtras::writePng(const std::string& caseId, const std::string& name,
                                   const Image& img) {
    fs::path rel = fs::path("images") / safeName(caseId) / (safeName(name) + ".png");
    fs::path full = fs::path(outDir_) / rel;
    std::error_code ec;
    fs::create_directories(full.parent_path(), ec);
    Result<void> w = shadecheck::writePng(full.string(), img);
    if (!w) {
        err_ << w.error().message << "\n";
        return "";
    }
    return rel.generic_string();
}

std::string ReportExtras::writeExr(const std::string& caseId, const std::string& name, int width,
                                   int height, const std::vector<float>& values) {
    fs::path rel = fs::path("images") / safeName(caseId) / (safeName(name) + ".exr");
    fs::path full = fs::path(outDir_) / rel;
    std::error_code ec;
    fs::create_directories(full.parent_path(), ec);
    Result<void> w = shadecheck::writeExr(full.string(), width, height,
                                          {"bandwidth", "error", "excess"}, values);
    if (!w) {
        err_ << w.error().message << "\n";
        return "";
    }
    return rel.generic_string();
}

void ReportExtras::judged(const BandImage& band, const Image& driver, const Judgement& j,
                          CaseResult& r) {
    std::string base = r.backend + (r.path.empty() ? "" : "-" + r.path);
    drivers_[r.caseId].push_back(judgedImage(sourceOf(r), band, driver));
    if (isVariantId(r.caseId)) {
        // Only the images the comparison needs: the reference's, once per variant.
        if (!reference_.count(r.caseId)) reference_.emplace(r.caseId, band.nominalImage());
        return;
    }
    std::vector<float> width = bandWidthLsb(band);
    r.bandWidthImage = writePng(r.caseId, base + "-band",
                                lsbHeatmap(width, band.width, band.height, bandWidthScaleLsb_));

    // The band's width, the error, and how far beyond the band, per pixel, in LSB.
    std::vector<float> exr(band.size() * 3, 0.f);
    for (std::size_t i = 0; i < band.size(); ++i) {
        exr[i * 3] = width[i];
        exr[i * 3 + 1] = i < j.errorLsb.size() ? j.errorLsb[i] : 0.f;
        exr[i * 3 + 2] = i < j.excessLsb.size() ? j.excessLsb[i] : 0.f;
    }
    r.errorExr = writeExr(r.caseId, base + "-error", band.width, band.height, exr);

    if (r.worst.x < 0 || r.worst.y < 0) return;
    const int x = r.worst.x, y = r.worst.y;
    r.zoomReferenceImage =
        writePng(r.caseId, base + "-zoom-reference",
                 magnifyRegion(band.nominalImage(), x, y, kZoomRadius, kZoomScale));
    r.zoomDriverImage = writePng(r.caseId, base + "-zoom-driver",
                                 magnifyRegion(driver, x, y, kZoomRadius, kZoomScale));
    r.zoomHeatmapImage =
        writePng(r.caseId, base + "-zoom-heatmap",
                 magnifyRegion(errorHeatmap(j, heatmapScaleLsb_), x, y, kZoomRadius, kZoomScale));
}

DifferenceStats ReportExtras::compare(const std::string& caseId, const std::string& name,
                                      const Image& a, const Image& b) {
    std::vector<float> d = differenceLsb(a, b);
    DifferenceStats s = differenceStats(d);
    if (!d.empty())
        s.image = writePng(caseId, name, lsbHeatmap(d, a.width, a.height, heatmapScaleLsb_));
    return s;
}

void ReportExtras::afterCase(const PreparedCase& pc, std::vector<CaseResult>& results) {
    const std::string& id = pc.c.id;
    if (isVariantId(id)) {
        // The reference of a variant that no driver drew: rendered here, nominal only.
        if (!reference_.count(id))
            reference_.emplace(
                id, renderReference(pc.c, pc.geometry, PrecisionProfile{}).nominalImage());
        return;
    }
    // The analytic truth, once per case, for every row of the case (where it models it).
    if (hasAnalyticTruth(pc.c)) {
        Image truth = renderAnalytic(pc.c);
        std::string truthPath = writePng(id, "analytic", truth);
        for (auto it = results.rbegin(); it != results.rend() && it->caseId == id; ++it)
            it->analyticImage = truthPath;
        if (std::find(variantBases_.begin(), variantBases_.end(), id) != variantBases_.end())
            truth_.emplace(id, std::move(truth));
    }

    // Every pair of drivers that both drew the case; not a negative case, whose band is
    // perturbed on purpose and so cannot tell a difference it allows from one it does not.
    auto found = drivers_.find(id);
    if (found == drivers_.end()) return;
    if (pc.c.expect == Expectation::fail) {
        drivers_.erase(found);
        return;
    }
    // In the order of the case's rows: with --jobs, backends are judged in any order.
    std::vector<std::string> rowOrder;
    for (auto it = results.rbegin(); it != results.rend() && it->caseId == id; ++it)
        rowOrder.insert(rowOrder.begin(), sourceOf(*it));
    auto rank = [&](const std::string& source) {
        return std::find(rowOrder.begin(), rowOrder.end(), source) - rowOrder.begin();
    };
    auto& images = found->second;
    std::stable_sort(images.begin(), images.end(),
                     [&](const auto& a, const auto& b) { return rank(a.source) < rank(b.source); });
    for (std::size_t a = 0; a < images.size(); ++a)
        for (std::size_t b = a + 1; b < images.size(); ++b) {
            DriverDifference d = compareDrivers(id, images[a], images[b]);
            // An image only where they differ: identical pairs are most of them.
            if (d.pixelsDiffering > 0) {
                const Image& ia = images[a].image;
                d.stats.image = writePng(id, "diff-" + d.a + "-vs-" + d.b,
                                         lsbHeatmap(differenceLsb(ia, images[b].image), ia.width,
                                                    ia.height, heatmapScaleLsb_));
            }
            differences_.push_back(std::move(d));
        }
    drivers_.erase(found);
}

void ReportExtras::addArtefacts(RunReport& report, const std::string& caseId,
                                const std::vector<CaseResult>& variantRows) {
    const Image* truth = truth_.count(caseId) ? &truth_.at(caseId) : nullptr;
    std::string truthPath;
    for (const CaseResult& r : report.results)
        if (r.caseId == caseId && !r.analyticImage.empty()) truthPath = r.analyticImage;

    // One comparison: the three difference maps and the energy Gouraud loses.
    auto fill = [&](InterpolationArtefacts& a, const Image& g, const Image& p,
                    const std::string& name) {
        a.gouraudPhong = compare(caseId, name + "-gouraud-vs-phong", g, p);
        if (truth) {
            a.truthImage = truthPath;
            a.gouraudTruth = compare(caseId, name + "-gouraud-vs-truth", g, *truth);
            a.phongTruth = compare(caseId, name + "-phong-vs-truth", p, *truth);
        }
        a.highlightEnergyLost = highlightEnergyLost(g, p);
    };

    const std::string gId = caseId + kGouraudSuffix, pId = caseId + kPhongSuffix;
    if (reference_.count(gId) && reference_.count(pId)) {
        InterpolationArtefacts a;
        a.caseId = caseId;
        a.source = "reference";
        a.gouraudImage = writePng(caseId, "reference-gouraud", reference_.at(gId));
        a.phongImage = writePng(caseId, "reference-phong", reference_.at(pId));
        fill(a, reference_.at(gId), reference_.at(pId), "reference");
        report.artefacts.push_back(std::move(a));
    }

    // Each driver source, in the order its rows came.
    std::vector<std::string> sources;
    for (const CaseResult& r : variantRows)
        if (baseOf(r.caseId) == caseId &&
            std::find(sources.begin(), sources.end(), sourceOf(r)) == sources.end())
            sources.push_back(sourceOf(r));
    const auto& gImages = drivers_[gId];
    const auto& pImages = drivers_[pId];
    for (const std::string& source : sources) {
        InterpolationArtefacts a;
        a.caseId = caseId;
        a.source = source;
        const Image* g = findImage(gImages, source);
        const Image* p = findImage(pImages, source);
        for (const CaseResult& r : variantRows) {
            if (baseOf(r.caseId) != caseId || sourceOf(r) != source) continue;
            bool gouraud = endsWith(r.caseId, kGouraudSuffix);
            (gouraud ? a.gouraudImage : a.phongImage) = r.driverImage;
            if ((gouraud ? g : p) == nullptr && a.notExpressible.empty())
                a.notExpressible = std::string(gouraud ? "Gouraud" : "Phong") + ": " +
                                   statusName(r.status) + (r.reason.empty() ? "" : ", " + r.reason);
        }
        if (g && p) fill(a, *g, *p, "artefacts-" + source);
        report.artefacts.push_back(std::move(a));
    }
}

void ReportExtras::finish(RunReport& report) {
    std::vector<CaseResult> variantRows;
    auto variant = [](const CaseResult& r) { return isVariantId(r.caseId); };
    std::copy_if(report.results.begin(), report.results.end(), std::back_inserter(variantRows),
                 variant);
    report.results.erase(std::remove_if(report.results.begin(), report.results.end(), variant),
                         report.results.end());
    for (const std::string& id : variantBases_) addArtefacts(report, id, variantRows);
    report.driverDifferences = std::move(differences_);
    report.bandWidthScaleLsb = bandWidthScaleLsb_;
    std::error_code ec;
    fs::path absolute = fs::absolute(outDir_, ec);
    if (!ec) report.runFolder = absolute.lexically_normal().generic_string();
}

}  // namespace shadecheck
