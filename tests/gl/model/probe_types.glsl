// One case of the model agreement test (model_agreement_test.cpp): inputs and outputs, the same
// struct in C++ and in the probe shader's storage buffers (std430: vec4 arrays, stride 16).
struct ProbeIn {
  vec4 v[8];
  uvec4 u;
  Collider col;
};
struct ProbeOut {
  vec4 o[21];
  uvec4 u[6];
};
