// Second-order forward-mode automatic differentiation for small, fixed numbers
// of unknowns: a Jet<N> carries a value, its gradient and its Hessian with
// respect to N independent variables.
//
// Contact schemes use it to write the kinematics of a contact point (gap,
// slip increment) once, in closed form, and obtain the exact first and second
// derivatives that the consistent tangent needs (the "geometric" terms of
// Wriggers 2006, §4.3 and §9): the tangent is then the exact linearisation of
// the discrete kinematics, with no hand-derived formula to get wrong.
//
// Rules (chain rule to second order), for f(a) with f' and f'':
//   value  f(a),  gradient  f' a.g,  Hessian  f' a.H + f'' a.g a.g^T
// and for products  (ab).H = a.H b + b.H a + a.g b.g^T + b.g a.g^T.
// The Hessian is symmetric and stored packed: its upper triangle, row by row
// (N(N+1)/2 entries, 120 instead of 225 for N = 15), which halves the cost of
// every operation, O(N^2); N is at most a few tens (one contact point's DOFs).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace rhizo {

template <int N>
struct Jet {
  static constexpr int kPacked = N * (N + 1) / 2;
  using Grad = Eigen::Matrix<double, N, 1>;
  using Packed = Eigen::Matrix<double, kPacked, 1>;
  using Hess = Eigen::Matrix<double, N, N>;

  double v = 0.0;
  Grad g = Grad::Zero();
  Packed h = Packed::Zero();  ///< upper triangle of the Hessian, row-major: (0,0), (0,1), ..., (0,N-1), (1,1), ...

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT(google-explicit-constructor): constants mix freely
  /// For results whose every entry is written next: skips the zero fill.
  struct Uninitialised {};
  explicit Jet(Uninitialised) : g(), h() {}

  /// The i-th independent variable with value `value`.
  static Jet variable(double value, int i) {
    Jet j(value);
    j.g[i] = 1.0;
    return j;
  }

  /// The full (symmetric) Hessian.
  Hess hessian() const {
    Hess m;
    int k = 0;
    for (int i = 0; i < N; ++i)
      for (int j = i; j < N; ++j, ++k) m(i, j) = m(j, i) = h[k];
    return m;
  }

  /// h += s a a^T (packed).
  static void add_outer(Packed& h, const Grad& a, double s) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double sa = s * a[i];
      for (int j = i; j < N; ++j, ++k) h[k] += sa * a[j];
    }
  }
  /// h += a b^T + b a^T (packed).
  static void add_outer_pair(Packed& h, const Grad& a, const Grad& b) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = a[i], bi = b[i];
      for (int j = i; j < N; ++j, ++k) h[k] += ai * b[j] + bi * a[j];
    }
  }

  /// f(a) given f(a.v), f'(a.v), f''(a.v).
  static Jet chain(const Jet& a, double f, double df, double d2f) {
    Jet r{Uninitialised{}};
    r.v = f;
    r.g = df * a.g;
    r.h = df * a.h;
    add_outer(r.h, a.g, d2f);
    return r;
  }

  Jet& operator+=(const Jet& b) {
    v += b.v;
    g += b.g;
    h += b.h;
    return *this;
  }
  Jet& operator-=(const Jet& b) {
    v -= b.v;
    g -= b.g;
    h -= b.h;
    return *this;
  }
  Jet& operator*=(double s) {
    v *= s;
    g *= s;
    h *= s;
    return *this;
  }
};

template <int N>
Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r = a;
  r *= -1.0;
  return r;
}
template <int N>
Jet<N> operator+(Jet<N> a, const Jet<N>& b) {
  return a += b;
}
template <int N>
Jet<N> operator-(Jet<N> a, const Jet<N>& b) {
  return a -= b;
}
template <int N>
Jet<N> operator+(Jet<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
Jet<N> operator+(double b, Jet<N> a) {
  a.v += b;
  return a;
}
template <int N>
Jet<N> operator-(Jet<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
Jet<N> operator-(double b, const Jet<N>& a) {
  Jet<N> r = -a;
  r.v += b;
  return r;
}
template <int N>
Jet<N> operator*(Jet<N> a, double s) {
  return a *= s;
}
template <int N>
Jet<N> operator*(double s, Jet<N> a) {
  return a *= s;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r{typename Jet<N>::Uninitialised{}};
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  r.h = a.h * b.v + b.h * a.v;
  Jet<N>::add_outer_pair(r.h, a.g, b.g);  // the contact kernel's hot spot
  return r;
}
template <int N>
Jet<N> inverse(const Jet<N>& a) {
  const double i = 1.0 / a.v;
  return Jet<N>::chain(a, i, -i * i, 2.0 * i * i * i);
}
template <int N>
Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  return a * inverse(b);
}
template <int N>
Jet<N> operator/(Jet<N> a, double s) {
  return a *= 1.0 / s;
}
template <int N>
Jet<N> operator/(double s, const Jet<N>& a) {
  return s * inverse(a);
}
template <int N>
Jet<N> sqrt(const Jet<N>& a) {
  const double s = std::sqrt(a.v);
  return Jet<N>::chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}

/// A 3-vector of jets (positions, normals) with the few operations the
/// contact kinematics need.
template <int N>
struct JetVec3 {
  Jet<N> c[3];

  Jet<N>& operator[](int i) { return c[i]; }
  const Jet<N>& operator[](int i) const { return c[i]; }

  static JetVec3 constant(const Eigen::Vector3d& x) {
    JetVec3 r;
    for (int i = 0; i < 3; ++i) r.c[i] = Jet<N>(x[i]);
    return r;
  }
  Eigen::Vector3d value() const { return {c[0].v, c[1].v, c[2].v}; }
};

template <int N>
JetVec3<N> operator+(const JetVec3<N>& a, const JetVec3<N>& b) {
  JetVec3<N> r;
  for (int i = 0; i < 3; ++i) r.c[i] = a.c[i] + b.c[i];
  return r;
}
template <int N>
JetVec3<N> operator-(const JetVec3<N>& a, const JetVec3<N>& b) {
  JetVec3<N> r;
  for (int i = 0; i < 3; ++i) r.c[i] = a.c[i] - b.c[i];
  return r;
}
template <int N>
JetVec3<N> operator*(const Jet<N>& s, const JetVec3<N>& a) {
  JetVec3<N> r;
  for (int i = 0; i < 3; ++i) r.c[i] = s * a.c[i];
  return r;
}
template <int N>
JetVec3<N> operator*(double s, const JetVec3<N>& a) {
  JetVec3<N> r;
  for (int i = 0; i < 3; ++i) r.c[i] = s * a.c[i];
  return r;
}
template <int N>
Jet<N> dot(const JetVec3<N>& a, const JetVec3<N>& b) {
  return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2];
}
template <int N>
Jet<N> dot(const JetVec3<N>& a, const Eigen::Vector3d& b) {
  return a.c[0] * b[0] + a.c[1] * b[1] + a.c[2] * b[2];
}
template <int N>
JetVec3<N> cross(const JetVec3<N>& a, const JetVec3<N>& b) {
  JetVec3<N> r;
  r.c[0] = a.c[1] * b.c[2] - a.c[2] * b.c[1];
  r.c[1] = a.c[2] * b.c[0] - a.c[0] * b.c[2];
  r.c[2] = a.c[0] * b.c[1] - a.c[1] * b.c[0];
  return r;
}
template <int N>
Jet<N> norm(const JetVec3<N>& a) {
  return sqrt(dot(a, a));
}
template <int N>
JetVec3<N> normalized(const JetVec3<N>& a) {
  return inverse(norm(a)) * a;
}

}  // namespace rhizo
