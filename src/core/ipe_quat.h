/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_quat.h - unit quaternions for the particle orientation (doc/model.md §1, Eq. 10-12).
 *
 * q = (q0, q1, q2, q3), scalar first, |q| = 1, the active rotation body -> lab; R(q) maps lab
 * components to body components (see ipe_conventions.h). Orientation is advanced by exact
 * rotations (ipe_quat_rotate) so that |q| = 1 holds to rounding, not by adding increments.
 */
#ifndef IPE_QUAT_H
#define IPE_QUAT_H

#ifdef __cplusplus
extern "C" {
#endif

/* q from z-x-z Euler angles phi1, phi2, phi3 [rad] (Eq. 10). */
void ipe_quat_from_euler(double phi1, double phi2, double phi3, double q[4]);

/* R(q), Eq. 11 as corrected in doc/model.md §1: row-major, a_b = R a_lab. q need not be exactly
 * unit: the matrix is computed from q/|q|. */
void ipe_quat_to_matrix(const double q[4], double R[9]);

/* The same for a q known to be unit to rounding (no normalisation: e.g. the exact exponential of a
 * rotation vector). */
void ipe_quat_to_matrix_unit(const double q[4], double R[9]);

/* The long-axis (body axis 1) direction in the lab frame: row 0 of R(q). */
void ipe_quat_axis1(const double q[4], double e1[3]);

/* Hamilton product r = a (x) b (r may alias neither a nor b). */
void ipe_quat_mul(const double a[4], const double b[4], double r[4]);

/* exp(theta/2) as a unit quaternion for a lab rotation vector theta [rad]: rotation by
 * |theta| about theta/|theta|. Accurate for small |theta| (series). */
void ipe_quat_exp(const double theta[3], double q[4]);

/* q <- exp(theta/2) (x) q: rotates the body by the lab rotation vector theta [rad]. */
void ipe_quat_rotate(double q[4], const double theta[3]);

/* dq/dt for the lab angular velocity w [rad/s] (Eq. 12 with w_b = R w). */
void ipe_quat_rate(const double q[4], const double w[3], double dqdt[4]);

/* q <- q/|q|; returns -1 (q unchanged) if |q| is zero or not finite. */
int ipe_quat_normalise(double q[4]);

/* Rotation vector of q (log map, angle in [0, pi]): q = exp(theta/2). */
void ipe_quat_log(const double q[4], double theta[3]);

/* Angle [rad] of the rotation between unit quaternions a and b, in [0, pi]: 2 atan2(|v|, |s|) of
 * a (x) b*, accurate for small angles (where acos of the scalar part loses half the digits). */
double ipe_quat_angle(const double a[4], const double b[4]);

/* The unit quaternion q (q0 >= 0) of the proper rotation A, row-major, x' = A x in the lab:
 * ipe_quat_to_matrix(q) = A^T. Shepperd's method (the largest of the four pivots), so it is
 * accurate at every angle. Returns 0, or -1 (q untouched) if A is not a rotation to 1e-9
 * (|A^T A - I| or |det A - 1|), or not finite. */
int ipe_quat_from_rotation(const double A[9], double q[4]);

/* Applies the lab orthogonal map T (row-major, x' = T x: a rotational cyclic's or a mirror's) to
 * a body of orientation q. A rotation (det T = +1): q <- q_T (x) q. A reflection (det T = -1)
 * maps the body onto its mirror image; a prolate spheroid (axis 1) with a spherical inclusion
 * centred at r_b (body frame) is symmetric across the plane through axis 1 and r_b, so the
 * image is the same body rotated by P = T (I - 2 m m^T), m that plane's unit normal in the lab
 * (any plane through axis 1 if r_b is on it): q <- q_P (x) q. (The lab angular velocity, a
 * pseudovector, maps to det(T) T w.) Returns 0, or -1 (q untouched) if T is not orthogonal to
 * 1e-9 or not finite. */
int ipe_quat_transform(const double T[9], const double r_b[3], double q[4]);

#ifdef __cplusplus
}
#endif

#endif /* IPE_QUAT_H */
