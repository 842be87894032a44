#pragma once
// The toroidal (circular-arc meridian) bridge between two spheres, paper Fig. 2 and
// Appendix 1. Sphere 1 (radius r1, centre at the origin) and sphere 2 (radius r2,
// centre at x = r1 + r2 + D on the axis). The arc leaves sphere 1 at half-filling
// angle beta with contact angle theta; the suction fixes its radii through Eq. (2)
// with Eq. (16).
namespace pendular::bridge {

struct ToroidalArc {
  double r_ext = 0.0;  // arc radius
  double r_int = 0.0;  // neck radius
  double x_c = 0.0;    // arc centre, axial coordinate (the neck's position)
  double y_c = 0.0;    // arc centre, radial coordinate = r_int + r_ext
  // r1 - x_c, computed without cancellation: the gap-sized lengths below are small
  // differences of lengths of order r2 when r_ext << r2 (high suction, R2 >> R1).
  double r1_minus_xc = 0.0;
};

// Eq. (16) r1 sin(beta) + r_ext sin(beta + theta) = r_int + r_ext with Eq. (2)
// S = T (1/r_ext - 1/r_int): a quadratic in r_ext whose smaller root is the only
// one with r_int > 0.
ToroidalArc arc_from_sphere1(double r1, double beta, double theta, double suction_over_tension);

// Cosine of the contact angle the arc makes with sphere 2 (radius r2) at gap D:
// above 1 when the arc does not reach the sphere, below -1 when the sphere lies
// inside the arc's circle. By the law of cosines at the contact point, written in
// gap-sized terms (no cancellation of r2^2).
double cos_contact_angle_on_sphere2(const ToroidalArc& arc, double r2, double D);

// The gap at which the arc meets sphere 2 with contact angle theta; NaN if no such
// position exists or the contact point would not lie on the arc's lower part.
double toroidal_gap(double r1, double r2, double beta, double theta, double suction_over_tension);

// Half-filling angle on sphere 2 for an arc meeting it at centre distance L with
// contact angle theta2. Uses the known angle at the contact point (pi - theta2)
// rather than intersecting the circles, which is ill-conditioned when they are
// tangent (theta2 = 0): a rounding error eps in the distance moves the
// intersection by sqrt(eps).
double filling_angle_on_sphere2(const ToroidalArc& arc, double L, double theta2);

// Liquid volume between the spheres: the solid of revolution under the arc from
// contact to contact, minus the two spherical caps.
double toroidal_volume(const ToroidalArc& arc, double r1, double beta1, double r2, double beta2, double L);

}  // namespace pendular::bridge
