#pragma once
#include <cmath>

// Number types the contact law is written for: `double` (one contact) and
// `Lanes4` (four contacts side by side in one AVX register). The law is one
// template over them, and every operation it uses (+ - * /, sqrt, min, max,
// select) rounds the same in a lane as in a double, so a contact gets the same
// bits whichever way it was evaluated. That holds only without fused
// multiply-adds: Lanes4 code is compiled for "avx2" alone, never "fma".
namespace hf::lanes {

using Lanes4 = double __attribute__((vector_size(32)));
using Mask4 = long long __attribute__((vector_size(32)));

// std::max(a, b) and std::min(a, b) are (a < b) ? b : a and (b < a) ? b : a.
[[gnu::always_inline]] inline double max(double a, double b) { return a < b ? b : a; }
[[gnu::always_inline]] inline double min(double a, double b) { return b < a ? b : a; }
[[gnu::always_inline]] inline double sqrt(double a) { return std::sqrt(a); }
[[gnu::always_inline]] inline double select(bool c, double a, double b) { return c ? a : b; }
[[gnu::always_inline]] inline bool any(bool c) { return c; }

// Generic vector code, no target attribute: these are inlined into the one
// AVX2 function that uses them (pair_forces.cpp) and compiled there as AVX2
// (an AVX2 helper could not be inlined into the generic template of the law).
[[gnu::always_inline]] inline Lanes4 max(Lanes4 a, Lanes4 b) { return a < b ? b : a; }
[[gnu::always_inline]] inline Lanes4 min(Lanes4 a, Lanes4 b) { return b < a ? b : a; }
[[gnu::always_inline]] inline Lanes4 sqrt(Lanes4 a) {
  return Lanes4{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
}
[[gnu::always_inline]] inline Lanes4 select(Mask4 c, Lanes4 a, Lanes4 b) { return c ? a : b; }
[[gnu::always_inline]] inline bool any(Mask4 c) { return (c[0] | c[1] | c[2] | c[3]) != 0; }

// A 3-vector of lanes; plain component arithmetic in a fixed order, so that
// the double and the Lanes4 instantiations do the same operations.
template <class T>
struct V3 {
  T x, y, z;
};

template <class T>
[[gnu::always_inline]] inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[gnu::always_inline]] inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
[[gnu::always_inline]] inline V3<T> operator*(const T& s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
[[gnu::always_inline]] inline T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
[[gnu::always_inline]] inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace hf::lanes
