// The landing radar (LR): an altimeter beam and three Doppler velocity beams on an antenna that
// sits in one of two positions.
//
// Geometry, as the flight program assumes it (Luminary099 SERVICER SETPOS): the antenna frame
// ANT is carried to the navigation base by the same Y-Z-X frame rotations as the IMU gimbals, with
// LRBETA about Y, 0 about Z and LRALPHA about X: C_NB_ANT = Rx(alpha) Rz(0) Ry(beta). Position 1
// (braking phase) has LRALPHA 6 deg, LRBETA1 24 deg; position 2 (approach and landing) LRALPHA2
// 6 deg, LRBETA2 0 deg (luminary-descent section 7, L069-PAD and NASSP-GEN). The altimeter beam in
// antenna axes is HBEAMANT = (-.4687018041, 0, -.1741224271) (a half-unit vector, Luminary099
// CONTROLLED_CONSTANTS). The LR electronics combine the three beam Dopplers into the velocity
// components along the antenna axes X, Y and Z = X x Y, which is what the LGC reads
// (SERVICER SETPOS: VXBEAMNB, VYBEAMNB, VZBEAMNB).
//
// Slant range is found by marching along the altimeter beam to the terrain profile. All outputs
// are in physical units, with the raw bit scalings of the LGC's counters alongside: altitude
// 1.079 ft/bit (HSCAL; the high scale is 5 times coarser, SKALSKAL ".2 NOM"), velocity
// VX -0.644, VY 1.212, VZ 0.8668 ft/s per bit (VXSCAL, VYSCAL, VZSCAL). The coupling fills the
// radar counters from these and raises RADARUPT; vehicle/ knows no channel.
#pragma once

#include <lmg/vehicle/clock.hpp>
#include <lmg/vehicle/math.hpp>
#include <lmg/vehicle/site.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

namespace lmg::vehicle {

struct AntennaPosition {
    double alpha = 0; //!< LRALPHA: rotation about X [rad]
    double beta = 0;  //!< LRBETA: rotation about Y [rad]
};

struct LandingRadarConfig {
    AntennaPosition position1{0.10471975511965977, 0.41887902047863906}; //!< 6 deg, 24 deg
    AntennaPosition position2{0.10471975511965977, 0.0};                 //!< 6 deg, 0 deg
    /// Altimeter beam, antenna axes (unit(HBEAMANT), Luminary099 CONTROLLED_CONSTANTS).
    Vec3 altitudeBeam{-0.9374036082, 0.0, -0.3482448542};
    /// The three velocity beams, antenna axes: a Janus fore/aft pair in the antenna X-Z plane and
    /// a third beam to the side, each 20 deg from -X [representative geometry, not a listing
    /// fact: the LGC only sees the combined X/Y/Z components].
    std::array<Vec3, 3> velocityBeams{{{-0.9396926208, 0.0, 0.3420201433},
                                       {-0.9396926208, 0.0, -0.3420201433},
                                       {-0.9396926208, 0.3420201433, 0.0}}};
    /// Antenna position relative to the vehicle reference point, body axes [m].
    Vec3 antennaOffset{};
    /// Largest slant range the altimeter tracks [m]: 40,000 ft ("landing radar was sending good
    /// data at about 40,000 ft", Apollo 12, mission-data 4.3).
    double maxRange = 40000.0 * 0.3048;
    /// Largest slant range along each velocity beam for velocity data good [m].
    double maxVelocityRange = 40000.0 * 0.3048;
    /// Largest surface-relative speed the velocity tracker holds [m/s]. Set above the LGC's own
    /// 2,000 ft/s read gate (Luminary099 SERVICER 2KFT/SEC) so that the software gate governs.
    double maxSpeed = 2500.0 * 0.3048;
    /// Largest angle between a beam and the local vertical for the echo to be tracked [rad].
    double maxIncidence = 1.2217304763960306; // 70 deg
    /// Time a data-good condition must hold before the discrete comes on (tracker lock-on).
    Mct acquisitionDelay = mctFromSeconds(1.0);
    /// Time to move between positions. Apollo 11: P64 at 102:41:32, position 2 at 102:41:37
    /// (A11-TL), so about 5 s; the LGC allows 22 s before alarm 523 (Luminary099 HIGATJOB).
    Mct repositionTime = mctFromSeconds(5.0);
    /// Below this slant range the altimeter is in low scale [m] (Apollo 11 "LR to low scale" at
    /// 102:42:19, between the DSKY samples at 3,361 ft and 768 ft) [estimate].
    double lowScaleRange = 2500.0 * 0.3048;
    /// Altitude counter scaling in low scale [m/bit] (HSCAL "1.079 FT/BIT"), and high/low ratio.
    double altitudeBit = 1.079 * 0.3048;
    double highScaleRatio = 5.0;
    /// Velocity counter scalings VX, VY, VZ [m/s per bit] (VXSCAL, VYSCAL, VZSCAL).
    Vec3 velocityBit{-0.644 * 0.3048, 1.212 * 0.3048, 0.8668 * 0.3048};
    /// Altimeter noise, 1 sigma: constant [m] plus a fraction of the range.
    double rangeNoise = 0.5 * 0.3048;
    double rangeNoiseFraction = 0.002;
    /// Velocity noise per beam, 1 sigma: constant [m/s] plus a fraction of the beam velocity.
    double velocityNoise = 0.1 * 0.3048;
    double velocityNoiseFraction = 0.002;
    /// Seed of the radar's noise (docs/vehicle.md "Determinism").
    std::uint64_t seed = 0x4C52;
};

struct RadarReading {
    bool powered = false;
    bool inPosition1 = false;      //!< antenna at position 1 (and not moving)
    bool inPosition2 = false;      //!< antenna at position 2 (and not moving)
    bool rangeDataGood = false;    //!< altimeter tracking
    bool velocityDataGood = false; //!< all three velocity beams tracking
    bool lowScale = false;         //!< altimeter in low scale

    double slantRange = 0;                //!< measured, along the altimeter beam [m]
    double trueSlantRange = 0;            //!< noise-free [m]
    std::array<double, 3> beamVelocity{}; //!< measured Doppler velocity along each beam [m/s]
    std::array<double, 3> beamRange{};    //!< noise-free slant range along each beam [m]
    Vec3 velocity{};     //!< measured surface-relative velocity, antenna axes [m/s]
    Vec3 trueVelocity{}; //!< noise-free [m/s]

    /// Counter values: slant range in bits of the current scale; VX, VY, VZ in their bits.
    std::int32_t altitudeBits = 0;
    std::array<std::int32_t, 3> velocityBits{};

    /// The beams in navigation-base axes for the position in use (what SETPOS computes).
    Vec3 altitudeBeam_NB{};
    std::array<Vec3, 3> antennaAxes_NB{}; //!< antenna X, Y, Z in NB
};

/// The vehicle geometry the radar needs at an instant.
struct RadarGeometry {
    Vec3 r_MF;    //!< reference point, Moon-fixed [m]
    Vec3 v_MF;    //!< velocity relative to the surface, Moon-fixed [m/s]
    Mat3 C_MF_NB; //!< body axes to Moon-fixed
};

class LandingRadar {
  public:
    explicit LandingRadar(const LandingRadarConfig& cfg = {}) : cfg_(cfg) {}

    const LandingRadarConfig& config() const { return cfg_; }

    void setPowered(bool on) { powered_ = on; }
    bool powered() const { return powered_; }
    /// Commands the antenna to position 1 or 2 at time now; a change takes repositionTime.
    void commandPosition(int position, Mct now);
    /// The position reached (1 or 2) at time now, or nullopt while moving.
    std::optional<int> position(Mct now) const;

    /// C_NB_ANT for an antenna position.
    static Mat3 antennaToBody(const AntennaPosition& p);

    /// A reading at time now. Noise is keyed by (seed, now, beam), so the same instant always
    /// gives the same noise. The data-good discretes need their condition to have held for
    /// acquisitionDelay as seen by successive samples.
    RadarReading sample(Mct now, const Site& site, const RadarGeometry& g);
    /// The same sample with only its discretes filled in (powered, inPosition1/2, lowScale,
    /// rangeDataGood, velocityDataGood; the lock-on tracking advances exactly as sample()'s):
    /// no noise, no beam solution, and no velocity-beam rays once the velocity condition has
    /// failed. What the coupling sends on channel 33 between LR reads.
    RadarReading sampleDiscretes(Mct now, const Site& site, const RadarGeometry& g);

    /// Distance along the ray p + s u (Moon-fixed, u unit) to the terrain, or nullopt if it does
    /// not reach the terrain within maxDistance. Sphere tracing with the Lipschitz bound of the
    /// height above terrain, so thin features are not jumped over.
    static std::optional<double> rayToTerrain(const Site& site, const Vec3& p, const Vec3& u,
                                              double maxDistance);

  private:
    /// Where the beams start from, shared by sample() and sampleDiscretes(): the antenna's
    /// position (none while it moves), its axes in the body and Moon-fixed frames, the beams'
    /// origin and the local vertical there.
    struct Aim {
        std::optional<int> pos;
        Mat3 nbAnt, mfAnt;
        Vec3 origin, upHere;
        /// A beam within the maximum incidence from the local vertical.
        bool steepEnough(const Vec3& beam_MF, double maxIncidence) const {
            return -dot(beam_MF, upHere) >= std::cos(maxIncidence);
        }
    };
    /// The aim at `now`, and the reading's powered and in-position discretes into `out`.
    Aim aim(Mct now, const RadarGeometry& g, RadarReading& out) const;
    /// Lock-on: the condition must have held, sample to sample, for the acquisition delay.
    bool track(Mct now, bool cond, std::optional<Mct>& since) const;
    LandingRadarConfig cfg_;
    /// antennaToBody() of cfg_'s position 1 and 2, made at construction (the configuration does
    /// not change): aim() needs one at every sample.
    std::array<Mat3, 2> nbAnt_{antennaToBody(cfg_.position1), antennaToBody(cfg_.position2)};
    bool powered_ = true;
    int commanded_ = 1;
    int from_ = 1;
    Mct arrival_ = 0;
    std::optional<Mct> rangeCondSince_;
    std::optional<Mct> velocityCondSince_;
};

} // namespace lmg::vehicle
