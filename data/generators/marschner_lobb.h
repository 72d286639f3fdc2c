// The Marschner-Lobb test signal (Marschner & Lobb 1994, "An evaluation of reconstruction filters for
// volume rendering"): on [-1,1]^3,
//   rho(x,y,z) = (1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
//   rho_r(r)   = cos(2 pi f_M cos(pi r / 2)),
// with f_M = 6 and alpha = 0.25. Values lie in [0, 1].
#pragma once

namespace pvtc::data {

inline constexpr double kMarschnerLobbFm = 6.0;
inline constexpr double kMarschnerLobbAlpha = 0.25;

double marschner_lobb(double x, double y, double z, double fm = kMarschnerLobbFm, double alpha = kMarschnerLobbAlpha);

// Voxel i of n samples the coordinate -1 + 2i/(n-1) (both ends included; 0 when n = 1).
double marschner_lobb_coordinate(unsigned i, unsigned n);

}  // namespace pvtc::data
