#include "judge.h"

#include <algorithm>
#include <cmath>

namespace shadecheck {

Result<PixelJudgement> judge(const BandImage& band, const Image& driver, JudgeMode mode) {
    if (band.width != driver.width || band.height != driver.height)
        return Error{"the driver's image is " + std::to_string(driver.width) + "x" +
                     std::to_string(driver.height) + ", the reference's " +
                     std::to_string(band.width) + "x" + std::to_string(band.height)};
    // A NaN bound would judge nothing (every comparison with it is false): no verdict at all.
    if (std::optional<NonFiniteValue> bad = firstNonFinite(band)) return Error{describe(*bad)};
    PixelJudgement j;
    j.width = band.width;
    j.height = band.height;
    j.pixels = band.size();
    j.exact = true;  // until a pixel says otherwise
    j.errorLsb.assign(j.pixels, 0.f);
    j.excessLsb.assign(j.pixels, 0.f);
    j.cause.assign(j.pixels, Cause::none);

    double errorSum = 0.0;
    float worstExcess = -1.f;
    for (std::size_t p = 0; p < j.pixels; ++p) {
        float error = 0.f, excess = 0.f;
        bool rounded = true, inBand = true;
        for (int ch = 0; ch < 4; ++ch) {
            std::size_t i = p * 4 + ch;
            float d = driver.rgba[i];
            float nominal = 255.f * band.nominal[i];
            bool isRounded = d == toUnorm8(band.nominal[i]);
            error = std::max(error, std::abs(d - nominal));
            rounded = rounded && isRounded;
            if (mode == JudgeMode::band) {
                float beyond = lsbBeyondBand(driver.rgba[i], band.lo[i], band.hi[i]);
                excess = std::max(excess, beyond);
                inBand = inBand && withinBand(driver.rgba[i], band.lo[i], band.hi[i]);
            } else {
                // --strict: only the correctly rounded nominal value.
                excess = std::max(excess, isRounded ? 0.f : std::abs(d - nominal));
                inBand = inBand && isRounded;
            }
        }
        j.errorLsb[p] = error;
        j.excessLsb[p] = excess;
        errorSum += error;
        j.maxErrorLsb = std::max(j.maxErrorLsb, static_cast<double>(error));
        if (!band.coverageAmbiguous[p] && !rounded) j.exact = false;
        bool outside = !inBand;
        if (outside) {
            ++j.pixelsOutsideBand;
            j.cause[p] = band.widest[p] == Cause::none ? Cause::color : band.widest[p];
        }
        // The worst pixel: furthest outside the band, else the largest error.
        float rank = outside ? 1000.f + excess : error;
        if (rank > worstExcess) {
            worstExcess = rank;
            WorstPixel& w = j.worst;
            w.x = static_cast<int>(p % band.width);
            w.y = static_cast<int>(p / band.width);
            for (int ch = 0; ch < 4; ++ch) {
                w.nominal[ch] = band.nominal[p * 4 + ch];
                w.lo[ch] = band.lo[p * 4 + ch];
                w.hi[ch] = band.hi[p * 4 + ch];
                w.driver[ch] = driver.rgba[p * 4 + ch];
            }
            w.errorLsb = error;
            w.cause = j.cause[p];
        }
    }
    j.meanErrorLsb = j.pixels ? errorSum / static_cast<double>(j.pixels) : 0.0;
    return j;
}

}  // namespace shadecheck
