#pragma once
// Vec3<Real>: a 3-vector for particle kernels (host and device). Kernels use this small
// aggregate rather than Eigen so that nvcc sees plain arithmetic it keeps in registers;
// host-side geometry (mass properties, meshes) uses Eigen.
#include "parallel/Macros.hpp"

#include <cmath>

namespace gcsph {

template <class Real>
struct Vec3 {
  Real x{}, y{}, z{};

  GCSPH_HD constexpr Real& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }
  GCSPH_HD constexpr const Real& operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }

  GCSPH_HD constexpr Vec3& operator+=(const Vec3& o)
  {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  GCSPH_HD constexpr Vec3& operator-=(const Vec3& o)
  {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  GCSPH_HD constexpr Vec3& operator*=(Real s)
  {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  template <class Other>
  GCSPH_HD constexpr Vec3<Other> cast() const
  {
    return Vec3<Other>{static_cast<Other>(x), static_cast<Other>(y), static_cast<Other>(z)};
  }
};

template <class Real>
GCSPH_HD constexpr Vec3<Real> operator+(Vec3<Real> a, const Vec3<Real>& b)
{
  return a += b;
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> operator-(Vec3<Real> a, const Vec3<Real>& b)
{
  return a -= b;
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> operator-(const Vec3<Real>& a)
{
  return Vec3<Real>{-a.x, -a.y, -a.z};
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> operator*(Vec3<Real> a, Real s)
{
  return a *= s;
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> operator*(Real s, Vec3<Real> a)
{
  return a *= s;
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> operator/(Vec3<Real> a, Real s)
{
  return a *= (Real(1) / s);
}
template <class Real>
GCSPH_HD constexpr bool operator==(const Vec3<Real>& a, const Vec3<Real>& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class Real>
GCSPH_HD constexpr Real dot(const Vec3<Real>& a, const Vec3<Real>& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class Real>
GCSPH_HD constexpr Vec3<Real> cross(const Vec3<Real>& a, const Vec3<Real>& b)
{
  return Vec3<Real>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class Real>
GCSPH_HD constexpr Real norm2(const Vec3<Real>& a)
{
  return dot(a, a);
}
template <class Real>
GCSPH_HD inline Real norm(const Vec3<Real>& a)
{
  return std::sqrt(dot(a, a));
}

using Vec3d = Vec3<double>;
using Vec3f = Vec3<float>;

}  // namespace gcsph
