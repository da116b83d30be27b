// A plain 2D vector of doubles (metres, metres per second, ...). The engine's public
// types use it so that strategies never see Box2D.
#pragma once

#include <cmath>

#include "base/periodic.h"

namespace pitchlab {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;

  // sqrt(x^2 + y^2), not std::hypot: glibc's hypot is exact but ~10x slower, and no
  // vector here comes near overflow.
  double Norm() const { return std::sqrt(x * x + y * y); }
  constexpr double SquaredNorm() const { return x * x + y * y; }
  constexpr double Dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double Cross(Vec2 o) const { return x * o.y - y * o.x; }
  // Unit vector in the same direction; the zero vector stays zero.
  Vec2 Normalized() const {
    const double n = Norm();
    return n > 0.0 ? Vec2{x / n, y / n} : Vec2{};
  }
  // Rotated counter-clockwise by `angle` radians.
  Vec2 Rotated(double angle) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * x - s * y, s * x + c * y};
  }
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
inline double Distance(Vec2 a, Vec2 b) { return (a - b).Norm(); }
// Unit vector at `angle` radians from +x.
inline Vec2 UnitFromAngle(double angle) { return {std::cos(angle), std::sin(angle)}; }

inline constexpr double kPi = 3.14159265358979323846;

// Wraps an angle into [-pi, pi).
inline double WrapAngle(double a) { return ReduceToPeriod(a + kPi, 2.0 * kPi) - kPi; }
// Wraps an angle in degrees (the SimuroSot interface's unit) into [-180, 180).
inline double WrapDegrees(double d) { return ReduceToPeriod(d + 180.0, 360.0) - 180.0; }

}  // namespace pitchlab
