#pragma once
// Where each per-knot variable sits inside the knot's block of the NLP vector.
namespace mato::centroidal::detail {

inline constexpr int kOffsetR = 0;
inline constexpr int kOffsetRDot = 3;
inline constexpr int kOffsetTheta = 6;
inline constexpr int kOffsetThetaDot = 9;
inline constexpr int kOffsetL = 12;
inline constexpr int kOffsetLDot = 15;
inline constexpr int kOffsetFeet = 18;    // p_j at 18 + 3 j
inline constexpr int kOffsetForces = 30;  // f_j at 30 + 3 j
inline constexpr int kOffsetE = 42;
inline constexpr int kOffsetGamma = 45;
inline constexpr int kVariablesPerKnot = 42;
inline constexpr int kVariablesPerKnotEllipsoid = 48;

}  // namespace mato::centroidal::detail
