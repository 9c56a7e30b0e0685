// White-box checks of the SPH kernels (plugin/core/sph_kernels.h) that every backend uses:
// each kernel integrates to 1 over its support, the spiky gradient is the derivative of the spiky
// kernel, and the viscosity Laplacian is the Laplacian of the viscosity kernel.
//
// The kernels compute in float, so every tolerance below is set from float rounding
// (epsilon 6e-8 relative) and the quadrature or finite-difference truncation error, estimated in
// the comment beside it; a wrong coefficient or exponent misses by orders of magnitude more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/sph_kernels.h"

namespace {

constexpr double kPiD = 3.14159265358979323846;
// The engine's scale: R = 0.01 m, h = 2R. Coefficients near 1/h^9 ~ 2e15 exercise float range.
constexpr double kH = 0.02;

// Composite Simpson rule for the radial integral of a radially symmetric 3D function:
// the integral of f over a ball of radius h is the integral of 4 pi r^2 f(r) dr over [0, h].
double radialIntegral(const std::function<double(double)>& f, double h, int intervals = 4000) {
    const double dr = h / intervals;
    double sum = 0.0;
    for (int i = 0; i <= intervals; ++i) {
        const double r = i * dr;
        const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += weight * 4.0 * kPiD * r * r * f(r);
    }
    return sum * dr / 3.0;
}

// Directions and radii (as fractions of h) at which derivatives are compared.
const double kDirections[][3] = {
    {1, 0, 0}, {0, -1, 0}, {0.48, -0.6, 0.64}, {-0.36, 0.48, -0.8}, {0.57735, 0.57735, 0.57735}};

class SphKernelsTest : public ::testing::TestWithParam<double> {};

// --- normalisation ----------------------------------------------------------------------------
// Simpson's truncation error for these integrands is below 1e-12 with 4000 intervals (the
// poly6 and spiky integrands are polynomials of degree 8 and 5; the viscosity one has a kink-free
// r term near 0); what remains is the kernels' float rounding, ~1e-7 relative. So 1e-5.

TEST_P(SphKernelsTest, Poly6IntegratesToOne) {
    const sw::SphKernels k{float(GetParam())};
    const double integral = radialIntegral([&](double r) { return double(k.poly6(float(r * r))); }, k.h);
    EXPECT_NEAR(integral, 1.0, 1e-5);
}

TEST_P(SphKernelsTest, SpikyIntegratesToOne) {
    const sw::SphKernels k{float(GetParam())};
    const double integral = radialIntegral([&](double r) { return double(k.spiky(float(r))); }, k.h);
    EXPECT_NEAR(integral, 1.0, 1e-5);
}

TEST_P(SphKernelsTest, ViscosityIntegratesToOne) {
    const sw::SphKernels k{float(GetParam())};
    // W ~ h/(2r) near 0, so 4 pi r^2 W ~ 2 pi c h r -> 0: the integrand is finite and Simpson applies.
    const double integral = radialIntegral([&](double r) { return double(k.viscosity(float(r))); }, k.h);
    EXPECT_NEAR(integral, 1.0, 1e-5);
}

// --- compact support ----------------------------------------------------------------------------

TEST_P(SphKernelsTest, KernelsVanishAtAndBeyondTheSupportRadius) {
    const sw::SphKernels k{float(GetParam())};
    const float h = k.h;
    for (float r : {h, 1.0001f * h, 2.0f * h}) {
        EXPECT_EQ(k.poly6(r * r), 0.0f) << "r = " << r;
        EXPECT_EQ(k.spiky(r), 0.0f) << "r = " << r;
        EXPECT_EQ(k.spikyGradScale(r), 0.0f) << "r = " << r;
        EXPECT_EQ(k.viscosity(r), 0.0f) << "r = " << r;
        EXPECT_EQ(k.viscLaplacian(r), 0.0f) << "r = " << r;
    }
    // Continuous at h: just inside, every kernel is tiny compared with its value at h/2.
    const float in = 0.999f * h;
    EXPECT_LT(k.poly6(in * in), 1e-6f * k.poly6(0.25f * h * h));
    EXPECT_LT(k.spiky(in), 1e-6f * k.spiky(0.5f * h));
    EXPECT_LT(k.viscosity(in), 1e-4f * k.viscosity(0.5f * h));  // W, W' and W'' vanish at h
    EXPECT_LT(k.viscLaplacian(in), 1e-2f * k.viscLaplacian(0.5f * h));  // ~ (h-r)
    // Positive inside.
    EXPECT_GT(k.poly6(in * in), 0.0f);
    EXPECT_GT(k.spiky(in), 0.0f);
    EXPECT_GT(k.viscLaplacian(in), 0.0f);
}

// --- spiky gradient vs finite differences -------------------------------------------------------
// Central differences with step d = 0.003 h. Truncation: d^2/6 * W''' relative to W', which is at
// most d^2 / (3 (h - r)^2) = 1.2e-4 at r = 0.95 h (and ~d^2/r^2 = 9e-4 at r = 0.1 h from the
// curvature of |x|); rounding: eps * W / d relative to W', ~ 6e-8 * (h - r) / (3 d) < 2e-5.
// Errors are measured against the largest gradient magnitude 45 / (pi h^4) (at r -> 0), tolerance
// 1e-3; a gradient of the wrong sign or power of (h - r) is off by O(1).

TEST_P(SphKernelsTest, SpikyGradientMatchesFiniteDifferences) {
    const sw::SphKernels k{float(GetParam())};
    const double h = k.h;
    const double d = 0.003 * h;
    const double scale = 45.0 / (kPiD * std::pow(h, 4));
    auto W = [&](const double* p) {
        return double(k.spiky(float(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]))));
    };
    double worst = 0.0;
    for (const auto& dir : kDirections) {
        const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        for (double q = 0.1; q < 0.96; q += 0.05) {
            const double r = q * h;
            const double x[3] = {r * dir[0] / len, r * dir[1] / len, r * dir[2] / len};
            // The scale returned is for the float length; use that same length.
            const float rf = float(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
            const double s = k.spikyGradScale(rf);
            double err2 = 0.0;
            for (int a = 0; a < 3; ++a) {
                double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
                xp[a] += d;
                xm[a] -= d;
                const double fd = (W(xp) - W(xm)) / (2.0 * d);
                const double analytic = s * x[a];
                err2 += (fd - analytic) * (fd - analytic);
            }
            const double err = std::sqrt(err2) / scale;
            worst = std::max(worst, err);
            EXPECT_LT(err, 1e-3) << "r/h = " << q << " dir = (" << dir[0] << ", " << dir[1] << ", " << dir[2] << ")";
        }
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
    // W falls with r, so its gradient points towards the centre: s < 0.
    EXPECT_LT(k.spikyGradScale(float(0.5 * h)), 0.0f);
}

// --- viscosity Laplacian vs finite differences ---------------------------------------------------
// The Laplacian is summed over three axes from the fourth-order five-point second difference
// (-f(2d) + 16 f(d) - 30 f(0) + 16 f(-d) - f(-2d)) / (12 d^2), step d = 0.02 h. Truncation is
// d^4 f^(6) / 90; the h/(2r) term dominates it, ~ (d/r)^4 * 8 relative, 1.3e-5 at r = 0.3 h.
// Rounding: 64 eps W / (12 d^2) relative to lap W ~ 6 c (h - r) / h^3, below 3e-4 for r >= 0.3 h.
// (Below 0.3 h the 1/r singularity needs smaller steps than float allows, so it is not sampled.)
// Tolerance 2e-3 relative to the local Laplacian; the values measured by the reference run of
// this test were below 5e-4.

TEST_P(SphKernelsTest, ViscosityLaplacianMatchesFiniteDifferences) {
    const sw::SphKernels k{float(GetParam())};
    const double h = k.h;
    const double d = 0.02 * h;
    auto W = [&](const double* p) {
        return double(k.viscosity(float(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]))));
    };
    double worst = 0.0;
    for (const auto& dir : kDirections) {
        const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        for (double q = 0.3; q < 0.951; q += 0.05) {
            const double r = q * h;
            const double x[3] = {r * dir[0] / len, r * dir[1] / len, r * dir[2] / len};
            double lap = 0.0;
            for (int a = 0; a < 3; ++a) {
                auto f = [&](double offset) {
                    double p[3] = {x[0], x[1], x[2]};
                    p[a] += offset;
                    return W(p);
                };
                lap += (-f(2 * d) + 16 * f(d) - 30 * f(0) + 16 * f(-d) - f(-2 * d)) / (12 * d * d);
            }
            const double analytic = k.viscLaplacian(float(r));
            const double err = std::fabs(lap - analytic) / analytic;
            worst = std::max(worst, err);
            EXPECT_LT(err, 2e-3) << "r/h = " << q << " fd = " << lap << " analytic = " << analytic;
        }
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
}

// The Laplacian of the viscosity kernel is 45 / (pi h^6) (h - r): check the closed form too, since
// the finite differences above are blind to r < 0.3 h.
TEST_P(SphKernelsTest, ViscosityLaplacianClosedForm) {
    const sw::SphKernels k{float(GetParam())};
    const double h = k.h;
    for (double q = 0.0; q < 1.0; q += 0.05) {
        const double expected = 45.0 / (kPiD * std::pow(h, 6)) * (h - q * h);
        EXPECT_NEAR(k.viscLaplacian(float(q * h)) / expected, 1.0, 1e-5) << "r/h = " << q;
    }
}

// h = 0.02 m is the engine's default scale, where a wrong power of h (h^5 for h^6) is off by 50x;
// h = 1 checks the numerical constants with every power of h equal to 1.
// --- the fluid's walls ------------------------------------------------------------------------
// A wall at distance d stands for fluid filling the half-space behind it (sph.glsl). Its kernel
// share is the integral of poly6 over that half-space, and its gradient the derivative of the spiky
// kernel's half-space integral, which is minus the spiky kernel's integral over the disc where the
// wall's plane cuts the support. Both are checked against quadrature of the kernels themselves:
// slices z in [d, h], each a disc integral 2 pi int W(sqrt(z^2 + s^2)) s ds. Simpson with 400 x 400
// intervals on these polynomial-in-s integrands is good to ~1e-9; the closed forms compute in float
// (~1e-6 relative). A wrong coefficient, a missing factor 2 pi or a slip in the antiderivative
// misses by far more than 1e-4.

double discIntegral(const std::function<double(double)>& W, double z, double h, int intervals = 400) {
    const double a = std::sqrt(std::max(0.0, h * h - z * z));
    if (a == 0.0) return 0.0;
    const double ds = a / intervals;
    double sum = 0.0;
    for (int i = 0; i <= intervals; ++i) {
        const double s = i * ds;
        const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += weight * 2.0 * kPiD * s * W(std::sqrt(z * z + s * s));
    }
    return sum * ds / 3.0;
}

TEST_P(SphKernelsTest, WallKernelShareIsThePoly6IntegralBehindTheWall) {
    const sw::SphKernels k{float(GetParam())};
    auto W = [&](double r) { return double(k.poly6(float(r * r))); };
    for (double frac : {0.0, 0.1, 0.25, 0.5, 0.75, 0.95}) {
        const double d = frac * k.h;
        const int slices = 400;
        const double dz = (k.h - d) / slices;
        double share = 0.0;
        for (int i = 0; i <= slices; ++i) {
            const double weight = (i == 0 || i == slices) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            share += weight * discIntegral(W, d + i * dz, k.h);
        }
        share *= dz / 3.0;
        EXPECT_NEAR(k.wallKernelShare(float(d)), share, 1e-4) << "d = " << frac << " h";
    }
    EXPECT_NEAR(k.wallKernelShare(0.0f), 0.5f, 1e-6) << "half the kernel lies behind a wall through the centre";
    EXPECT_EQ(k.wallKernelShare(k.h), 0.0f);
    EXPECT_EQ(k.wallKernelShare(2.0f * k.h), 0.0f);
}

TEST_P(SphKernelsTest, WallKernelGradientIsTheSpikyIntegralOverTheWallsPlane) {
    const sw::SphKernels k{float(GetParam())};
    auto W = [&](double r) { return double(k.spiky(float(r))); };
    for (double frac : {0.0, 0.1, 0.25, 0.5, 0.75, 0.95}) {
        const double d = frac * k.h;
        const double expected = discIntegral(W, d, k.h);
        // relative to the largest value, 1.5 / h at d = 0
        EXPECT_NEAR(k.wallKernelGradient(float(d)) * k.h, expected * k.h, 1e-4) << "d = " << frac << " h";
    }
    EXPECT_NEAR(k.wallKernelGradient(0.0f) * k.h, 1.5f, 1e-5);
    EXPECT_EQ(k.wallKernelGradient(k.h), 0.0f);
}

// The wall's density is scaled so that a fluid particle on the rest lattice (spacing R = h/2), in
// its first layer R/2 from a wall, has the density of one in the bulk: the kernel sum over the
// lattice sites the wall stands for (the layers at R/2, 3R/2, ... behind it) over the half-space
// integral at R/2. Recomputed here from the kernel; a constant off by 1e-4 fails.
TEST_P(SphKernelsTest, WallLatticeShareIsTheGhostLatticeOverTheHalfSpace) {
    const sw::SphKernels k{float(GetParam())};
    const double R = 0.5 * k.h;
    double ghost = 0.0;
    for (int layer = 0; layer < 3; ++layer)
        for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j) {
                const double z = (layer + 1) * R, x = i * R, y = j * R;  // from the particle, R/2 off the wall
                ghost += double(k.poly6(float(x * x + y * y + z * z)));
            }
    ghost *= R * R * R;  // times the volume each site stands for: a kernel share
    EXPECT_NEAR(SW_WALL_LATTICE_SHARE, ghost / double(k.wallKernelShare(float(0.5 * R))), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(SupportRadius, SphKernelsTest, ::testing::Values(0.02, 1.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                             return info.param == 1.0 ? std::string("h_1") : std::string("h_0_02");
                         });

}  // namespace
