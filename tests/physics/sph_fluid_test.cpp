// SPH water through the C API, in both models: a hydrostatic tank comes to rest at the density
// profile that the equation of state predicts, and a free blob of water keeps its total momentum.
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/sph_kernels.h"
#include "physics_util.h"

namespace {

using namespace swtest;

// SPH density of every fluid particle from positions, exactly as SPEC 2 defines it: poly6 over the
// fluid neighbours within h (the particle itself included), each of mass rho0 R^3. The API gives no
// density buffer, so the test recomputes it from the mapped positions.
std::vector<double> fluidDensities(const std::vector<Particle>& fluid, float h, double mass) {
    const sw::SphKernels kernels(h);
    std::vector<double> rho(fluid.size(), 0.0);
    for (size_t i = 0; i < fluid.size(); ++i) {
        double sum = 0.0;
        for (size_t j = 0; j < fluid.size(); ++j) {
            const float dx = fluid[i].x[0] - fluid[j].x[0];
            const float dy = fluid[i].x[1] - fluid[j].x[1];
            const float dz = fluid[i].x[2] - fluid[j].x[2];
            sum += kernels.poly6(dx * dx + dy * dy + dz * dz);
        }
        rho[i] = mass * sum;
    }
    return rho;
}

// ---------------------------------------------------------------------------------------------
// Hydrostatic tank.
//
// Derivation of the expected profile. Each fluid particle of mass m feels (SPEC 2, eq. 2 as a force)
//     F_i = -sum_j m^2 P_ij gradW_ij + m g,
// with P_ij = p_i / rho_i^2 + p_j / rho_j^2 in the static model (the default; Monaghan 1992) and
// P_ij = (p_i + p_j) / (2 rho_i rho_j) in the paper's (Mueller et al. 2003).
// In the continuum, sum_j (m/rho_j) f_j gradW_ij -> grad f and sum_j (m/rho_j) gradW_ij -> 0, so
// - the static model's pressure term is -(m/rho) grad p, and at rest dp/dy = -rho g: with
//   p = k (rho - rho0), d rho / d depth = rho g / k ~ rho0 g / k and at the floor
//   (rho - rho0) / rho0 ~ g H / k (H: depth of water);
// - the paper's is -(m/rho) (1/2) grad p: the arithmetic mean (p_i + p_j)/2 halves the pressure
//   gradient (sum_j ... p_i gradW_ij vanishes in the interior, only p_j's half remains), so
//   d rho / d depth = 2 rho0 g / k, twice a continuum fluid's, and the floor excess is 2 g H / k.
// (A quick check on a cubic lattice at spacing R gives sum_j (m_j/rho_j)(p_i+p_j)/2 gradW = 0.47
//  grad p for a linear p: half, times the lattice's gradient consistency 0.947.)
//
// Tolerance. The particles' discrete gradient consistency G = sum_j V_j (y_j - y_i) d_y W_ij on the
// settled tank is about 0.92, not 1, which raises the slope by up to 1/G ~ 1.09; the settled density
// is ~1.5% above rho0. A reference implementation of the paper's equations (O(N^2), this tank,
// walls that project fluid out and remove the velocity into them, time-averaged like this test)
// measured slope / (rho0 g / k) = 2.07 - 2.14 and floor excess / (2 g H / k) = 1.045 - 1.073 over
// k = 100 - 200, mu = 1 - 10, with and without tension. So each is asserted within 12% of the
// continuum value: the 9% of G plus 3% for the remaining motion. The static model's water, at the
// default viscosity, still moves at 0.02-0.03 m/s at 2-3 s (the box's slowest sloshing mode decays
// over seconds at 0.5 Pa s, as it should), and its profile is steeper than 1/G predicts: measured
// 1.13-1.22 x rho0 g / k on both backends. Its pressure term has a part p_i sum_j (m/rho_j^2) gradW
// that vanishes only for an even arrangement, and the settled pressure carries the lattice's ~1%
// excess, about ten times the hydrostatic difference across h, so the arrangement's small unevenness
// weighs in. So its slope is held to 0.9-1.35 x rho0 g / k (the paper's form gives 2) and its
// floor excess within 15%. An engine with the other model's
// pressure term gives half or twice the slope; a wrong pressure law, kernel gradient or missing
// viscosity (no settling) fails too.
//
// The static model runs at the default parameters: the tank must come to rest by itself (RMS speed
// under 0.03 m/s over the third second) with its volume's depth (twice the particles' mean
// height) within 3% of the depth it was laid out at. The paper's model
// raises mu to 3 Pa s: its pressure term does work that no energy accounts for where densities
// differ, and at the default 0.5 Pa s the water keeps moving at about 0.2 m/s (the static model's
// test is this one's default-settings twin). Its walls only project the water out (no wall density,
// sph.glsl), so its tank sinks by about a tenth (H = 0.142 m): only the static model's depth is held.
//
// The default stiffness is used, so the SPEC's "density error under about 1-3% with the default
// stiffness" is checked on this tank as well: with k = 200 m^2/s^2 and H = 0.16 m, 2 g H / k = 1.6%.
class SphFluid : public BackendTest<BackendModel> {
protected:
    swModel model() const { return std::get<1>(GetParam()); }
    swWorldDef def() const {
        swWorldDef d = worldDef(backend());
        d.model = model();
        return d;
    }
};

TEST_P(SphFluid, HydrostaticTankSettlesToTheDensityProfileTheStiffnessPredicts) {
    constexpr int kNx = 12, kNy = 16, kNz = 12;  // fluid particles at spacing R
    const float L = kNx * kR;
    const bool paper = model() == SW_MODEL_PAPER;
    swWorldDef def = this->def();
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = vec3(L, 0.3f, L);  // walls touch the tank's sides; headroom above
    def.gravity = vec3(0, -9.81f, 0);
    if (paper) def.params.mu = 3.0f;  // see above: the paper's pressure term does not settle at 0.5
    World world(def);
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const swWorldInfo wi = info(world.id());
    swModelParams params{};
    SW_ASSERT_OK(swWorld_GetParams(world.id(), &params));
    const double rho0 = params.rho0, k = params.k, g = 9.81;

    uint32_t added = 0;
    const swBoxDef box = boxDef(vec3(0, 0, 0), vec3(L, kNy * kR, L));
    SW_ASSERT_OK(swWorld_AddWaterBox(world.id(), &box, &added));
    ASSERT_EQ(added, uint32_t(kNx * kNy * kNz));

    // 3 s of settling, automatic substeps; densities averaged over the last 0.6 s (30 samples).
    const float frame = 0.02f;
    const int frames = 150, firstSample = 120;
    double slopeSum = 0, floorExcessSum = 0, heightSum = 0, depthSum = 0, speedRms = 0;
    int samples = 0;
    for (int f = 0; f < frames; ++f) {
        SW_ASSERT_OK(swWorld_Step(world.id(), frame, 0));
        if (f < firstSample) continue;
        const std::vector<Particle> ps = readParticles(world.id());
        ASSERT_EQ(ps.size(), size_t(added)) << "fluid particles were lost";
        const std::vector<double> rho = fluidDensities(ps, wi.h, wi.fluidMass);
        float top = 0;
        double v2 = 0, meanY = 0;
        for (const Particle& p : ps) {
            top = std::max(top, p.x[1]);
            meanY += p.x[1];
            v2 += p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2];
        }
        speedRms = std::sqrt(v2 / ps.size());
        // Interior: at least h from the side walls, the floor and the top particle, where each
        // particle has its full neighbourhood.
        double n = 0, sy = 0, sr = 0, syy = 0, syr = 0;
        for (size_t i = 0; i < ps.size(); ++i) {
            const float* x = ps[i].x;
            if (x[0] < wi.h || x[0] > L - wi.h || x[2] < wi.h || x[2] > L - wi.h) continue;
            if (x[1] < wi.h || x[1] > top - wi.h) continue;
            n += 1;
            sy += x[1];
            sr += rho[i];
            syy += double(x[1]) * x[1];
            syr += x[1] * rho[i];
        }
        ASSERT_GT(n, 300) << "too few interior particles";
        const double slope = (n * syr - sy * sr) / (n * syy - sy * sy);  // d rho / d y
        const double intercept = (sr - slope * sy) / n;                  // rho at the floor, y = 0
        slopeSum += slope;
        floorExcessSum += intercept / rho0 - 1.0;
        heightSum += top + 0.5 * kR;  // the water surface lies half a spacing above the top particle
        depthSum += 2.0 * meanY / ps.size();  // the depth the water's volume fills: twice its mean height
        ++samples;
    }
    const double slope = slopeSum / samples, floorExcess = floorExcessSum / samples, H = heightSum / samples;
    const double depth = depthSum / samples;
    const double gradientShare = paper ? 2.0 : 1.0;  // the slope in units of rho0 g / k, derived above
    const double slopeRatio = -slope / (rho0 * g / k);
    const double floorRatio = floorExcess / (gradientShare * g * H / k);
    const double laidDepth = kNy * kR;
    const swStats st = stats(world.id());
    std::printf("hydrostatic tank (%s, %s): k = %g, mu = %g, %llu substeps of %.3g s, depth H = %.4f m (top), %.4f m "
                "(2 x mean height; laid out %.3f), rms speed %.4f m/s\n"
                "  d rho/d depth = %.2f kg/m^4 = %.3f x rho0 g / k (expected %g%s)\n"
                "  floor density excess %.4f = %.3f x %g g H / k (expected 1, +-%d%%)\n",
                backendName(backend()), modelName(model()), k, double(params.mu), (unsigned long long)st.substepsTotal,
                double(st.substepDt), H, depth, laidDepth, speedRms, -slope, slopeRatio, gradientShare, paper ? ", +-12%" : "; held to 0.9-1.35", floorExcess,
                floorRatio, gradientShare, paper ? 12 : 15);
    RecordProperty("slope_over_rho0_g_over_k", std::to_string(slopeRatio));
    RecordProperty("floor_excess", std::to_string(floorExcess));

    // Settled: a tank still sloshing at 2 s would make the profile meaningless. The reference run
    // settles to ~0.005 m/s rms; gravity waves of the initial adjustment start at ~0.3 m/s.
    EXPECT_LT(speedRms, 0.03) << "the tank has not settled";
    const double tolerance = paper ? 0.12 : 0.15;
    if (paper) {
        EXPECT_NEAR(slopeRatio, gradientShare, gradientShare * tolerance);
    } else {
        EXPECT_NEAR(depth, laidDepth, 0.03 * laidDepth) << "the water did not keep its depth";
        EXPECT_GT(slopeRatio, 0.9);
        EXPECT_LT(slopeRatio, 1.35);
    }
    EXPECT_NEAR(floorRatio, 1.0, tolerance);
    // SPEC 6: with the default stiffness the density error stays under a few percent.
    EXPECT_GT(floorExcess, 0.0);
    EXPECT_LT(floorExcess, 0.03);
}

// ---------------------------------------------------------------------------------------------
// Free water keeps its total momentum.
//
// Without gravity and away from walls only pair forces act: the pressure force P_ij gradW_ij
// and the viscosity force (v_j - v_i) lapW_ij are antisymmetric in i, j, so sum m v is constant
// exactly in real arithmetic. What remains is float rounding: each substep rounds every velocity
// to ~6e-8 relative (random sign), so after n substeps the total's relative drift is of order
// 6e-8 * sqrt(n / N), ~1e-7 here. The bound 1e-5 is loose against rounding and tight against any
// force that is not antisymmetric.
//
// The scene must not be mirror-symmetric: in a cube, an error of the form f(p_i, p_j) gradW_ij that
// is symmetric in i, j sums to zero by the cube's symmetry and goes unseen. So two blocks of
// different sizes, offset from each other, collide: an 8 x 8 x 8 block moving at (0.3, 0.1, -0.2)
// and a 4 x 4 x 4 block against its +x face, off-centre in y and z, moving at (-0.2, 0, 0.1) m/s.
// (With the mean pressure replaced by 0.55 p_i + 0.45 p_j the drift is 1.4e-3; in a lone cube 2e-7.)
TEST_P(SphFluid, FreeWaterKeepsItsMomentum) {
    swWorldDef def = this->def();
    def.gravity = vec3(0, 0, 0);
    World world(def);
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const swWorldInfo wi = info(world.id());

    const float c = 0.5f, a = 4 * kR;  // the big block spans c +- a on every axis
    const swBoxDef big = boxDef(vec3(c - a, c - a, c - a), vec3(c + a, c + a, c + a), 0.0f, vec3(0.3f, 0.1f, -0.2f));
    const swBoxDef small = boxDef(vec3(c + a, c, c - 3 * kR), vec3(c + a + 4 * kR, c + 4 * kR, c + kR), 0.0f,
                                  vec3(-0.2f, 0.0f, 0.1f));
    uint32_t nBig = 0, nSmall = 0;
    SW_ASSERT_OK(swWorld_AddWaterBox(world.id(), &big, &nBig));
    SW_ASSERT_OK(swWorld_AddWaterBox(world.id(), &small, &nSmall));
    ASSERT_EQ(nBig, 512u);
    ASSERT_EQ(nSmall, 64u);
    const uint32_t count = nBig + nSmall;

    const std::vector<Particle> first = readParticles(world.id());
    ASSERT_EQ(first.size(), size_t(count));
    double px = 0.0, scale = 0.0;
    for (const Particle& p : first) {
        px += double(wi.fluidMass) * p.v[0];
        scale += double(wi.fluidMass) * std::sqrt(double(p.v[0]) * p.v[0] + double(p.v[1]) * p.v[1] + double(p.v[2]) * p.v[2]);
    }
    ASSERT_NEAR(px, wi.fluidMass * (512 * 0.3 - 64 * 0.2), 1e-6 * scale) << "box velocities not applied";

    // 0.2 s: the blocks travel < 0.07 m, staying > 0.3 m from every wall. The drift is measured
    // against sum m|v|, each block counted in its own direction (so a small total does not inflate it).
    const MomentumRecord run = recordMomentum(world.id(), first, wi.fluidMass, 10, 0.02f);
    const swStats st = stats(world.id());
    EXPECT_EQ(st.flags & SW_FLAG_SPEED_CLAMPED, 0u) << "the speed cap would break momentum conservation";
    std::printf("free water (%s): %llu substeps, worst momentum drift %.3g of sum m|v|, mean velocity change %.4f m/s\n",
                backendName(backend()), (unsigned long long)st.substepsTotal, run.worstDrift, run.meanVelocityChange);
    RecordProperty("momentum_drift", std::to_string(run.worstDrift));
    // The blocks collided: the test exercised real pair forces.
    EXPECT_GT(run.meanVelocityChange, 0.05) << "the blocks hardly interacted; the test would prove little";
    EXPECT_LT(run.worstDrift, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Backends, SphFluid, testBackendsAndModels(), ParamName());

}  // namespace
