// SPH water (the paper's section 3.1, Mueller et al. 2003) and its coupling with the grains
// (section 4.3). Needs the substep's constants C.

// The smoothing kernels, support radius C.h, from the coefficients in C: poly6Coef = 315 /
// (64 pi h^9), spikyGradCoef = -45 / (pi h^6), viscLapCoef = 45 / (pi h^6) (sw::SphKernels
// computes them). poly6 W(r) from r^2; zero outside the support.
float poly6(float r2) {
  if (r2 >= C.h2) return 0.0f;
  float d = C.h2 - r2;
  return C.poly6Coef * d * d * d;
}
// The scalar s such that grad W_spiky(x) = s x, for |x| = r > 0; zero outside the support.
float spikyGradScale(float r) {
  if (r >= C.h || r <= 0.0f) return 0.0f;
  float d = C.h - r;
  return C.spikyGradCoef * d * d / r;
}
// The Laplacian of the viscosity kernel at distance r.
float viscLaplacian(float r) {
  if (r >= C.h) return 0.0f;
  return C.viscLapCoef * (C.h - r);
}

// Pressure of a fluid particle of density rho: p = k (rho - rho0), negative pressure kept at the
// share `tension` of it.
float fluidPressure(float rho) {
  float excess = rho - C.rho0;
  return C.k * (excess >= 0.0f ? excess : C.tension * excess);
}

// Adds to f the force on fluid particle i from fluid particle j (eqs. 2 and 3 times V_i, pairwise
// symmetric): d = x_i - x_j at distance r, densities, pressures and velocities.
// The pressure term: the paper's model keeps eq. 2 as Mueller 2003 symmetrises it,
// m^2 (p_i + p_j) / (2 rho_i rho_j). The static model (the default) uses the symmetric form that is
// the gradient of the fluid's internal energy (Monaghan 1992), m^2 (p_i / rho_i^2 + p_j / rho_j^2):
// where densities differ, Mueller's form does work that no energy accounts for, and a pool at rest
// at the default viscosity keeps moving at 0.2 m/s, against 0.02 m/s with this one.
void addFluidPairForce(SW_INOUT(vec3) f, vec3 d, float r, float rhoI, float pI, vec3 vi, float rhoJ, float pJ,
                       vec3 vj) {
  float m2 = C.fluidMass * C.fluidMass;
  float rr = rhoI * rhoJ;
  float pressureCoef = C.model == uint(SW_MODEL_PAPER) ? -m2 * (pI + pJ) / (2.0f * rr)
                                                       : -m2 * (pI / (rhoI * rhoI) + pJ / (rhoJ * rhoJ));
  f += (pressureCoef * spikyGradScale(r)) * d;
  f += (C.mu * m2 / rr * viscLaplacian(r)) * (vj - vi);
}

// The pressure force on fluid particle i (id idI) from fluid particle j (idJ) at the same point
// (r = 0), which addFluidPairForce leaves out: the spiky gradient has no direction there. It takes
// the gradient's limit as r -> 0, spikyGradCoef h^2, along the pair's coincidentDirection
// (grid.glsl), so fluid particles added at one point push apart as the pressure says. The caller
// adds it where r = 0 only, so every other pair's force keeps its form (and bits).
vec3 coincidentPressureForce(float rhoI, float pI, float rhoJ, float pJ, uint idI, uint idJ) {
  float m2 = C.fluidMass * C.fluidMass;
  float rr = rhoI * rhoJ;
  float pressureCoef = -m2 * (pI + pJ) / (2.0f * rr);
  return (pressureCoef * (C.spikyGradCoef * C.h2)) * coincidentDirection(idI, idJ);
}

// Force on a fluid particle from a grain (eqs. 9 and 10); the grain receives the negative.
// x_fg = x_fluid - x_grain at distance r; the fluid's velocity, pressure and volume m / rho.
vec3 couplingOnFluid(vec3 x_fg, float r, vec3 v_f, vec3 v_g, float p_f, float V_f) {
  float gs = spikyGradScale(r);
  float lap = viscLaplacian(r);
  float vv = V_f * C.grainVolume;
  return (-(vv * 0.25f) * (p_f + C.p_g) * gs) * x_fg + (C.mu * vv * 0.5f * lap) * (v_g - v_f);
}

// The fluid's walls: the semi-analytic boundary (Kulasegaram et al. 2004, Ferrand et al. 2013). A
// wall at distance d from a fluid particle (a plane as the particle sees it: the domain's faces and
// the colliders' surfaces) stands for fluid filling the half-space behind it at the rest number
// density 1 / R^3: it adds to the particle's density what that fluid would, and pushes with the
// pressure gradient that density gives. Without it a wall adds nothing, the fluid beside it has too
// little density to carry pressure, and the column above presses the bottom layer into the floor,
// where the projection of integrate.glsl keeps pushing it back: a pool laid at rest reached 0.8 m/s.
// The static model's water (the default) has these walls; the paper's keeps the projection alone.
//
// The share of the poly6 kernel's integral that lies behind the wall: 1/2 at d = 0, 0 from d = h;
// (315/256) times the integral of (1 - u^2)^4 from d/h to 1.
float wallKernelShare(float d) {
  if (d >= C.h) return 0.0f;
  float s = max(d, 0.0f) / C.h;
  float s2 = s * s;
  // the antiderivative of (1 - u^2)^4, u - 4u^3/3 + 6u^5/5 - 4u^7/7 + u^9/9, is 128/315 at 1
  float F = s * (1.0f + s2 * (-4.0f / 3.0f + s2 * (6.0f / 5.0f + s2 * (-4.0f / 7.0f + s2 * (1.0f / 9.0f)))));
  return 0.5f - (315.0f / 256.0f) * F;
}
// The size of the gradient of the spiky kernel's integral behind a wall at distance d (1/m),
// pointing away from the wall: (30/h) (q^4/4 - q^5/5), q = 1 - d/h.
float wallKernelGradient(float d) {
  if (d >= C.h) return 0.0f;
  float q = 1.0f - max(d, 0.0f) / C.h;
  float q4 = q * q * q * q;
  return (30.0f / C.h) * q4 * (0.25f - 0.2f * q);
}
// The wall's fluid as the particles see it. With h = 2R a particle has few neighbours, and the
// kernel sum over the rest lattice (spacing R) is not the continuum's integral: a particle on the
// lattice's first layer, R/2 from a wall, misses 192.8 kg/m^3 of its bulk 1009.8 where the
// half-space integral gives 216.6. Scaled by their ratio, the wall gives that layer the bulk's
// density, and the water beside a wall is not pushed away from it (unscaled, a 16 cm pool rose by
// 3%). The ratio is SW_WALL_LATTICE_SHARE (constants.h); sph_kernels_test recomputes it.
// The density a wall at distance d adds to a fluid particle. The paper's model has no such wall
// (its water meets walls only in integrate.glsl's projection), so there it adds nothing.
float wallDensity(float d) {
  if (C.model == uint(SW_MODEL_PAPER)) return 0.0f;
  return SW_WALL_LATTICE_SHARE * C.rho0 * wallKernelShare(d);
}
// The force of a wall (normal n into the fluid, distance d) on a fluid particle of density rho and
// pressure p: the pair force on it from the fluid the wall stands for, whose own pressure term is
// left out, m rho0 p / rho^2 times the kernel gradient (and the lattice's share, as the density). (Counting that fluid's pressure as the
// particle's own doubles the force and, in the default model, makes the bottom layer bounce.)
vec3 wallPressureForce(float d, vec3 n, float rho, float p) {
  if (C.model == uint(SW_MODEL_PAPER)) return vec3(0.0f);
  return (SW_WALL_LATTICE_SHARE * C.fluidMass * C.rho0 * p / (rho * rho) * wallKernelGradient(d)) * n;
}
