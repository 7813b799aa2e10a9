// The Moon: a spherical gravity field and a uniform rotation about its pole.
//
// Frames (docs/vehicle.md "Frames"):
//   I   inertial: Moon-centred, non-rotating; Z along the Moon's spin axis.
//   MF  Moon-fixed: Moon-centred, turning with the Moon; Z = the spin axis, X through latitude 0,
//       longitude 0. C_I_MF(t) = Rz(theta0 + omega t) (an active rotation about Z).
#pragma once

#include <lmg/vehicle/clock.hpp>
#include <lmg/vehicle/math.hpp>

namespace lmg::vehicle {

struct MoonConfig {
    /// GM [m^3/s^2]. Luminary099 CONTROLLED_CONSTANTS MUM = 4.9027780E8 m^3/cs^2.
    double mu = 4.902778e12;
    /// Rotation rate [rad/s]. Luminary099 CONTROLLED_CONSTANTS OMEGMOON = 2.66169947E-8 rad/cs.
    double rotationRate = 2.66169947e-6;
    /// Reference ("equatorial") radius [m]. Luminary099 CONTROLLED_CONSTANTS RSUBM / 504RM.
    /// Only a reference: the surface under the LM is the landing-site radius plus the terrain.
    double referenceRadius = 1738090.0;
    /// Angle of the Moon-fixed X axis from inertial X at MCT 0 [rad].
    double rotationAngleAtEpoch = 0.0;
};

class Moon {
  public:
    explicit Moon(const MoonConfig& cfg = {}) : cfg_(cfg) {}

    const MoonConfig& config() const { return cfg_; }

    /// Gravitational acceleration at r_I (spherical Moon) [m/s^2].
    Vec3 gravity(const Vec3& r) const;
    /// Rotation angle of the Moon-fixed frame at time t [rad].
    double rotationAngle(Mct t) const;
    /// C_I_MF at time t (Moon-fixed components to inertial components).
    Mat3 fixedToInertial(Mct t) const;
    /// The same at a time in seconds from MCT 0 (for instants inside a physics step).
    double rotationAngleAt(double seconds) const {
        return cfg_.rotationAngleAtEpoch + cfg_.rotationRate * seconds;
    }
    Mat3 fixedToInertialAt(double seconds) const;
    /// The spin vector in inertial (and Moon-fixed) components [rad/s].
    Vec3 spin() const { return {0.0, 0.0, cfg_.rotationRate}; }

    Vec3 positionToFixed(const Vec3& r_I, Mct t) const;
    Vec3 positionToInertial(const Vec3& r_MF, Mct t) const;
    /// Velocity relative to the rotating Moon, in Moon-fixed components.
    Vec3 velocityToFixed(const Vec3& r_I, const Vec3& v_I, Mct t) const;
    /// Inertial velocity of a point at r_MF moving at v_MF relative to the Moon.
    Vec3 velocityToInertial(const Vec3& r_MF, const Vec3& v_MF, Mct t) const;

  private:
    /// frameRotationZ(rotationAngle(t)) (C_MF_I), kept for the last t: the vehicle's step, its
    /// sensors and the radar ask for the same time several times over. A function of t alone,
    /// so the cached matrix is the one computed afresh. Not for a Moon shared between threads.
    const Mat3& fixedFromInertial(Mct t) const {
        if (!rotationValid_ || t != rotationT_) {
            rotationT_ = t;
            rotation_ = frameRotationZ(rotationAngle(t));
            rotationValid_ = true;
        }
        return rotation_;
    }

    MoonConfig cfg_;
    mutable Mct rotationT_ = 0;
    mutable Mat3 rotation_{};
    mutable bool rotationValid_ = false;
};

} // namespace lmg::vehicle
