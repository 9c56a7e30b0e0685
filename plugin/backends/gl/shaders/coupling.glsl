// Force on a fluid particle from a grain (paper eqs. 9 and 10); the grain receives the negative.
// x_fg = x_fluid - x_grain (couplingOnFluid in cpu_backend.cpp).
vec3 couplingOnFluid(vec3 x_fg, float r, vec3 v_f, vec3 v_g, float p_f, float V_f) {
  float gs = spikyGradScale(r);
  float lap = viscLaplacian(r);
  float vv = V_f * C.grainVolume;
  return (-(vv * 0.25) * (p_f + C.p_g) * gs) * x_fg + (C.mu * vv * 0.5 * lap) * (v_g - v_f);
}
