#include <lmg/vehicle/assert.hpp>
#include <lmg/vehicle/landing_radar.hpp>
#include <lmg/vehicle/rng.hpp>

#include <algorithm>
#include <cmath>

namespace lmg::vehicle {

namespace {

/// Solves B v = d for v where the rows of B are the beam directions (Cramer's rule).
Vec3 solveBeams(const std::array<Vec3, 3>& b, const std::array<double, 3>& d) {
    const double det = dot(b[0], cross(b[1], b[2]));
    LMGV_ASSERT(std::abs(det) > 1e-9, "velocity beams are coplanar", det);
    // Inverse of the row matrix: columns are (b1 x b2, b2 x b0, b0 x b1) / det.
    const Vec3 c0 = cross(b[1], b[2]), c1 = cross(b[2], b[0]), c2 = cross(b[0], b[1]);
    return (c0 * d[0] + c1 * d[1] + c2 * d[2]) / det;
}

std::int32_t roundToInt(double x) { return static_cast<std::int32_t>(std::lround(x)); }

/// What LandingRadar::rayToTerrain(site, p, u, maxDistance) returns, decided in closed form over
/// flat terrain (the site sphere) where the answer is certain, so that the discretes need no
/// ray march: `known` false leaves it to the march. The march approaches the first intersection
/// s* from below (it never passes it: each step is shorter than the height, which no path to
/// the sphere can beat) and stops within ~1e-3 / cos(incidence) m of it, so with a 1 m margin on
/// every comparison and incidences no shallower than acos(kMinCos) the closed form gives the
/// march's answer to each question asked of it.
struct FlatRay {
    bool known = false;
    bool hit = false;
    double s = 0; //!< first intersection [m] when hit
};
constexpr double kFlatMargin = 1.0; // m
constexpr double kMinCos = 0.05;

FlatRay flatRay(const Site& site, const Vec3& p, const Vec3& u) {
    FlatRay out;
    if (!site.terrain().points().empty())
        return out;
    const double R = site.config().radius;
    const double pp = dot(p, p);
    const double f0 = std::sqrt(pp) - R;
    if (f0 < kFlatMargin)
        return out; // on or near the surface: the march's own first steps decide
    const double b = dot(p, u);
    if (b >= 0) {
        // Going away from the centre: the height only grows, the march runs out (nullopt).
        out.known = true;
        return out;
    }
    const double d2 = pp - b * b; // squared distance of the line from the centre
    if (d2 > (R + kFlatMargin) * (R + kFlatMargin)) {
        out.known = true; // passes more than a metre above the sphere: never within 1 mm
        return out;
    }
    const double disc = b * b - (pp - R * R);
    if (disc <= 0 || std::sqrt(disc) < kMinCos * R)
        return out; // grazing
    out.known = true;
    out.hit = true;
    out.s = -b - std::sqrt(disc);
    return out;
}

/// The ray's answer to "has a value within maxDistance": 1 yes, 0 no, -1 not certain.
int flatReaches(const FlatRay& r, double maxDistance) {
    if (!r.known)
        return -1;
    if (!r.hit || r.s > maxDistance + kFlatMargin)
        return 0;
    return r.s < maxDistance - kFlatMargin ? 1 : -1;
}

} // namespace

void LandingRadar::commandPosition(int position, Mct now) {
    LMGV_ASSERT(position == 1 || position == 2, position);
    if (position == commanded_)
        return;
    const std::optional<int> at = this->position(now);
    from_ = at.value_or(commanded_);
    commanded_ = position;
    arrival_ = now + cfg_.repositionTime;
}

std::optional<int> LandingRadar::position(Mct now) const {
    if (now < arrival_)
        return std::nullopt;
    return commanded_;
}

Mat3 LandingRadar::antennaToBody(const AntennaPosition& p) {
    // Luminary099 SERVICER SETPOS: LRALPHA -> CDUSPOT+4 (X), LRBETA -> CDUSPOT (Y), 0 -> Z, then
    // TRG*SMNB with the antenna vector in place of the SM vector.
    return frameRotationX(p.alpha) * frameRotationZ(0.0) * frameRotationY(p.beta);
}

std::optional<double> LandingRadar::rayToTerrain(const Site& site, const Vec3& p, const Vec3& u,
                                                 double maxDistance) {
    // f(s) = height of p + s u above the terrain. |df/ds| <= |u_radial| + slope |u_along| <=
    // sqrt(1 + slope^2); a 5 % margin covers the track's curvature and the crossrange offset.
    const double lipschitz =
        1.05 * std::sqrt(1.0 + site.terrain().maxSlope() * site.terrain().maxSlope());
    constexpr double kTolerance = 1e-3; // m
    constexpr int kMaxSteps = 20000;
    double s = 0.0;
    double f = site.heightAboveTerrain(p);
    if (f <= 0.0)
        return 0.0;
    for (int i = 0; i < kMaxSteps; ++i) {
        if (f < kTolerance)
            return s;
        s += f / lipschitz;
        if (s > maxDistance)
            return std::nullopt;
        f = site.heightAboveTerrain(p + u * s);
        if (f <= 0.0)
            return s; // cannot happen with a true Lipschitz bound; kept as a guard
    }
    return std::nullopt; // grazing ray that never closes in
}

RadarReading LandingRadar::sampleDiscretes(Mct now, const Site& site, const RadarGeometry& g) {
    // sample()'s conditions, computed the same way and in the same order, without what only the
    // data words need.
    RadarReading out;
    const Aim a = aim(now, g, out);
    const std::optional<int>& pos = a.pos;
    const Mat3& mfAnt = a.mfAnt;
    const Vec3& origin = a.origin;
    auto steepEnough = [&](const Vec3& beam_MF) { return a.steepEnough(beam_MF, cfg_.maxIncidence); };
    const Vec3 hBeam = mfAnt * cfg_.altitudeBeam;
    // Over flat terrain the closed form (flatRay) answers the questions asked here whenever it
    // is certain of the march's answer; otherwise the march, as sample() does.
    bool hasRange = false;
    const FlatRay hRay = flatRay(site, origin, hBeam);
    const int hReach = flatReaches(hRay, cfg_.maxRange);
    const bool lowKnown = hReach == 0 ||
                          (hReach == 1 && std::abs(hRay.s - cfg_.lowScaleRange) > kFlatMargin);
    if (lowKnown) {
        hasRange = hReach == 1;
        out.lowScale = hasRange && hRay.s < cfg_.lowScaleRange;
    } else {
        const std::optional<double> range = rayToTerrain(site, origin, hBeam, cfg_.maxRange);
        hasRange = range.has_value();
        out.lowScale = range.has_value() && *range < cfg_.lowScaleRange;
    }
    const bool rangeCond = powered_ && pos.has_value() && hasRange && steepEnough(hBeam);
    bool velCond = powered_ && pos.has_value() && norm(g.v_MF) <= cfg_.maxSpeed;
    for (int i = 0; i < 3 && velCond; ++i) {
        const Vec3 b = mfAnt * cfg_.velocityBeams[static_cast<std::size_t>(i)];
        const int reach = flatReaches(flatRay(site, origin, b), cfg_.maxVelocityRange);
        const bool has = reach >= 0 ? reach == 1
                                    : rayToTerrain(site, origin, b, cfg_.maxVelocityRange).has_value();
        velCond = has && steepEnough(b);
    }
    out.rangeDataGood = track(now, rangeCond, rangeCondSince_);
    out.velocityDataGood = track(now, velCond, velocityCondSince_);
    return out;
}

LandingRadar::Aim LandingRadar::aim(Mct now, const RadarGeometry& g, RadarReading& out) const {
    Aim a;
    out.powered = powered_;
    a.pos = position(now);
    out.inPosition1 = powered_ && a.pos == 1;
    out.inPosition2 = powered_ && a.pos == 2;
    a.nbAnt = nbAnt_[a.pos.value_or(commanded_) == 1 ? 0 : 1];
    a.mfAnt = g.C_MF_NB * a.nbAnt;
    a.origin = g.r_MF + g.C_MF_NB * cfg_.antennaOffset;
    a.upHere = unit(a.origin);
    return a;
}

bool LandingRadar::track(Mct now, bool cond, std::optional<Mct>& since) const {
    if (!cond) {
        since.reset();
        return false;
    }
    if (!since)
        since = now;
    return now - *since >= cfg_.acquisitionDelay;
}

RadarReading LandingRadar::sample(Mct now, const Site& site, const RadarGeometry& g) {
    RadarReading out;
    const Aim a = aim(now, g, out);
    const std::optional<int>& pos = a.pos;
    const Mat3& nbAnt = a.nbAnt;
    out.altitudeBeam_NB = nbAnt * cfg_.altitudeBeam;
    out.antennaAxes_NB = {nbAnt.column(0), nbAnt.column(1), nbAnt.column(2)};
    const Mat3& mfAnt = a.mfAnt;
    const Vec3& origin = a.origin;
    auto steepEnough = [&](const Vec3& beam_MF) { return a.steepEnough(beam_MF, cfg_.maxIncidence); };

    // Altimeter.
    const Vec3 hBeam = mfAnt * cfg_.altitudeBeam;
    const std::optional<double> range = rayToTerrain(site, origin, hBeam, cfg_.maxRange);
    const bool rangeCond = powered_ && pos.has_value() && range.has_value() && steepEnough(hBeam);
    const auto nowKey = static_cast<std::uint64_t>(now);
    if (range) {
        out.trueSlantRange = *range;
        const double sigma = cfg_.rangeNoise + cfg_.rangeNoiseFraction * *range;
        out.slantRange = *range + sigma * normalDeviate(cfg_.seed, nowKey, 0);
    }
    out.lowScale = range.has_value() && *range < cfg_.lowScaleRange;

    // Velocity beams.
    bool velCond = powered_ && pos.has_value() && norm(g.v_MF) <= cfg_.maxSpeed;
    std::array<double, 3> dTrue{}, dMeas{};
    for (int i = 0; i < 3; ++i) {
        const Vec3 b = mfAnt * cfg_.velocityBeams[static_cast<std::size_t>(i)];
        const std::optional<double> r = rayToTerrain(site, origin, b, cfg_.maxVelocityRange);
        velCond = velCond && r.has_value() && steepEnough(b);
        out.beamRange[static_cast<std::size_t>(i)] = r.value_or(0.0);
        const double d = dot(g.v_MF, b);
        const double sigma = cfg_.velocityNoise + cfg_.velocityNoiseFraction * std::abs(d);
        dTrue[static_cast<std::size_t>(i)] = d;
        dMeas[static_cast<std::size_t>(i)] =
            d + sigma * normalDeviate(cfg_.seed, nowKey, 1 + static_cast<std::uint64_t>(i));
    }
    out.beamVelocity = dMeas;
    out.trueVelocity = solveBeams(cfg_.velocityBeams, dTrue);
    out.velocity = solveBeams(cfg_.velocityBeams, dMeas);

    out.rangeDataGood = track(now, rangeCond, rangeCondSince_);
    out.velocityDataGood = track(now, velCond, velocityCondSince_);

    const double hBit = out.lowScale ? cfg_.altitudeBit : cfg_.altitudeBit * cfg_.highScaleRatio;
    out.altitudeBits = out.rangeDataGood ? roundToInt(out.slantRange / hBit) : 0;
    for (int i = 0; i < 3; ++i)
        out.velocityBits[static_cast<std::size_t>(i)] =
            out.velocityDataGood ? roundToInt(out.velocity[i] / cfg_.velocityBit[i]) : 0;
    return out;
}

} // namespace lmg::vehicle
