// SPH smoothing kernels of Mueller et al. 2003 (the paper's section 3.1), support radius h, from
// the coefficients of plugin/model/uniforms.h (poly6Coef = 315 / (64 pi h^9), spikyGradCoef =
// -45 / (pi h^6), viscLapCoef = 45 / (pi h^6)). Every backend and the kernel tests use these.

// poly6 W(r) from r^2; zero outside the support.
float kernelPoly6(float r2, float h2, float coef) {
  if (r2 >= h2) return 0.0f;
  float d = h2 - r2;
  return coef * d * d * d;
}
// The scalar s such that grad W_spiky(x) = s x, for |x| = r > 0; zero outside the support.
float kernelSpikyGradScale(float r, float h, float coef) {
  if (r >= h || r <= 0.0f) return 0.0f;
  float d = h - r;
  return coef * d * d / r;
}
// The Laplacian of the viscosity kernel at distance r.
float kernelViscLaplacian(float r, float h, float coef) {
  if (r >= h) return 0.0f;
  return coef * (h - r);
}
