#include "case_run.h"

#include <future>
#include <mutex>
#include <optional>

#include "analytic.h"
#include "artefacts.h"
#include "coverage_regions.h"
#include "error_images.h"
#include "judge.h"
#include "parallel.h"
#include "perturbation.h"
#include "pipeline.h"
#include "progress.h"
#include "trace_text.h"

namespace shadecheck {

namespace {

// The verdict on one rendered image, from the case's expectation.
Status verdict(const Case& c, bool inBand) {
    if (c.expect == Expectation::fail)
        return inBand ? Status::unexpectedPass : Status::expectedFail;
    return inBand ? Status::pass : Status::fail;
}

// "backend path": the source of an image in the comparisons.
std::string sourceOf(const std::string& backend, const std::string& path) {
    return path.empty() ? backend : backend + " " + path;
}

// A reply that is no image, as a row's status and reason.
void setFailure(const RenderReply& reply, CaseResult& r) {
    switch (reply.kind) {
        case RenderReply::Kind::unsupported:
            r.status = Status::skip;
            break;
        case RenderReply::Kind::error:
            r.status = Status::fail;
            break;
        case RenderReply::Kind::crash:
            r.status = Status::crash;
            break;
        case RenderReply::Kind::timeout:
            r.status = Status::timeout;
            break;
        case RenderReply::Kind::image:
            return;
    }
    r.reason =
        reply.kind == RenderReply::Kind::error ? "render failed: " + reply.message : reply.message;
}

class CaseRunner {
  public:
    CaseRunner(const CasePlan& plan, const CaseRunContext& cx)
        : plan_(plan),
          cx_(cx),
          pc_(cx.cases[plan.caseIndex]),
          drawn_(plan.rows.size()),
          judged_(plan.rows.size()),
          views_(plan.views.size()),
          workerLocks_(cx.backends.size()) {}

    CaseOutcome run() {
        startReference();
        startReferenceArtefacts();
        forEachParallel(cx_.backends.size(), cx_.jobs, [&](std::size_t b) { drawBackend(b); });
        CaseOutcome out;
        for (std::size_t i = 0; i < plan_.rows.size(); ++i) {
            out.rows.push_back(std::move(drawn_[i].result));
            if (!drawn_[i].rerun.empty()) out.reruns.push_back(std::move(drawn_[i].rerun));
        }
        views(out);
        return out;
    }

  private:
    struct DrawnRow {
        CaseResult result;
        std::string rerun;  // the rerun's line, if there was one
    };

    // The bands, the reference's image, its variants and the analytic truth, each on a
    // thread of its own while the drivers draw (in their own processes), each from the
    // reference cache where the case is unchanged. The bands come first, since every row
    // waits for them: the rest is drawn after them, while the rows are judged, in the
    // memory the bands' drawing freed.
    void startReference() {
        for (const PrecisionProfile& p : plan_.bands)
            bands_.push_back(std::async(std::launch::async, [this, p] {
                                 return cx_.cache.band(pc_, p);
                             }).share());
        if (!bands_.empty())
            referencePath_ = std::async(std::launch::async, [this] {
                                 return cx_.images.png(pc_.c.id, "reference",
                                                       bands_.front().get().nominalImage());
                             }).share();
        for (Variant v : plan_.variants)
            referenceVariants_.push_back(std::async(std::launch::async, [this, v] {
                VariantDrawing d;
                // The case's own shading: its band's nominal image is the view, since the
                // nominal image of smooth and Phong shading does not depend on the profile
                // (test_nominal_image).
                const bool asDrawn =
                    !bands_.empty() && pc_.c.perturbations.empty() && drawsAsWritten(pc_.c, v);
                awaitBands();
                d.image =
                    asDrawn ? bands_.front().get().nominalImage() : cx_.cache.variantImage(pc_, v);
                d.imagePath =
                    cx_.images.png(pc_.c.id, std::string("reference-") + variantName(v), *d.image);
                return d;
            }));
        if (plan_.analyticTruth) {
            truth_ = std::async(std::launch::async, [this] {
                         awaitBands();
                         Image truth = cx_.cache.analyticTruth(pc_);
                         std::string path = cx_.images.png(pc_.c.id, "analytic", truth);
                         return std::pair{std::move(truth), std::move(path)};
                     }).share();
            // The silhouette and the interior, for the artefact views' errors from the truth.
            if (!plan_.variants.empty())
                regions_ = std::async(std::launch::async, [this] {
                               awaitBands();
                               return cx_.cache.regions(pc_);
                           }).share();
        }
    }

    void awaitBands() const {
        for (const std::shared_future<BandImage>& b : bands_) b.wait();
    }

    std::string truthPath() { return truth_.valid() ? truth_.get().second : ""; }

    // Backend b's rows, then its views, in the plan's order, drawn by its one worker one
    // after another; a view of a row's own shading is that row's image. Each drawn row is
    // judged and written on a thread of its own, since it waits for its band: the worker
    // meanwhile draws the next.
    void drawBackend(std::size_t b) {
        std::vector<std::future<void>> finishing;
        std::vector<bool> drawnAsRow(plan_.views.size());  // by plan view
        for (std::size_t i = 0; i < plan_.rows.size(); ++i) {
            const PlannedRow& row = plan_.rows[i];
            if (row.backend != b) continue;
            if (!row.skipReason.empty()) {  // it names the truth: it waits, the worker not
                finishing.push_back(std::async(
                    std::launch::async, [this, i] { drawn_[i] = skippedRow(plan_.rows[i]); }));
                continue;
            }
            CaseResult r = newRow(row);
            RenderReply reply = render(row, r);
            // The view of the row's own shading is the row's image, not a second drawing
            // (written on a thread of its own: the worker draws on).
            if (reply.kind == RenderReply::Kind::image)
                for (std::size_t v = 0; v < plan_.views.size(); ++v)
                    if (isOwnView(plan_.views[v], row)) {
                        drawnAsRow[v] = true;
                        finishing.push_back(std::async(
                            std::launch::async, [this, v, image = reply.image]() mutable {
                                views_[v] = viewOf(plan_.views[v], std::move(image));
                            }));
                    }
            finishing.push_back(
                std::async(std::launch::async,
                           [this, i, r = std::move(r), reply = std::move(reply)]() mutable {
                               drawn_[i] = finishRow(i, std::move(r), std::move(reply));
                           }));
        }
        for (std::size_t i = 0; i < plan_.views.size(); ++i)
            if (plan_.views[i].backend == b && !drawnAsRow[i]) views_[i] = drawView(plan_.views[i]);
        for (std::future<void>& f : finishing) f.get();
    }

    CaseResult newRow(const PlannedRow& row) const {
        CaseResult r;
        r.caseId = pc_.c.id;
        r.casePath = pc_.c.path;
        r.summary = pc_.c.summary;
        r.backend = cx_.backends[row.backend].name;
        r.path = row.path;
        return r;
    }

    DrawnRow skippedRow(const PlannedRow& row) {
        DrawnRow d;
        CaseResult& r = d.result = newRow(row);
        r.analyticImage = truthPath();
        r.status = Status::skip;
        r.reason = row.skipReason;
        r.baseline = row.baseline;
        return d;
    }

    // A drawn row judged, its images written, and drawn once more where it failed.
    DrawnRow finishRow(std::size_t index, CaseResult rendered, RenderReply reply) {
        const PlannedRow& row = plan_.rows[index];
        DrawnRow d;
        CaseResult& r = d.result = std::move(rendered);
        // The driver's image of the case's size needs no band: written now, while the band
        // may still be drawn. The row names it even where the judge then refuses the band.
        if (reply.kind == RenderReply::Kind::image && reply.image.width == pc_.c.width &&
            reply.image.height == pc_.c.height)
            r.driverImage = cx_.images.png(pc_.c.id, rowImageBase(r.backend, r.path), reply.image);
        r.analyticImage = truthPath();
        if (std::optional<Drawing> drawing = judged(row, std::move(reply), r)) {
            const BandImage& band = bands_[row.band].get();
            writeRowImages(cx_.images, cx_.scales, band, drawing->image, drawing->judgement, r);
            if (plan_.driverPairs)
                judged_[index] = judgedImage(sourceOf(r.backend, r.path), band, drawing->image);
            if (r.status == Status::fail) r.worstTrace = worstPixelTrace(row, r);
        }
        // A failure the baseline does not explain is drawn once more; one that then passes
        // was a flake (deqp-runner does the same). Only the rerun's verdict counts; its
        // images are kept beside the first ones ("-rerun"), to be compared by eye.
        if (applyBaseline(cx_.baseline, r)) {
            CaseResult again = newRow(row);
            if (std::optional<Drawing> drawing = draw(row, again)) {
                const std::string name = rowImageBase(again.backend, again.path) + "-rerun";
                const std::string& id = again.caseId;
                cx_.images.png(id, name, drawing->image);
                cx_.images.png(id, name + "-heatmap",
                               errorHeatmap(drawing->judgement, cx_.scales.heatmapLsb));
                cx_.images.png(id, name + "-mask", causeMask(drawing->judgement, drawing->image));
            }
            if (again.status == Status::pass) {
                r.status = Status::flake;
                r.reason = "failed, then passed on a rerun: " + r.reason;
            }
            d.rerun = "rerun " + resultLine(again) + " -> " + statusName(r.status);
        }
        return d;
    }

    // A driver's image with its judgement, pixel by pixel.
    struct Drawing {
        Image image;
        PixelJudgement judgement;
    };

    // Renders the row and judges the image, setting r's status, reason and judgement;
    // returns the image, if there is one that could be judged.
    std::optional<Drawing> draw(const PlannedRow& row, CaseResult& r) {
        RenderReply reply = render(row, r);
        return judged(row, std::move(reply), r);
    }

    // The row drawn by its backend's worker, which one thread at a time may ask; sets r's
    // render time.
    RenderReply render(const PlannedRow& row, CaseResult& r) {
        const std::lock_guard<std::mutex> lock(workerLocks_[row.backend]);
        RenderReply reply =
            cx_.workers[row.backend]->render({plan_.caseIndex, row.path}, cx_.timeoutSeconds);
        r.timeMs = reply.timeMs;
        return reply;
    }

    // The reply judged against the row's band, as draw() does.
    std::optional<Drawing> judged(const PlannedRow& row, RenderReply reply, CaseResult& r) {
        if (reply.kind != RenderReply::Kind::image) {
            setFailure(reply, r);
            return std::nullopt;
        }
        const BandImage& band = bands_[row.band].get();
        r.referenceImage = referencePath_.get();
        r.perturbation = perturbationDescription(pc_.c);
        Result<PixelJudgement> j =
            judge(band, reply.image, cx_.strict ? JudgeMode::strict : JudgeMode::band);
        if (!j) {
            r.status = Status::fail;
            r.reason = formatError(j.error());
            return std::nullopt;
        }
        r.judgement = *j;
        r.status = verdict(pc_.c, j->pass());
        if (!j->pass())
            r.reason = std::to_string(j->pixelsOutsideBand) + " of " + std::to_string(j->pixels) +
                       " pixels outside the band; worst at (" + std::to_string(j->worst.x) + ", " +
                       std::to_string(j->worst.y) + "), cause " + causeName(j->worst.cause);
        return Drawing{std::move(reply.image), std::move(*j)};
    }

    // The worst pixel of a failing row, explained (shadecheck explain's trace).
    std::string worstPixelTrace(const PlannedRow& row, const CaseResult& r) const {
        const WorstPixel& w = r.judgement.worst;
        Result<PixelTrace> trace =
            tracePixel(pc_.c, pc_.geometry, cx_.backends[row.backend].info->precision, w.x, w.y);
        if (!trace) return "";
        DriverSample driver = driverSampleOf(w, r.backend + " " + r.path);
        return traceText(*trace, &driver);
    }

    // Whether the view is the row's case as written: the same backend, path and shading.
    bool isOwnView(const PlannedView& view, const PlannedRow& row) const {
        return view.backend == row.backend && view.path == row.path &&
               drawsAsWritten(pc_.c, view.variant);
    }

    // The view drawn as `image`, written.
    VariantDrawing viewOf(const PlannedView& view, Image image) {
        VariantDrawing d;
        const std::string& backend = cx_.backends[view.backend].name;
        d.imagePath = cx_.images.png(
            pc_.c.id, rowImageBase(backend, view.path) + "-" + variantName(view.variant), image);
        d.image = std::move(image);
        return d;
    }

    VariantDrawing drawView(const PlannedView& view) {
        std::unique_lock<std::mutex> lock(workerLocks_[view.backend]);
        RenderReply reply = cx_.workers[view.backend]->render(
            {plan_.caseIndex, view.path, view.variant}, cx_.timeoutSeconds);
        lock.unlock();
        if (reply.kind == RenderReply::Kind::image) return viewOf(view, std::move(reply.image));
        VariantDrawing d;
        CaseResult r;
        setFailure(reply, r);
        d.failure = std::string(statusName(r.status)) + (r.reason.empty() ? "" : ", " + r.reason);
        return d;
    }

    // A source's interpolation artefacts, once the truth and its regions are drawn.
    InterpolationArtefacts artefactsOf(const SourceVariants& drawn) {
        const Image* truth = truth_.valid() ? &truth_.get().first : nullptr;
        const CoverageRegions* regions = regions_.valid() ? &regions_.get() : nullptr;
        return interpolationArtefacts(cx_.images, cx_.scales.heatmapLsb, pc_.c.id, drawn, truth,
                                      truthPath(), regions);
    }

    // The reference's artefacts, begun as soon as its views are drawn: the drivers may
    // still be drawing.
    void startReferenceArtefacts() {
        if (referenceVariants_.size() != 2) return;
        referenceArtefacts_ = std::async(std::launch::async, [this] {
            return artefactsOf(SourceVariants{"reference", referenceVariants_[0].get(),
                                              referenceVariants_[1].get()});
        });
    }

    // The interpolation artefacts (the reference's, then each source's in the plan's order)
    // and the driver pairs (in the rows' order), each on a thread of its own.
    void views(CaseOutcome& out) {
        std::vector<std::future<InterpolationArtefacts>> drivers;
        if (referenceArtefacts_.valid())
            for (std::size_t i = 0; i + 1 < plan_.views.size(); i += 2) {
                const PlannedView& v = plan_.views[i];
                drivers.push_back(
                    std::async(std::launch::async,
                               [this, i, source = sourceOf(cx_.backends[v.backend].name, v.path)] {
                                   return artefactsOf(SourceVariants{source, std::move(views_[i]),
                                                                     std::move(views_[i + 1])});
                               }));
            }
        std::vector<JudgedImage> images;
        for (std::optional<JudgedImage>& j : judged_)
            if (j) images.push_back(std::move(*j));
        out.differences = driverDifferences(cx_.images, cx_.scales.heatmapLsb, pc_.c.id, images);
        if (referenceArtefacts_.valid()) out.artefacts.push_back(referenceArtefacts_.get());
        for (std::future<InterpolationArtefacts>& f : drivers) out.artefacts.push_back(f.get());
    }

    const CasePlan& plan_;
    const CaseRunContext& cx_;
    const PreparedCase& pc_;
    std::vector<std::shared_future<BandImage>> bands_;  // by PlannedRow::band
    std::shared_future<std::string> referencePath_;
    std::vector<std::future<VariantDrawing>> referenceVariants_;  // by plan.variants
    std::shared_future<std::pair<Image, std::string>> truth_;
    std::shared_future<CoverageRegions> regions_;     // with the truth, for the artefact views
    std::vector<DrawnRow> drawn_;                     // by plan row
    std::vector<std::optional<JudgedImage>> judged_;  // by plan row, for the driver pairs
    std::vector<VariantDrawing> views_;               // by plan view
    std::vector<std::mutex> workerLocks_;             // by backend: one request at a time
    // Last: its thread reads the futures above, so it is joined before they go.
    std::future<InterpolationArtefacts> referenceArtefacts_;  // with two variants
};

}  // namespace

CaseOutcome runCase(const CasePlan& plan, const CaseRunContext& context) {
    return CaseRunner(plan, context).run();
}

}  // namespace shadecheck
