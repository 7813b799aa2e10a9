#include <lmg/vehicle/moon.hpp>

#include <cmath>

namespace lmg::vehicle {

Vec3 Moon::gravity(const Vec3& r) const {
    const double r2 = dot(r, r);
    const double rn = std::sqrt(r2);
    return r * (-cfg_.mu / (r2 * rn));
}

double Moon::rotationAngle(Mct t) const {
    return cfg_.rotationAngleAtEpoch + cfg_.rotationRate * toSeconds(t);
}

Mat3 Moon::fixedToInertial(Mct t) const {
    // The Moon-fixed frame is the inertial frame turned by +theta about Z, so
    // C_I_MF = transpose(frameRotationZ(theta)).
    return transpose(fixedFromInertial(t));
}

Mat3 Moon::fixedToInertialAt(double seconds) const {
    return transpose(frameRotationZ(rotationAngleAt(seconds)));
}

Vec3 Moon::positionToFixed(const Vec3& r_I, Mct t) const {
    return fixedFromInertial(t) * r_I;
}

Vec3 Moon::positionToInertial(const Vec3& r_MF, Mct t) const { return fixedToInertial(t) * r_MF; }

Vec3 Moon::velocityToFixed(const Vec3& r_I, const Vec3& v_I, Mct t) const {
    return fixedFromInertial(t) * (v_I - cross(spin(), r_I));
}

Vec3 Moon::velocityToInertial(const Vec3& r_MF, const Vec3& v_MF, Mct t) const {
    const Mat3 c = fixedToInertial(t);
    return c * v_MF + cross(spin(), c * r_MF);
}

} // namespace lmg::vehicle
