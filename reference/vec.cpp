#include "vec.h"

namespace shadecheck {

Mat4 normalMatrix(const Mat4& m) {
    // Inverse transpose of the upper-left 3x3 by cofactors: (M^-1)^T = cof(M) / det(M).
    auto a = [&](int r, int c) { return m.at(r, c); };
    Mat4 cof = Mat4::identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof.at(r, c) = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
        }
    double det = a(0, 0) * cof.at(0, 0) + a(0, 1) * cof.at(0, 1) + a(0, 2) * cof.at(0, 2);
    double inv = det != 0.0 ? 1.0 / det : 0.0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) cof.at(r, c) *= inv;
    return cof;
}

}  // namespace shadecheck
