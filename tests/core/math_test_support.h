#pragma once
// Random inputs and comparisons for the math property tests (tests/core/*_test.cpp). Every test seeds its
// own std::mt19937 with kSeed, so a failure reproduces; kCases inputs per property.
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <random>

namespace mathtest {

inline constexpr unsigned kSeed = 1234;
inline constexpr int kCases = 1000;
inline constexpr float kPi = 3.14159265358979f;

inline float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// Uniform on the sphere: a normalised 3D Gaussian sample.
inline glm::vec3 unitVector(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (;;) {
    const glm::vec3 v(g(rng), g(rng), g(rng));
    const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (l > 1e-3f) return v / l;
  }
}

inline glm::vec3 vector(std::mt19937& rng, float range) {
  return glm::vec3(uniform(rng, -range, range), uniform(rng, -range, range), uniform(rng, -range, range));
}

// Uniform on the rotation group: a normalised 4D Gaussian sample (either sign of w).
inline glm::quat unitQuat(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (;;) {
    const glm::quat q(g(rng), g(rng), g(rng), g(rng));
    const float l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (l > 1e-3f) return q / l;
  }
}

template <int C, int R>
float maxAbsDiff(const glm::mat<C, R, float, glm::defaultp>& a,
                 const glm::mat<C, R, float, glm::defaultp>& b) {
  float d = 0.0f;
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) d = std::fmax(d, std::fabs(a[c][r] - b[c][r]));
  return d;
}

inline float maxAbsDiff(const glm::vec3& a, const glm::vec3& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

inline float maxAbsDiff(const glm::quat& a, const glm::quat& b) {
  return std::fmax(std::fmax(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                   std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

// Distance between q and the nearer of r, -r (they are the same rotation).
inline float signlessDiff(const glm::quat& q, const glm::quat& r) {
  return std::fmin(maxAbsDiff(q, r), maxAbsDiff(q, -r));
}

// An angle wrapped to (-pi, pi].
inline float wrapAngle(float a) {
  return std::remainder(a, 2.0f * kPi);
}

} // namespace mathtest
