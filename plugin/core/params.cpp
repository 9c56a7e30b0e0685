#include "core/params.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace sw {
namespace {

#define SW_PARAM(field, unit, desc, lo, hi) {#field, unit, desc, lo, hi, offsetof(swModelParams, field)}

const ParamDesc kParams[] = {
    SW_PARAM(k_s, "N/m", "grain contact spring stiffness (eq. 5)", 1e-6f, 1e12f),
    SW_PARAM(k_d, "N s/m", "grain contact damping, times (1 + w_i + w_j) (eq. 11)", 0.0f, 1e9f),
    SW_PARAM(k_t, "N", "grain sliding friction force, times (1 + w_i + w_j) (eq. 12)", 0.0f, 1e9f),
    SW_PARAM(v_t_reg, "m/s", "friction regularisation: below this sliding speed friction grows linearly", 1e-9f, 1e3f),
    SW_PARAM(k_bridge, "N s/m", "liquid bridge coefficient between separating wet grains (eq. 13)", 0.0f, 1e9f),
    SW_PARAM(grain_density, "kg/m^3", "grain material density; grain mass = density * 4/3 pi R^3", 1.0f, 1e5f),
    SW_PARAM(k_r, "m", "radius shrink per unit wetness: r = R - k_r w (eq. 8); k_r * w_max < R", 0.0f, 1e3f),
    SW_PARAM(k_p, "1/s", "overwet spreading rate (eq. 14)", 0.0f, 1e6f),
    SW_PARAM(w_threshold, "1", "wetness above which a grain is overwet; < w_max", 0.0f, 200.0f),
    SW_PARAM(w_max, "1", "most water one grain holds", 1e-6f, 200.0f),
    SW_PARAM(w_f, "1", "fluidisation threshold: the bridge vanishes when mean wetness reaches it (eq. 13)", 0.0f, 1e3f),
    SW_PARAM(w_fluid, "1", "water carried by one fluid particle; <= w_max", 1e-6f, 200.0f),
    SW_PARAM(mu, "Pa s", "viscosity of water (eqs. 3, 10)", 0.0f, 1e6f),
    SW_PARAM(rho0, "kg/m^3", "rest density of water; fluid particle mass = rho0 R^3", 1.0f, 1e5f),
    SW_PARAM(k, "m^2/s^2", "pressure stiffness: p = k (rho - rho0); speed of sound sqrt(k)", 1e-6f, 1e9f),
    SW_PARAM(p_g, "Pa", "constant pressure of a grain as the fluid sees it (eq. 9)", 0.0f, 1e9f),
    SW_PARAM(tension, "1", "share of negative pressure kept: 1 is p = k (rho - rho0) as written, 0 clamps p >= 0 (no tensile instability)", 0.0f, 1.0f),
    SW_PARAM(max_speed, "m/s", "speed cap; with sqrt(k) it sets the CFL substep", 1e-6f, 1e4f),
    SW_PARAM(cfl, "1", "CFL number: substep <= cfl * h / (sqrt(k) + max_speed)", 0.01f, 1.0f),
    SW_PARAM(k_st, "N/m", "static model: tangential contact spring stiffness (Cundall-Strack)", 0.0f, 1e12f),
    SW_PARAM(mu_s, "1", "static model: Coulomb friction, |F_t| <= mu_s (|F_n| + F_c)", 0.0f, 10.0f),
    SW_PARAM(mu_r, "1", "static model: rolling friction, |torque| <= mu_r r_eff |F_n|", 0.0f, 10.0f),
    SW_PARAM(k_c, "N", "static model: capillary cohesion force at its strongest (mean wetness w_c)", 0.0f, 1e9f),
    SW_PARAM(w_c, "1", "static model: mean wetness of the strongest cohesion; it falls to 0 at w_f", 1e-6f, 1e3f),
    SW_PARAM(d_rupture, "m", "static model: gap beyond contact at which a liquid bridge breaks; <= R", 0.0f, 10.0f),
    SW_PARAM(lubrication, "1", "static model: share of Coulomb and rolling friction lost between overwet grains (all of it at w_max)", 0.0f, 1.0f),
};
#undef SW_PARAM

constexpr uint32_t kParamCount = uint32_t(sizeof(kParams) / sizeof(kParams[0]));
static_assert(kParamCount * sizeof(float) + sizeof(uint32_t) == sizeof(swModelParams),
              "every swModelParams field has a table row");

float& field(swModelParams& p, const ParamDesc& d) {
    return *reinterpret_cast<float*>(reinterpret_cast<char*>(&p) + d.offset);
}
float field(const swModelParams& p, const ParamDesc& d) {
    return *reinterpret_cast<const float*>(reinterpret_cast<const char*>(&p) + d.offset);
}

}  // namespace

uint32_t paramCount() { return kParamCount; }
const ParamDesc& paramDesc(uint32_t index) { return kParams[index]; }

const ParamDesc* findParam(const char* name) {
    if (!name) return nullptr;
    for (const ParamDesc& d : kParams)
        if (std::strcmp(d.name, name) == 0) return &d;
    return nullptr;
}

swModelParams defaultParams(float R) {
    if (!(R > 0.0f) || !std::isfinite(R)) R = 0.01f;
    // Froude scaling from the reference radius 0.01 m: lengths ~ s, times ~ sqrt(s), masses ~ s^3.
    const double s = double(R) / 0.01;
    const double pi = 3.14159265358979323846;
    swModelParams p{};
    p.structSize = sizeof(swModelParams);
    p.grain_density = 2600.0f;
    const double mass = 2600.0 * 4.0 / 3.0 * pi * double(R) * R * R;
    p.k_s = float(5000.0 * s * s);
    // Damping for a dry head-on restitution of 0.6: zeta = -ln e / sqrt(pi^2 + ln^2 e).
    const double lnE = std::log(0.6);
    const double zeta = -lnE / std::sqrt(pi * pi + lnE * lnE);
    p.k_d = float(2.0 * zeta * std::sqrt(double(p.k_s) * mass * 0.5));
    p.k_t = float(0.5 * mass * 9.81);  // half a grain's weight per contact, dry
    p.v_t_reg = float(0.01 * std::sqrt(s));
    p.k_bridge = 4.0f * p.k_d;
    p.k_r = 0.15f * R;
    p.k_p = float(5.0 / std::sqrt(s));
    p.w_threshold = 0.5f;
    p.w_max = 1.0f;
    p.w_f = 0.6f;
    p.w_fluid = 0.25f;  // about 4 fluid particles (R^3 each) fill a grain's pore space (~3.8 R^3)
    p.mu = float(0.5 * std::pow(s, 1.5));
    p.rho0 = 1000.0f;
    p.k = float(200.0 * s);
    p.p_g = float(100.0 * s);
    p.tension = 0.0f;
    p.max_speed = float(5.0 * std::sqrt(s));
    p.cfl = 0.4f;
    p.k_st = p.k_s * (2.0f / 7.0f);
    p.mu_s = 0.7f;
    // Dry heaps of every width from 10R at 30-35 degrees (README, "The static model"); the heaps
    // depend on the substep: 0.33 did it at ten substeps a contact, 0.30 does at eight.
    p.mu_r = 0.30f;
    // Fourteen grain weights: super-grains stand in for many real ones. Five held a damp column 16 cm
    // wide to about 30 cm (a 40 cm one fell to 0.41 of its height); ten held the 40 cm one (0.97) with
    // mu_r = 0.4 but not with 0.33 (0.38: rolling resistance carries part of the load); twelve held
    // it at 0.33 but not at 0.30 (0.39); thirteen and fourteen hold it (0.95), as real damp sand of
    // that width does (Pakpour et al. 2012 stand such columns over half a metre).
    p.k_c = float(14.0 * mass * 9.81);
    p.w_c = 0.05f;
    p.d_rupture = 0.1f * R;
    p.lubrication = 0.8f;
    return p;
}

swResult validateParams(const swModelParams& p, float R, std::string& message) {
    char buf[256];
    if (p.structSize != sizeof(swModelParams)) {
        std::snprintf(buf, sizeof buf, "swModelParams.structSize is %u, expected %u (use swDefaultModelParams)",
                      p.structSize, unsigned(sizeof(swModelParams)));
        message = buf;
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (const ParamDesc& d : kParams) {
        const float v = field(p, d);
        if (!std::isfinite(v)) {
            std::snprintf(buf, sizeof buf, "parameter %s is not finite", d.name);
            message = buf;
            return SW_ERROR_NOT_FINITE;
        }
        if (v < d.minValue || v > d.maxValue) {
            std::snprintf(buf, sizeof buf, "parameter %s = %g is outside [%g, %g] %s", d.name, double(v),
                          double(d.minValue), double(d.maxValue), d.unit);
            message = buf;
            return SW_ERROR_OUT_OF_RANGE;
        }
    }
    if (!(p.w_threshold < p.w_max)) {
        std::snprintf(buf, sizeof buf, "w_threshold = %g must be below w_max = %g", double(p.w_threshold), double(p.w_max));
        message = buf;
        return SW_ERROR_OUT_OF_RANGE;
    }
    if (!(p.w_fluid <= p.w_max)) {
        std::snprintf(buf, sizeof buf, "w_fluid = %g must not exceed w_max = %g", double(p.w_fluid), double(p.w_max));
        message = buf;
        return SW_ERROR_OUT_OF_RANGE;
    }
    if (!(double(p.k_r) * p.w_max < double(R))) {
        std::snprintf(buf, sizeof buf,
                      "k_r * w_max = %g m would make a saturated grain's radius non-positive (R = %g m)",
                      double(p.k_r) * p.w_max, double(R));
        message = buf;
        return SW_ERROR_OUT_OF_RANGE;
    }
    if (!(p.d_rupture <= R)) {
        std::snprintf(buf, sizeof buf, "d_rupture = %g m must not exceed R = %g m", double(p.d_rupture), double(R));
        message = buf;
        return SW_ERROR_OUT_OF_RANGE;
    }
    return SW_OK;
}

float getParam(const swModelParams& p, const ParamDesc& d) { return field(p, d); }
void setParam(swModelParams& p, const ParamDesc& d, float v) { field(p, d) = v; }

}  // namespace sw
