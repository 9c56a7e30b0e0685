// The C++ side of the shared model: the few GLSL types and built-in functions that the model's
// .glsl files use, with GLSL's meaning, so that those files compile as C++17 unchanged (Jolt's
// HLSLToCPP.h does the same for HLSL). Only what the model needs is here; every operation is
// component by component as GLSL defines it (a / s divides each component), and the reductions
// add in Eigen's order for 3-vectors (dot is x*x' + (y*y' + z*z'), Eigen's unrolled redux), with
// min, max and clamp as std::min, std::max and std::clamp, so the cpu backend's results are the
// bits of the Eigen code it replaced. (GLSL's dot may add in another order: that, and a driver's
// fused multiply-adds, is why the two backends agree within rounding rather than bit for bit.)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sw::model {

using uint = uint32_t;

struct vec3 {
    float x, y, z;
    vec3() = default;
    explicit constexpr vec3(float s) : x(s), y(s), z(s) {}
    constexpr vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    float& operator[](int a) { return (&x)[a]; }
    float operator[](int a) const { return (&x)[a]; }
    float& operator[](uint a) { return (&x)[a]; }
    float operator[](uint a) const { return (&x)[a]; }
};

// std140 vec4 / uvec4: 16 bytes, 16-aligned, as the shaders' uniform block and storage buffers.
struct alignas(16) vec4 {
    float x, y, z, w;
    vec4() = default;
    constexpr vec4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
    constexpr vec4(const vec3& v, float w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
    float operator[](uint a) const { return (&x)[a]; }
};
struct alignas(16) uvec4 {
    uint x, y, z, w;
    uvec4() = default;
    constexpr uvec4(uint x_, uint y_, uint z_, uint w_) : x(x_), y(y_), z(z_), w(w_) {}
};

inline vec3 operator+(const vec3& a, const vec3& b) { return vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline vec3 operator-(const vec3& a, const vec3& b) { return vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
inline vec3 operator-(const vec3& a) { return vec3(-a.x, -a.y, -a.z); }
inline vec3 operator*(const vec3& a, float s) { return vec3(a.x * s, a.y * s, a.z * s); }
inline vec3 operator*(float s, const vec3& a) { return vec3(s * a.x, s * a.y, s * a.z); }
inline vec3 operator/(const vec3& a, float s) { return vec3(a.x / s, a.y / s, a.z / s); }
inline vec3& operator+=(vec3& a, const vec3& b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
inline vec3& operator-=(vec3& a, const vec3& b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
inline vec3& operator*=(vec3& a, float s) { a.x *= s; a.y *= s; a.z *= s; return a; }

inline float dot(const vec3& a, const vec3& b) { return a.x * b.x + (a.y * b.y + a.z * b.z); }
inline float length(const vec3& a) { return std::sqrt(dot(a, a)); }
inline vec3 cross(const vec3& a, const vec3& b) {
    return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
inline float abs(float a) { return std::fabs(a); }
inline float uintBitsToFloat(uint bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}
inline vec3 abs(const vec3& a) { return vec3(std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)); }
inline vec3 max(const vec3& a, const vec3& b) { return vec3(std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)); }
inline vec3 xyz(const vec4& v) { return vec3(v.x, v.y, v.z); }

using std::sqrt;
using std::floor;
inline float min(float a, float b) { return std::min(a, b); }
inline float max(float a, float b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }
inline uint min(uint a, uint b) { return std::min(a, b); }
inline uint max(uint a, uint b) { return std::max(a, b); }
inline float clamp(float v, float lo, float hi) { return std::clamp(v, lo, hi); }

// Out and in-out parameters: references in C++, GLSL's copy-in/copy-out qualifiers in the shaders.
#define SW_OUT(T) T&
#define SW_INOUT(T) T&

// A formula the cpu's hottest loops call once per contact, inlined there (its arguments, five
// vectors and its springs, then stay in registers); nothing in GLSL.
#if defined(__GNUC__)
#define SW_HOT __attribute__((always_inline))
#elif defined(_MSC_VER)
#define SW_HOT __forceinline
#else
#define SW_HOT
#endif

}  // namespace sw::model
