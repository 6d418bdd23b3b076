#include "band.h"

namespace shadecheck {

const char* causeName(Cause c) {
    switch (c) {
        case Cause::none:
            return "none";
        case Cause::color:
            return "color";
        case Cause::coverage:
            return "coverage";
        case Cause::depth:
            return "depth";
        case Cause::texture:
            return "texture";
    }
    return "none";
}

Image BandImage::nominalImage() const {
    Image image(width, height);
    for (std::size_t i = 0; i < nominal.size(); ++i) image.rgba[i] = toUnorm8(nominal[i]);
    return image;
}

}  // namespace shadecheck
