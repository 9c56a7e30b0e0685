// SPH smoothing kernels of Mueller et al. 2003 (the paper's section 3.1), support radius h.
// The coefficients are computed here (the core puts them in the model's uniforms); the kernels
// themselves are the model's (plugin/model/sph.glsl), which every backend and the kernel tests use.
#pragma once

#include <cmath>

#include "model/model.h"

namespace sw {

constexpr float kPi = 3.14159265358979323846f;

struct SphKernels {
    float h = 0, h2 = 0;
    float poly6Coef = 0;     // 315 / (64 pi h^9)
    float spikyGradCoef = 0; // -45 / (pi h^6)
    float viscLapCoef = 0;   // 45 / (pi h^6)

    explicit SphKernels(float supportRadius = 1.0f) {
        h = supportRadius;
        h2 = h * h;
        const double hd = h;
        poly6Coef = float(315.0 / (64.0 * 3.14159265358979323846 * std::pow(hd, 9)));
        spikyGradCoef = float(-45.0 / (3.14159265358979323846 * std::pow(hd, 6)));
        viscLapCoef = float(45.0 / (3.14159265358979323846 * std::pow(hd, 6)));
        u_.h = h;
        u_.h2 = h2;
        u_.poly6Coef = poly6Coef;
        u_.spikyGradCoef = spikyGradCoef;
        u_.viscLapCoef = viscLapCoef;
    }
    /// poly6 W(r) from r^2; zero outside the support.
    float poly6(float r2) const { return model::Physics{u_}.poly6(r2); }
    /// Scalar s such that grad W_spiky(x) = s * x, for |x| = r > 0; zero outside the support.
    float spikyGradScale(float r) const { return model::Physics{u_}.spikyGradScale(r); }
    /// Laplacian of the viscosity kernel at distance r.
    float viscLaplacian(float r) const { return model::Physics{u_}.viscLaplacian(r); }
    /// The share of the poly6 kernel's integral behind a wall at distance d (the fluid's walls).
    float wallKernelShare(float d) const { return model::Physics{u_}.wallKernelShare(d); }
    /// The size of the gradient of the spiky kernel's integral behind a wall at distance d, 1/m.
    float wallKernelGradient(float d) const { return model::Physics{u_}.wallKernelGradient(d); }
    /// The spiky kernel itself (for the normalisation test): 15 / (pi h^6) (h - r)^3.
    float spiky(float r) const {
        if (r >= h) return 0.0f;
        const float d = h - r;
        return float(15.0 / (3.14159265358979323846 * std::pow(double(h), 6))) * d * d * d;
    }
    /// The viscosity kernel itself: 15/(2 pi h^3) (-r^3/(2h^3) + r^2/h^2 + h/(2r) - 1).
    float viscosity(float r) const {
        if (r >= h || r <= 0.0f) return 0.0f;
        const double hd = h, rd = r;
        return float(15.0 / (2.0 * 3.14159265358979323846 * hd * hd * hd) *
                     (-rd * rd * rd / (2 * hd * hd * hd) + rd * rd / (hd * hd) + hd / (2 * rd) - 1.0));
    }

private:
    model::Uniforms u_{};  // the kernel's fields only, for evaluating the model's kernels on the host
};

}  // namespace sw
