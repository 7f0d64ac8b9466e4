#pragma once
// What an accelerometer away from the pivot reads on the balancing body (planar model of plant.hpp: one rotation
// theta about the fixed pivot edge). At r in the body frame it measures the specific force there: the point's
// acceleration, tangential (alpha x r) plus centripetal (omega x (omega x r)), minus gravity. The tilt the firmware
// takes from two accelerometer axes with atan2 is therefore exact only at the pivot; elsewhere it is corrupted in
// proportion to |r| and to the motion the controller causes. The gyro reads the same rate anywhere on a rigid body.
//
// Body frame: origin on the pivot edge; y from the pivot through the centre of mass when upright; x horizontal at
// upright, positive on the side a positive theta tilts towards. With the body's axes e_x = (cos t, -sin t) and
// e_y = (sin t, cos t) in a world frame (X horizontal, Y up), the point x e_x + y e_y accelerates by
//   alpha (y e_x - x e_y) - omega^2 (x e_x + y e_y),
// and the specific force in body axes is
//   f_x = alpha y - omega^2 x - g sin theta,   f_y = -alpha x - omega^2 y + g cos theta,
// from which the accelerometer tilt is atan2(-f_x, f_y).

namespace imutk::sim {

// Where the IMU sits in the plane of the model, metres (body frame above). The coordinate along the pivot axis
// does not enter a planar model.
struct LeverArm {
  double x = 0.0;
  double y = 0.0;
};

// The body's rotation at one instant.
struct BodyMotion {
  double angle = 0.0;         // theta, rad
  double rate = 0.0;          // omega, rad/s
  double acceleration = 0.0;  // alpha, rad/s^2
};

// The tilt (rad) the accelerometer at `arm` gives through atan2; equals motion.angle at the pivot.
[[nodiscard]] double accelerometer_tilt(const BodyMotion& motion, const LeverArm& arm, double gravity);

// The linearised model's prediction of that tilt's error at small angles: -(alpha y - omega^2 x) / g, rad.
[[nodiscard]] double linearised_tilt_error(const BodyMotion& motion, const LeverArm& arm, double gravity);

}  // namespace imutk::sim
