#include "raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "depth_order.h"
#include "edges.h"
#include "fragment.h"
#include "parallel.h"
#include "raster_setup.h"
#include "texture.h"
#include "vertex_stage.h"

namespace shadecheck {

namespace {

enum class Pass { nominal, band };

// The widest box (pixels) whose rows the nominal image alone tests whole.
constexpr int kNarrowBox = 4;

// A band of image rows, in GL window coordinates (y up): [begin, end).
struct Rows {
    int begin = 0;
    int end = 0;
};

class Rasterizer {
  public:
    Rasterizer(const Case& c, const VertexStage& stage, const PrecisionProfile& precision,
               Bands bands)
        : c_(c), fragments_(c, stage.lights, precision), bands_(bands) {
        band_.width = c.width;
        band_.height = c.height;
        band_.nominal.resize(band_.size() * 4);
        storedDepth_.resize(band_.size());
        if (bands == Bands::on) {
            band_.lo.resize(band_.size() * 4);
            band_.hi.resize(band_.size() * 4);
            band_.widest.assign(band_.size(), Cause::none);
            band_.coverageAmbiguous.assign(band_.size(), 0);
            definiteKey_.resize(band_.size());
            pairAt_.assign(band_.size(), 0);
            rowPairs_.resize(static_cast<std::size_t>(c.height));
            anyFragment_.assign(band_.size(), 0);
        }
        positionError_ = vertexPositionError(c, precision);
        edgeTolerance_ = 2.0 * positionError_;
        depthTolerance_ = c.render.depthTest ? precision.relativeError : 0.0;
        ordered_ = ordersFragments(c.render);
    }

    // Clears rows [rows.begin, rows.end) (GL window y) to the background and the cleared
    // depth 1.0: each strip's thread clears its own rows before it draws them.
    void clear(Rows rows) {
        const float b[4] = {background(0), background(1), background(2), background(3)};
        const std::size_t first = band_.index(0, c_.height - rows.end) * 4;
        const std::size_t last = band_.index(0, c_.height - rows.begin) * 4;
        for (std::size_t i = first; i < last; ++i) band_.nominal[i] = b[i % 4];
        if (bands_ == Bands::on)
            for (std::size_t i = first; i < last; ++i) band_.lo[i] = band_.hi[i] = b[i % 4];
        std::fill(storedDepth_.begin() + static_cast<std::ptrdiff_t>(first / 4),
                  storedDepth_.begin() + static_cast<std::ptrdiff_t>(last / 4), 1.0);
    }

    // Pixels beyond its edges a triangle may still cover.
    double margin() const { return edgeTolerance_ + 1.0; }

    void beginPass(Pass pass) {
        pass_ = pass;
        if (pass == Pass::band)
            for (std::vector<PixelPair>& row : rowPairs_)
                for (PixelPair& pair : row) {
                    pair.cover.close();
                    if (pair.cover.best < definiteKey_[pair.pixel])
                        definiteKey_[pair.pixel] = pair.cover.best;
                }
    }

    // Records every fragment at pixel (x, y), GL window coordinates, into `trace`.
    void traceAt(RasterTrace* trace, int x, int y) {
        trace_ = trace;
        tracedX_ = x;
        tracedY_ = y;
        trace->positionError = positionError_;
        trace->edgeTolerance = edgeTolerance_;
        trace->depthTolerance = depthTolerance_;
    }

    BandImage finish() {
        if (bands_ == Bands::off) return std::move(band_);
        // Nothing surely covers an ambiguous pixel: the background may show. Without an
        // order of fragments (EQUAL, NOTEQUAL), every fragment may fail the test.
        for (std::size_t p = 0; p < band_.size(); ++p)
            if ((band_.coverageAmbiguous[p] || (!ordered_ && anyFragment_[p])) &&
                definiteKey_[p].far()) {
                if (trace_ && p == tracedIndex()) trace_->backgroundJoins = true;
                for (int k = 0; k < 4; ++k) {
                    band_.lo[p * 4 + k] = std::min(band_.lo[p * 4 + k], background(k));
                    band_.hi[p * 4 + k] = std::max(band_.hi[p * 4 + k], background(k));
                }
            }
        if (trace_) {
            const std::size_t p = tracedIndex();
            for (int k = 0; k < 4; ++k) {
                trace_->nominal[k] = band_.nominal[p * 4 + k];
                trace_->lo[k] = band_.lo[p * 4 + k];
                trace_->hi[k] = band_.hi[p * 4 + k];
            }
            trace_->widest = band_.widest[p];
            trace_->coverageAmbiguous = band_.coverageAmbiguous[p] != 0;
            for (std::size_t i = 0; i < trace_->fragments.size() && i < nominalWins_.size(); ++i)
                trace_->fragments[i].nominal = nominalWins_[i];
        }
        return std::move(band_);
    }

  private:
    std::size_t tracedIndex() const { return band_.index(tracedX_, c_.height - 1 - tracedY_); }

    float background(int k) const {
        const Vec4d& b = c_.background;
        double v = k == 0 ? b.x : k == 1 ? b.y : k == 2 ? b.z : b.w;
        return static_cast<float>(std::clamp(v, 0.0, 1.0));
    }

    // What a fragment's inputs carry (the rest stays zero): the interpolated color unless
    // Phong lights the pixel, with its band ends only for the band; the eye-space position
    // and normal where Phong does; the texture coordinates where the object samples a
    // texture; the inputs one pixel right and up (their values only) for the band's slopes
    // and a texture's level of detail. The nominal value takes only the texture coordinates
    // from those neighbours, where the level of detail picks the filter; the band also their
    // color and eye space.
    struct Needs {
        bool shade = true, shadeBands = true, eye = true, texcoord = true, derivatives = true;
    };
    Needs needsOf(const Object& o) const {
        if (trace_) return {};
        const bool phong = phongLit();
        const bool band = pass_ == Pass::band;
        return {!phong, band, phong, textured(o),
                band || scaleMatters(o.texture) || scaleMatters(o.normalMap)};
    }

    // Phong shading lights each pixel (without lighting it interpolates as smooth shading).
    bool phongLit() const {
        return c_.render.lighting && c_.render.shadeModel == ShadeModel::phong;
    }
    // Whether the object's fragments read a texture or a normal map.
    static bool textured(const Object& o) { return o.texture || o.normalMap; }

    // Whether a nominal sample of the texture needs the neighbours' texture coordinates:
    // the scale factor picks its filter.
    static bool scaleMatters(const std::optional<Texture>& t) {
        return t && filterDependsOnScale(*t);
    }

    // How a triangle's fragments get their nominal color (nominalColor). Flat shading
    // without a texture gives them all one color (the provoking vertex's, with no slope),
    // evaluated once. A fragment's color follows from its vertex color and texture
    // coordinates alone (vertexColor) in flat or smooth shading, not Phong, with no texture
    // or one whose sample needs no derivatives. nominalColor is inlined as vertexColor is:
    // called, it cost the untextured torus of bench study b up to 15%.
    struct TriangleColor {
        bool constant = false;
        bool fromVertices = false;
        std::optional<Rgba> flat;  // the constant color, once evaluated
    };
    TriangleColor triangleColor(const SetupTriangle& t) const {
        return {t.provoking && !textured(*t.object) && trace_ == nullptr,
                !phongLit() && !scaleMatters(t.object->texture),
                {}};
    }
    [[gnu::always_inline]] Rgba nominalColor(const SetupTriangle& t, const double (&b)[3], int x,
                                             int y, const Needs& needs,
                                             TriangleColor& color) const {
        if (color.flat) return *color.flat;
        const Rgba c = color.fromVertices ? vertexColor(t, b) : [&] {
            const Neighbourhood n = neighbourhood(t, b, x, y, needs);
            return fragments_.nominal(*t.object, t.front, n.f, n.fx, n.fy);
        }();
        if (color.constant) color.flat = c;
        return c;
    }

    // The fragment's inputs at window barycentrics b, added into f (zero): perspective-correct,
    // weighted by 1/w (lecture section 9); texture coordinates screen-linear where the case asks
    // for the affine artefact. A flat triangle takes its provoking vertex's color as it is.
    void interpolate(const SetupTriangle& t, const double (&b)[3], const Needs& needs,
                     FragmentInputs& f) const {
        const auto& v = t.v;
        double w[3] = {b[0] * v[0].invW, b[1] * v[1].invW, b[2] * v[2].invW};
        const double scale = 1.0 / (w[0] + w[1] + w[2]);
        for (double& x : w) x *= scale;
        const double(&tw)[3] =
            c_.render.texcoordInterpolation == TexcoordInterpolation::affine ? b : w;
        const bool blend = needs.shade && !t.provoking;
        // The sums in locals, stored once: in f, each term would wait for the last one's store.
        Vec3d pEye = f.pEye, nEye = f.nEye;
        Vec2d texcoord = f.texcoord;
        for (int i = 0; i < 3; ++i) {
            const ClipVertex& a = *v[i].attributes;
            if (blend) {
                const Shade& s = t.front ? a.front : a.back;
                if (needs.shadeBands)
                    addWeighted(f.shade, s, w[i]);
                else
                    addWeightedValues(f.shade, s, w[i]);
            }
            if (needs.eye) {
                pEye += a.pEye * w[i];
                nEye += a.nEye * w[i];
            }
            if (needs.texcoord) {
                texcoord.x += tw[i] * a.texcoord.x;
                texcoord.y += tw[i] * a.texcoord.y;
            }
        }
        f.pEye = pEye;
        f.nEye = nEye;
        f.texcoord = texcoord;
        for (std::size_t i = 0; i < 3; ++i) f.weights[i] = w[i];
        if (needs.shade && t.provoking) f.shade = t.front ? t.provoking->front : t.provoking->back;
    }

    // The triangle's dp/du and dp/dv in eye space: p = p0 + T (u - u0) + B (v - v0) on
    // its plane. Zero where its texture coordinates are degenerate.
    static void tangentFrame(const std::array<WindowVertex, 3>& v, FragmentInputs& f) {
        const ClipVertex &a = *v[0].attributes, &b = *v[1].attributes, &c = *v[2].attributes;
        Vec3d e1 = b.pEye - a.pEye, e2 = c.pEye - a.pEye;
        double du1 = b.texcoord.x - a.texcoord.x, dv1 = b.texcoord.y - a.texcoord.y;
        double du2 = c.texcoord.x - a.texcoord.x, dv2 = c.texcoord.y - a.texcoord.y;
        double det = du1 * dv2 - du2 * dv1;
        if (det == 0.0 || !std::isfinite(det)) return;
        f.tangent = (e1 * dv2 - e2 * dv1) * (1.0 / det);
        f.bitangent = (e2 * du1 - e1 * du2) * (1.0 / det);
    }

    // The inputs at the pixel center and one pixel right and up, for the derivatives.
    struct Neighbourhood {
        FragmentInputs f, fx, fy;
    };
    Neighbourhood neighbourhood(const SetupTriangle& t, const double (&b)[3], int x, int y,
                                const Needs& needs) const {
        Neighbourhood n;
        interpolate(t, b, needs, n.f);
        if (needs.derivatives) {
            // Their values only; their color and eye space only for the band's slopes.
            Needs values = needs;
            values.shadeBands = false;
            values.shade = needs.shade && needs.shadeBands;
            values.eye = needs.eye && needs.shadeBands;
            auto at = [&](double px, double py, FragmentInputs& f) {
                const auto& v = t.v;
                const double e[3] = {edge(v[1], v[2], px, py), edge(v[2], v[0], px, py),
                                     edge(v[0], v[1], px, py)};
                double bb[3];
                barycentrics(t, e, bb);
                interpolate(t, bb, values, f);
            };
            at(x + 1.5, y + 0.5, n.fx);
            at(x + 0.5, y + 1.5, n.fy);
        }
        if (t.object->normalMap) tangentFrame(t.v, n.f);
        return n;
    }

    // How a pixel center relates to one triangle.
    struct Coverage {
        bool may = true;         // within the edge tolerance of the triangle
        bool ambiguous = false;  // ... but not by a clear margin from every edge
        bool surely = true;      // this triangle covers it, by a clear margin from every edge
        // This triangle or a neighbour across a shared edge it is near covers it: every edge
        // that is not shared is clear by a margin.
        bool pairSurely = true;
        bool byRule = true;  // the reference's own decision, with the tie rule
    };

  public:
    // The triangle's pixels in rows [rows.begin, rows.end): threads given disjoint rows
    // share the rasterizer. The nominal pass decides the nominal image and the nearest
    // fragment that surely covers each pixel; the band pass widens each pixel's band by
    // every fragment that may be the visible one.
    void rasterize(const SetupTriangle& t, Rows rows) {
        if (bands_ == Bands::off) return rasterizeNominal(t, rows);
        const auto& v = t.v;
        const Object& object = *t.object;
        const Needs needs = needsOf(object);
        // The tie rule takes only pixels near the vertices; the band's passes decide the rest
        // of the box by their tolerances.
        const PixelBox rule = centersNearVertices(t);
        const int y0 = std::max(t.y0, rows.begin);
        const int y1 = std::min(t.y1, rows.end - 1);
        // The edge tolerance as a value of each edge function: distance times length.
        std::array<double, 3> reach{};
        for (std::size_t k = 0; k < 3; ++k) reach[k] = edgeTolerance_ * t.edgeLength[k];
        // A flat triangle without a texture has one band, as it has one color: evaluated once.
        TriangleColor color = triangleColor(t);
        std::optional<FragmentBand> flatBand;
        const RowSpans spans(t, reach);
        for (int y = y0; y <= y1; ++y) {
            const Columns columns = spans.at(y);
            for (int x = columns.begin; x <= columns.end; ++x) {
                double px = x + 0.5, py = y + 0.5;  // the pixel center (GL 2.1 section 3.5.1)
                double e[3];
                Coverage cov;
                for (int k = 0; k < 3 && cov.may; ++k) {
                    const WindowVertex& a = v[kTriangleEdges[k].first];
                    const WindowVertex& b = v[kTriangleEdges[k].second];
                    e[k] = edge(a, b, px, py);
                    bool ruleInside = e[k] > 0.0 || (e[k] == 0.0 && ownsEdge(a, b));
                    const double r = reach[static_cast<std::size_t>(k)];
                    cov.may = e[k] >= -r;
                    cov.ambiguous = cov.ambiguous || e[k] < r;
                    cov.surely = cov.surely && e[k] >= r;
                    cov.pairSurely = cov.pairSurely && (t.shared[k] || e[k] >= r);
                    cov.byRule = cov.byRule && ruleInside;
                }
                if (!cov.may) continue;
                cov.byRule = cov.byRule && rule.contains(x, y);
                double b[3];
                barycentrics(t, e, b);
                // Window z from the plane through the three vertices (GL 2.1 section
                // 3.5.1), written from vertex 0, so that a constant z is exactly that
                // constant and two such triangles at one depth tie exactly.
                double depth = v[0].z + b[1] * (v[1].z - v[0].z) + b[2] * (v[2].z - v[0].z);
                if (c_.render.depthTest && !(depth >= 0.0 && depth <= 1.0)) continue;
                std::size_t p = band_.index(x, c_.height - 1 - y);
                auto inputs = [&] { return neighbourhood(t, b, x, y, needs); };
                const DepthKey k = depthKey(c_.render, depth, t.exactDepth, t.sequence);
                const bool traced = trace_ && x == tracedX_ && y == tracedY_;
                if (pass_ == Pass::nominal) {
                    const bool wrote = nominalFragment(p, t.object, depth, k, cov, [&] {
                        return nominalColor(t, b, x, y, needs, color);
                    });
                    if (traced) nominalWins_.push_back(wrote);
                } else {
                    std::optional<Neighbourhood> n;
                    auto bandOf = [&] {
                        if (flatBand) return *flatBand;
                        n = inputs();
                        const FragmentBand fb =
                            fragments_.band(object, t.front, n->f, n->fx, n->fy, positionError_);
                        if (color.constant) flatBand = fb;
                        return fb;
                    };
                    std::optional<FragmentBand> fb = bandFragment(p, depth, k, cov, bandOf);
                    if (traced) record(t, b, e, depth, cov, n ? *n : inputs(), fb);
                }
            }
        }
    }

  private:
    // The nominal image alone (no bands, no trace): the pixels the tie rule takes, which lie
    // near the vertices (centersNearVertices), the depth test and the color, as `rasterize`
    // decides them with bands.
    void rasterizeNominal(const SetupTriangle& t, Rows rows) {
        const auto& v = t.v;
        const Needs needs = needsOf(*t.object);
        const PixelBox rule = centersNearVertices(t);
        const int y0 = std::max(rule.y0, rows.begin);
        const int y1 = std::min(rule.y1, rows.end - 1);
        bool owns[3];
        for (int k = 0; k < 3; ++k)
            owns[k] = ownsEdge(v[kTriangleEdges[k].first], v[kTriangleEdges[k].second]);
        TriangleColor color = triangleColor(t);
        // A narrow box's rows are tested whole: its few pixels cost less than the row
        // bounds (three divisions a row).
        std::optional<RowSpans> spans;
        if (rule.x1 - rule.x0 >= kNarrowBox) spans.emplace(t, std::array<double, 3>{});
        for (int y = y0; y <= y1; ++y) {
            const Columns columns = spans ? spans->at(y) : Columns{rule.x0, rule.x1};
            const int x1 = std::min(columns.end, rule.x1);
            for (int x = std::max(columns.begin, rule.x0); x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                double e[3];
                bool byRule = true;
                for (int k = 0; k < 3 && byRule; ++k) {
                    e[k] = edge(v[kTriangleEdges[k].first], v[kTriangleEdges[k].second], px, py);
                    byRule = e[k] > 0.0 || (e[k] == 0.0 && owns[k]);
                }
                if (!byRule) continue;
                double b[3];
                barycentrics(t, e, b);
                const double depth = v[0].z + b[1] * (v[1].z - v[0].z) + b[2] * (v[2].z - v[0].z);
                if (c_.render.depthTest && !(depth >= 0.0 && depth <= 1.0)) continue;
                const std::size_t p = band_.index(x, c_.height - 1 - y);
                if (!replacesStoredDepth(p, depth)) continue;
                writeNominal(p, nominalColor(t, b, x, y, needs, color));
            }
        }
    }

    // The nominal color of a fragment whose vertex color and texture coordinates decide it
    // (TriangleColor::fromVertices): the interpolated or provoking vertex color, textured and
    // summed by the fragment stage. The same arithmetic as interpolate() in the same order,
    // without the inputs this fragment does not read: test_nominal_image holds it to the
    // fragment stage's value, which the trace evaluates from every input. Inlined: called,
    // the untextured torus of bench study b took 11% longer.
    [[gnu::always_inline]] Rgba vertexColor(const SetupTriangle& t, const double (&b)[3]) const {
        const auto& v = t.v;
        double w[3] = {b[0] * v[0].invW, b[1] * v[1].invW, b[2] * v[2].invW};
        const double scale = 1.0 / (w[0] + w[1] + w[2]);
        for (double& x : w) x *= scale;
        double sum[kShadeChannels] = {};
        if (t.provoking) {
            const Shade& s = t.front ? t.provoking->front : t.provoking->back;
            for (int k = 0; k < kShadeChannels; ++k) sum[k] = s[k].value;
        } else {
            for (int i = 0; i < 3; ++i) {
                const Shade& s = t.front ? v[i].attributes->front : v[i].attributes->back;
                for (int k = 0; k < kShadeChannels; ++k) sum[k] += w[i] * s[k].value;
            }
        }
        const Rgba primary{sum[0], sum[1], sum[2], sum[3]}, secondary{sum[4], sum[5], sum[6], 1.0};
        if (!t.object->texture) return colorSum(primary, secondary);
        const double(&tw)[3] =
            c_.render.texcoordInterpolation == TexcoordInterpolation::affine ? b : w;
        Vec2d texcoord{};
        for (int i = 0; i < 3; ++i) {
            texcoord.x += tw[i] * v[i].attributes->texcoord.x;
            texcoord.y += tw[i] * v[i].attributes->texcoord.y;
        }
        return fragments_.vertexColorNominal(*t.object, primary, secondary, texcoord);
    }

    // The traced pixel's fragment, as this pass saw it.
    void record(const SetupTriangle& tri, const double (&b)[3], const double (&e)[3], double depth,
                const Coverage& cov, const Neighbourhood& n,
                const std::optional<FragmentBand>& fb) {
        TracedFragment t;
        t.sequence = tri.sequence;
        t.objectIndex = static_cast<std::size_t>(tri.object - c_.objects.data());
        t.front = tri.front;
        for (std::size_t i = 0; i < 3; ++i) {
            t.window[i] = {tri.v[i].x, tri.v[i].y, tri.v[i].z, tri.v[i].invW};
            t.vertices[i] = *tri.v[i].attributes;
            if (tri.provoking) {
                t.vertices[i].front = tri.provoking->front;
                t.vertices[i].back = tri.provoking->back;
            }
            t.barycentric[i] = b[i];
            t.edgeDistance[i] = e[i] / tri.edgeLength[i];
        }
        t.depth = depth;
        t.ambiguous = cov.ambiguous;
        t.surelyCovers = cov.surely;
        t.coversByRule = cov.byRule;
        t.visible = fb.has_value();
        t.f = n.f;
        t.fx = n.fx;
        t.fy = n.fy;
        if (fb) t.band = *fb;
        trace_->fragments.push_back(std::move(t));
    }

    // The fragment passes the depth test against the cleared depth 1.0 (an ordering function
    // needs nothing more to be a candidate for the visible fragment).
    bool passesClear(double depth) const {
        return !c_.render.depthTest || depthPasses(c_.render.depthFunc, depth, 1.0);
    }

    // The nominal image follows GL in draw order: the depth test against the stored depth,
    // which a passing fragment replaces (4.1.6, the depth mask open). Whether this fragment
    // wrote the nominal value.
    template <class Color>
    bool nominalFragment(std::size_t p, const Object* object, double depth, const DepthKey& k,
                         const Coverage& cov, Color color) {
        if (ordered_) {
            if (cov.surely && passesClear(depth) && k < definiteKey_[p]) definiteKey_[p] = k;
            // Near a shared edge the neighbour may take the pixel instead: the pair's worse
            // key hides (beginPass), never this one's alone. One that fails the clear test
            // leaves the pixel uncovered where it takes it.
            if (!cov.surely && cov.pairSurely)
                pairAt(p).add(object, k, passesClear(depth), cov.byRule);
        }
        if (!cov.byRule || !replacesStoredDepth(p, depth)) return false;
        writeNominal(p, color());
        return true;
    }

    // The nominal depth test at pixel p (4.1.6, the depth mask open): whether the fragment
    // passes, and then its depth is the stored one.
    bool replacesStoredDepth(std::size_t p, double depth) {
        if (!c_.render.depthTest) return true;
        if (!depthPasses(c_.render.depthFunc, depth, storedDepth_[p])) return false;
        storedDepth_[p] = depth;
        return true;
    }

    void writeNominal(std::size_t p, const Rgba& c) {
        for (int ch = 0; ch < 4; ++ch) band_.nominal[p * 4 + ch] = static_cast<float>(c[ch]);
    }

    // Whether a fragment may be the visible one, given the fragment that surely covers the
    // pixel and wins among those (`definite`): its depth within the relative error of the
    // winner's, or on the winning side of it. Two exact depths that are equal tie exactly,
    // and the depth function decides the tie.
    bool mayBeVisible(double depth, const DepthKey& k, const DepthKey& definite) const {
        if (!ordered_) {
            // EQUAL passes only what equals the stored depth, which stays the cleared 1.0.
            return c_.render.depthFunc == DepthFunc::notequal ||
                   std::abs(depth - 1.0) <= depthTolerance_;
        }
        if (!passesClear(depth)) return false;
        if (definite.far()) return true;
        if (k.exact && definite.exact && k.order == definite.order) return !(definite < k);
        return k.order <= definite.order + depthTolerance_;
    }

    // The fragment's band (bandOf()) where it may be the visible one, else nothing.
    template <class BandOf>
    std::optional<FragmentBand> bandFragment(std::size_t p, double depth, const DepthKey& k,
                                             const Coverage& cov, BandOf bandOf) {
        // This fragment may be the visible one: it may cover the pixel and nothing that
        // surely covers it is nearer.
        if (!mayBeVisible(depth, k, definiteKey_[p])) return std::nullopt;
        const FragmentBand fb = bandOf();
        if (cov.ambiguous) band_.coverageAmbiguous[p] = 1;
        for (int ch = 0; ch < 4; ++ch) {
            float l = static_cast<float>(fb.lo[ch]), h = static_cast<float>(fb.hi[ch]);
            float& bl = band_.lo[p * 4 + ch];
            float& bh = band_.hi[p * 4 + ch];
            bl = anyFragment_[p] ? std::min(bl, l) : l;
            bh = anyFragment_[p] ? std::max(bh, h) : h;
        }
        anyFragment_[p] = 1;
        // What widened the band: coverage over depth over texture over color.
        bool depthTie = !cov.ambiguous && k != definiteKey_[p];
        Cause cause = cov.ambiguous         ? Cause::coverage
                      : depthTie            ? Cause::depth
                      : fb.textureAmbiguous ? Cause::texture
                                            : Cause::color;
        auto rank = [](Cause c) {
            return c == Cause::coverage  ? 4
                   : c == Cause::depth   ? 3
                   : c == Cause::texture ? 2
                   : c == Cause::color   ? 1
                                         : 0;
        };
        if (rank(cause) > rank(band_.widest[p])) band_.widest[p] = cause;
        return fb;
    }

    const Case& c_;
    FragmentStage fragments_;
    BandImage band_;
    std::vector<double> storedDepth_;    // the nominal image's depth buffer, cleared to 1
    std::vector<DepthKey> definiteKey_;  // the winning surely covering fragment's key
    // Near shared edges only: a pixel's SharedEdgeCover (depth_order.h) lives in its row's
    // list, which only the thread drawing that row's strip touches; pairAt_[p] is its place
    // there plus one, 0 for none. Most pixels have none: one for every pixel (64 bytes each,
    // constructed one by one) made a band at 1024 x 1024 take 261 ms instead of 99.
    struct PixelPair {
        std::size_t pixel;
        SharedEdgeCover cover;
    };
    SharedEdgeCover& pairAt(std::size_t p) {
        std::uint32_t& at = pairAt_[p];
        std::vector<PixelPair>& row = rowPairs_[p / static_cast<std::size_t>(band_.width)];
        if (at == 0) {
            row.push_back({p, {}});
            at = static_cast<std::uint32_t>(row.size());
        }
        return row[at - 1].cover;
    }
    std::vector<std::uint32_t> pairAt_;
    std::vector<std::vector<PixelPair>> rowPairs_;
    std::vector<std::uint8_t> anyFragment_;
    double positionError_ = 0.0;
    double edgeTolerance_ = 0.0;
    double depthTolerance_ = 0.0;
    bool ordered_ = true;
    Bands bands_;
    Pass pass_ = Pass::nominal;
    RasterTrace* trace_ = nullptr;  // traceAt: the one pixel's record
    int tracedX_ = -1, tracedY_ = -1;
    std::vector<bool> nominalWins_;  // per traced fragment, in draw order
};

}  // namespace

namespace {

// The nominal pass and, with bands, the band pass over every set-up triangle; with a trace,
// only the traced pixel's row.
BandImage drawPasses(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                     const PrecisionProfile& precision, RasterTrace* trace, Bands bands) {
    Rasterizer raster(c, stage, precision, bands);
    if (trace) raster.traceAt(trace, trace->x, trace->y);
    const TriangleSetup setup =
        setUpTriangles(c, geometry, stage, precision, raster.margin(), bands == Bands::on);
    const int height = setup.stripHeight;
    auto drawStrip = [&](std::size_t s, Rows rows, Pass pass) {
        if (pass == Pass::nominal) raster.clear(rows);
        for (const SetupTriangle* t : setup.strips[s]) raster.rasterize(*t, rows);
    };
    for (Pass pass : {Pass::nominal, Pass::band}) {
        if (pass == Pass::band && bands == Bands::off) break;
        raster.beginPass(pass);
        if (trace) {
            drawStrip(static_cast<std::size_t>(trace->y / height), {trace->y, trace->y + 1}, pass);
            continue;
        }
        // The strips go to the cores as each finishes its last: each strip's pixels are
        // written by one thread only.
        const std::size_t strips = setup.strips.size();
        forEachParallel(strips, workerCount(strips, 1), [&](std::size_t s) {
            const int begin = static_cast<int>(s) * height;
            drawStrip(s, {begin, std::min(begin + height, c.height)}, pass);
        });
    }
    return raster.finish();
}

}  // namespace

BandImage rasterize(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                    const PrecisionProfile& precision) {
    return drawPasses(c, geometry, stage, precision, nullptr, Bands::on);
}

Image rasterizeNominal(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                       const PrecisionProfile& precision) {
    return drawPasses(c, geometry, stage, precision, nullptr, Bands::off).nominalImage();
}

RasterTrace traceReferencePixel(const Case& c, const SceneGeometry& geometry,
                                const VertexStage& stage, const PrecisionProfile& precision, int x,
                                int y) {
    RasterTrace trace;
    trace.x = x;
    trace.y = y;
    if (x < 0 || y < 0 || x >= c.width || y >= c.height) return trace;
    drawPasses(c, geometry, stage, precision, &trace, Bands::on);
    return trace;
}

}  // namespace shadecheck
