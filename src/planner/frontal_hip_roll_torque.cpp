// Hip-roll torque of the frontal model (see pedi/planner/frontal_hip_roll_torque.hpp).
#include "pedi/planner/frontal_hip_roll_torque.hpp"

#include <cmath>

#include "pedi/model/trb_index.hpp"

namespace pedi {

FrontalHipRollTorque frontalHipRollTorque(const double* x, const double* u, const TrbParams& params,
                                          int leg) {
  namespace fr = pedi::frontal;
  const double ay = params.abad_point_B[leg].y(), az = params.abad_point_B[leg].z();
  const double c = std::cos(x[fr::kRoll]), s = std::sin(x[fr::kRoll]);
  // abad point relative to the torso COM in W, and its roll derivative (-Az, Ay)
  const double Ay = c * ay - s * az, Az = s * ay + c * az;
  const double ry = x[fr::wheelY(leg)] - x[fr::kTorsoY] - Ay;
  const double rz = x[fr::wheelZ(leg)] - x[fr::kTorsoZ] - Az;
  const double fy = u[fr::legForce(leg)], fz = u[fr::legForce(leg) + 1];
  FrontalHipRollTorque t;
  t.tau_Nm = rz * fy - ry * fz;
  // d ry / d roll = Az, d rz / d roll = -Ay; second: d2 ry = Ay, d2 rz = Az
  const double g[7] = {fz, -fy, -Ay * fy - Az * fz, -fz, fy, rz, -ry};
  const double H[7] = {Az * fy - Ay * fz, -Ay, -Az, 1.0, -1.0, -1.0, 1.0};
  for (int i = 0; i < 7; ++i) {
    t.gradient[i] = g[i];
    t.hessian[i] = H[i];
  }
  return t;
}

}  // namespace pedi
