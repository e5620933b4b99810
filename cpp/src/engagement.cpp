#include "landguide/engagement.hpp"

#include <cmath>

namespace landguide {

EngagementState engagement_from_ned(const Eigen::Vector3d& uav_pos, const VelocitySetpoint& uav_vel,
                                    const Eigen::Vector3d& target_pos, double v_t, double alpha_t,
                                    const TargetRates& rates) noexcept {
  const double d_north = target_pos.x() - uav_pos.x();
  const double d_east = target_pos.y() - uav_pos.y();
  EngagementState s;
  s.r_xy = std::hypot(d_north, d_east);
  s.r_z = uav_pos.z() - target_pos.z();  // (-down_target) - (-down_uav)
  s.psi = std::atan2(d_east, d_north);
  s.v_p = uav_vel.v_p;
  s.alpha_p = uav_vel.alpha_p;
  s.gamma = uav_vel.gamma;
  s.v_t = v_t;
  s.alpha_t = alpha_t;
  s.v_t_dot = rates.v_t_dot;
  s.alpha_t_dot = rates.alpha_t_dot;
  s.alpha_t_ddot = rates.alpha_t_ddot;
  return s;
}

VelocitySetpoint polar_from_velocity_ned(const Eigen::Vector3d& v, double fallback_heading_rad) noexcept {
  const double horizontal = std::hypot(v.x(), v.y());
  VelocitySetpoint p;
  p.v_p = v.norm();
  p.alpha_p = horizontal > 1e-6 ? std::atan2(v.y(), v.x()) : fallback_heading_rad;
  p.gamma = std::atan2(-v.z(), horizontal);
  return p;
}

}  // namespace landguide
