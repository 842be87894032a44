#include "toroidal_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pendular::bridge {

namespace {
// 1 - cos(u) and 1 - sin(u) without cancellation at small u and near pi/2.
double one_minus_cos(double u) {
  const double s = std::sin(0.5 * u);
  return 2.0 * s * s;
}
double one_minus_sin(double u) { return one_minus_cos(0.5 * M_PI - u); }
}  // namespace

ToroidalArc arc_from_sphere1(double r1, double beta, double theta, double s) {
  // r_int = a - c r_ext with a = r1 sin(beta), c = 1 - sin(beta + theta);
  // substituting into Eq. (2): s c r_ext^2 - (s a + c + 1) r_ext + a = 0.
  // Written in the cancellation-free form of the smaller root.
  const double a = r1 * std::sin(beta);
  const double c = one_minus_sin(beta + theta);
  const double b = s * a + c + 1.0;
  const double disc = std::max(0.0, b * b - 4.0 * s * c * a);
  ToroidalArc arc;
  arc.r_ext = 2.0 * a / (b + std::sqrt(disc));
  arc.r_int = a - c * arc.r_ext;
  arc.x_c = r1 * std::cos(beta) + arc.r_ext * std::cos(beta + theta);
  arc.y_c = arc.r_int + arc.r_ext;
  arc.r1_minus_xc = r1 * one_minus_cos(beta) - arc.r_ext * std::cos(beta + theta);
  return arc;
}

double cos_contact_angle_on_sphere2(const ToroidalArc& arc, double r2, double D) {
  // |C2 - Cm|^2 = r2^2 + r_ext^2 + 2 r2 r_ext cos(theta_2) with C2 - Cm = (r2 + e,
  // -y_c), e = r1 + D - x_c, and y_c^2 - r_ext^2 = r_int (r_int + 2 r_ext).
  const double e = arc.r1_minus_xc + D;
  return (2.0 * r2 * e + e * e + arc.r_int * (arc.r_int + 2.0 * arc.r_ext)) / (2.0 * arc.r_ext * r2);
}

double filling_angle_on_sphere2(const ToroidalArc& arc, double L, double theta2) {
  const double dx = L - arc.x_c, dy = arc.y_c;
  const double rho = std::hypot(dx, dy);
  // Angle of C2->Cm from the -x axis, less the angle gamma at C2 between C2->Cm and
  // C2->P2 (the intersection nearer the axis is the one on the arc's lower part).
  // In the triangle C2, P2, Cm the angle at P2 is pi - theta2, so by the law of
  // sines sin(gamma) = r_ext sin(theta2) / rho, gamma acute.
  const double phi = std::atan2(dy, dx);
  const double gamma = std::asin(std::clamp(arc.r_ext * std::sin(theta2) / rho, -1.0, 1.0));
  return phi - gamma;
}

double toroidal_gap(double r1, double r2, double beta, double theta, double s) {
  const ToroidalArc arc = arc_from_sphere1(r1, beta, theta, s);
  // Sphere 2 meets the arc with contact angle theta where its centre is at distance
  // rho from the arc centre, rho^2 = r2^2 + r_ext^2 + 2 r_ext r2 cos(theta), i.e. at
  // L = x_c + h with h^2 = rho^2 - y_c^2 = r2^2 + q. gap = L - r1 - r2 = h - r2 -
  // (r1 - x_c), with h - r2 = q / (h + r2): every term gap-sized.
  const double q = 2.0 * arc.r_ext * r2 * std::cos(theta) - arc.r_int * (arc.r_int + 2.0 * arc.r_ext);
  const double h2 = r2 * r2 + q;
  if (!(h2 >= 0.0) || !(arc.r_int > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double h = std::sqrt(h2);
  const double gap = q / (h + r2) - arc.r1_minus_xc;
  const double L = r1 + r2 + gap;
  if (!(filling_angle_on_sphere2(arc, L, theta) > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return gap;
}

double toroidal_volume(const ToroidalArc& arc, double r1, double beta1, double r2, double beta2, double L) {
  const double r = arc.r_ext, yc = arc.y_c;
  auto primitive = [&](double u) {
    u = std::clamp(u, -r, r);
    const double w = std::sqrt(std::max(0.0, r * r - u * u));
    // integral of y^2 with y = yc - sqrt(r^2 - u^2)
    return (yc * yc + r * r) * u - u * u * u / 3.0 - yc * (u * w + r * r * std::asin(u / r));
  };
  const double x1 = r1 * std::cos(beta1);
  const double x2 = L - r2 * std::cos(beta2);
  const double body = M_PI * (primitive(x2 - arc.x_c) - primitive(x1 - arc.x_c));
  auto cap = [](double R, double b) {
    const double c = std::cos(b);
    return M_PI * R * R * R * (1.0 - c) * (1.0 - c) * (2.0 + c) / 3.0;
  };
  return body - cap(r1, beta1) - cap(r2, beta2);
}

}  // namespace pendular::bridge
