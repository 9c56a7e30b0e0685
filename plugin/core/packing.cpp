#include "core/packing.h"

#include <algorithm>
#include <cmath>

namespace sw {

namespace {

// One try: the sites moved by up to `amplitude` on each axis, then relaxed. True if no two grains
// overlap by more than the tolerance at the end (x holds the result either way).
bool relaxedPacking(const float lo[3], const uint32_t dims[3], float R, float amplitude, int rounds, Pcg32 rng,
                    std::vector<float>& x) {
    const size_t n = size_t(dims[0]) * dims[1] * dims[2];
    const float d = 2.0f * R;  // contact distance
    float minC[3], maxC[3];
    for (int a = 0; a < 3; ++a) {
        minC[a] = lo[a] + R;
        maxC[a] = lo[a] + float(dims[a]) * d - R;
    }
    x.assign(3 * n, 0.0f);
    size_t k = 0;
    for (uint32_t j = 0; j < dims[1]; ++j)
        for (uint32_t kz = 0; kz < dims[2]; ++kz)
            for (uint32_t i = 0; i < dims[0]; ++i, ++k) {
                const uint32_t idx[3] = {i, j, kz};
                for (int a = 0; a < 3; ++a) {
                    const float site = lo[a] + (float(idx[a]) + 0.5f) * d;
                    // Reflected back inside at the box's faces (not clamped, which would stand the
                    // grains of an edge in exact columns).
                    float v = site + (2.0f * rng.uniform() - 1.0f) * amplitude;
                    if (v < minC[a]) v = 2.0f * minC[a] - v;
                    if (v > maxC[a]) v = 2.0f * maxC[a] - v;
                    x[3 * k + a] = std::clamp(v, minC[a], maxC[a]);
                }
            }
    // A grid of cell d over the box: each pair closer than d is in the same or a neighbouring cell.
    uint32_t g[3];
    for (int a = 0; a < 3; ++a) g[a] = std::max(1u, dims[a]);
    auto cellOf = [&](size_t p, int a) {
        const int c = int(std::floor((x[3 * p + a] - lo[a]) / d));
        return uint32_t(std::clamp(c, 0, int(g[a]) - 1));
    };
    std::vector<uint32_t> start(size_t(g[0]) * g[1] * g[2] + 1), cursor(start.size() - 1), order(n), cell(n);
    std::vector<float> push(3 * n);
    // Each grain of an overlapping pair moves by 0.9 of the overlap: a lone pair overshoots to 0.8
    // of it the other way and settles, and a packed box settles in far fewer rounds than at 0.5
    // (25k grains: 115 rounds to 1e-3 R, against 420 at 0.55; at 1.2 it diverges).
    constexpr float kPush = 0.9f;
    const float tolerance = 1e-3f * R;
    for (int iter = 0; iter < rounds; ++iter) {
        std::fill(start.begin(), start.end(), 0u);
        for (size_t p = 0; p < n; ++p) {
            cell[p] = cellOf(p, 0) + g[0] * (cellOf(p, 1) + g[1] * cellOf(p, 2));
            ++start[cell[p] + 1];
        }
        for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
        std::copy(start.begin(), start.end() - 1, cursor.begin());
        for (size_t p = 0; p < n; ++p) order[cursor[cell[p]]++] = uint32_t(p);
        std::fill(push.begin(), push.end(), 0.0f);
        float worst = 0.0f;
        for (size_t p = 0; p < n; ++p) {
            const int cx = int(cell[p] % g[0]), cy = int((cell[p] / g[0]) % g[1]), cz = int(cell[p] / (g[0] * g[1]));
            for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, int(g[2]) - 1); ++z)
                for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, int(g[1]) - 1); ++y)
                    for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, int(g[0]) - 1); ++xx) {
                        const uint32_t c = uint32_t(xx) + g[0] * (uint32_t(y) + g[1] * uint32_t(z));
                        for (uint32_t s = start[c]; s < start[c + 1]; ++s) {
                            const uint32_t q = order[s];
                            if (q == p) continue;
                            float dv[3], r2 = 0.0f;
                            for (int a = 0; a < 3; ++a) {
                                dv[a] = x[3 * p + a] - x[3 * q + a];
                                r2 += dv[a] * dv[a];
                            }
                            if (r2 >= d * d) continue;
                            const float r = std::sqrt(r2);
                            const float overlap = d - r;
                            worst = std::max(worst, overlap);
                            // Along the centres' line; two grains at one point part along x.
                            const float scale = r > 1e-6f * R ? kPush * overlap / r : 0.0f;
                            if (r > 1e-6f * R) {
                                for (int a = 0; a < 3; ++a) push[3 * p + a] += scale * dv[a];
                            } else {
                                push[3 * p] += (p < q ? -kPush : kPush) * overlap;
                            }
                        }
                    }
        }
        if (worst <= tolerance) return true;
        for (size_t p = 0; p < n; ++p)
            for (int a = 0; a < 3; ++a)
                x[3 * p + a] = std::clamp(x[3 * p + a] + push[3 * p + a], minC[a], maxC[a]);
    }
    return false;
}

}  // namespace

void randomPacking(const float lo[3], const uint32_t dims[3], float R, Pcg32& rng, std::vector<float>& out) {
    if (size_t(dims[0]) * dims[1] * dims[2] == 0) return;
    // A box a few grains across leaves no room for a disordered packing at the lattice's count (a
    // 3 x 3 x 3 box has none): if the relaxation does not settle, try again with half the
    // displacement, down to the lattice itself (amplitude 0), which never overlaps. Boxes six or
    // more grains across settle at the full R (0.02-0.04 s per thousand grains, 0.8 s for 25k).
    std::vector<float> x;
    float amplitude = R;
    for (int attempt = 0; attempt < 5; ++attempt, amplitude *= 0.5f)
        if (relaxedPacking(lo, dims, R, amplitude, attempt == 0 ? 1000 : 300, rng, x)) break;
    if (amplitude < R * 0.0625f * 0.99f) relaxedPacking(lo, dims, R, 0.0f, 1, rng, x);  // the lattice
    rng.next();  // the caller's stream moves on
    out.insert(out.end(), x.begin(), x.end());
}

}  // namespace sw
