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

// Adds to f the force on fluid particle i from fluid particle j (Mueller 2003 eqs. 2 and 3 times
// V_i, pairwise symmetric): d = x_i - x_j at distance r, densities, pressures and velocities.
void addFluidPairForce(SW_INOUT(vec3) f, vec3 d, float r, float rhoI, float pI, vec3 vi, float rhoJ, float pJ,
                       vec3 vj) {
  float m2 = C.fluidMass * C.fluidMass;
  float rr = rhoI * rhoJ;
  float pressureCoef = -m2 * (pI + pJ) / (2.0f * rr);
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
