#include "row_images.h"

#include "error_images.h"

namespace shadecheck {

namespace {
constexpr int kZoomRadius = 8;  // a 16 x 16 pixel region around the worst pixel
constexpr int kZoomScale = 12;  // each pixel 12 x 12 screen pixels
}  // namespace

std::string rowImageBase(const std::string& backend, const std::string& path) {
    return backend + (path.empty() ? "" : "-" + path);
}

void writeRowImages(ImageStore& store, const ImageScales& scales, const BandImage& band,
                    const Image& driver, const PixelJudgement& j, CaseResult& r) {
    const std::string& id = r.caseId;
    const std::string base = rowImageBase(r.backend, r.path);
    const Image heatmap = errorHeatmap(j, scales.heatmapLsb);
    r.heatmapImage = store.png(id, base + "-heatmap", heatmap);
    // With no pixel outside the band, the mask is the driver image dimmed and says nothing
    // (issue 13: a lighter report).
    if (!j.pass()) r.maskImage = store.png(id, base + "-mask", causeMask(j, driver));
    // A row inside its band: the band's width, the float maps and the worst region say
    // nothing its heatmap does not (issue 13: a lighter report).
    if (r.status == Status::pass) return;

    std::vector<float> width = bandWidthLsb(band);
    r.bandWidthImage = store.png(id, base + "-band",
                                 lsbHeatmap(width, band.width, band.height, scales.bandWidthLsb));
    // The band's width, the error, and how far beyond the band, per pixel, in LSB (OpenEXR
    // keeps channels sorted by name: bandwidth, error, excess).
    std::vector<float> exr(band.size() * 3, 0.f);
    for (std::size_t i = 0; i < band.size(); ++i) {
        exr[i * 3] = width[i];
        exr[i * 3 + 1] = i < j.errorLsb.size() ? j.errorLsb[i] : 0.f;
        exr[i * 3 + 2] = i < j.excessLsb.size() ? j.excessLsb[i] : 0.f;
    }
    r.errorExr = store.exr(id, base + "-error", band.width, band.height,
                           {"bandwidth", "error", "excess"}, exr);

    const WorstPixel& w = r.judgement.worst;
    if (w.x < 0 || w.y < 0) return;
    auto zoom = [&](const Image& image) {
        return magnifyRegion(image, w.x, w.y, kZoomRadius, kZoomScale);
    };
    r.zoomReferenceImage = store.png(id, base + "-zoom-reference", zoom(band.nominalImage()));
    r.zoomDriverImage = store.png(id, base + "-zoom-driver", zoom(driver));
    r.zoomHeatmapImage = store.png(id, base + "-zoom-heatmap", zoom(heatmap));
}

}  // namespace shadecheck
