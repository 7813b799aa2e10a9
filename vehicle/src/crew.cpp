#include <lmg/vehicle/assert.hpp>
#include <lmg/vehicle/crew.hpp>

#include <algorithm>
#include <cmath>

namespace lmg::vehicle {

void Aca::deflect(AcaAxis axis, double fraction, Mct now, Mct hold) {
    LMGV_ASSERT(hold >= 0 && std::abs(fraction) <= 1.0, fraction, hold);
    AxisState& a = axes_[index(axis)];
    a.deflection = fraction;
    a.release = now + hold;
    if (hold == 0)
        a.deflection = 0;
}

void Aca::click(AcaAxis axis, int sign, Mct now) {
    LMGV_ASSERT(sign == 1 || sign == -1, sign);
    deflect(axis, static_cast<double>(sign), now, cfg_.clickHold);
}

void Aca::commandRate(AcaAxis axis, double rateFraction, Mct now, Mct hold) {
    LMGV_ASSERT(std::abs(rateFraction) <= 1.0, rateFraction);
    if (rateFraction == 0) {
        deflect(axis, 0.0, now, 0);
        return;
    }
    const double d = cfg_.detentFraction + std::abs(rateFraction) * (1.0 - cfg_.detentFraction);
    deflect(axis, std::copysign(d, rateFraction), now, hold);
}

double Aca::rateFraction(AcaAxis axis) const {
    const double d = axes_[index(axis)].deflection;
    if (std::abs(d) <= cfg_.detentFraction)
        return 0.0;
    return std::copysign((std::abs(d) - cfg_.detentFraction) / (1.0 - cfg_.detentFraction), d);
}

void Aca::update(Mct now) {
    for (AxisState& a : axes_)
        if (a.deflection != 0 && now >= a.release)
            a.deflection = 0;
}

std::optional<Mct> Aca::nextTransition() const {
    // A plain flag and value (not an optional updated in the loop): this runs at every interval.
    bool any = false;
    Mct t = 0;
    for (const AxisState& a : axes_)
        if (a.deflection != 0) {
            t = any ? std::min(t, a.release) : a.release;
            any = true;
        }
    return any ? std::optional<Mct>(t) : std::nullopt;
}

bool Aca::outOfDetent(AcaAxis axis, int sign) const {
    const double d = axes_[index(axis)].deflection;
    return sign > 0 ? d > cfg_.detentFraction : d < -cfg_.detentFraction;
}

bool Aca::anyOutOfDetent() const {
    return std::any_of(axes_.begin(), axes_.end(), [&](const AxisState& a) {
        return std::abs(a.deflection) > cfg_.detentFraction;
    });
}

bool RodSwitch::click(RodDirection d, Mct now) {
    update(now);
    if (held_)
        return false;
    held_ = true;
    dir_ = d;
    release_ = now + cfg_.clickHold;
    (d == RodDirection::Up ? upClicks_ : downClicks_) += 1;
    return true;
}

void RodSwitch::update(Mct now) {
    if (held_ && now >= release_)
        held_ = false;
}

std::optional<Mct> RodSwitch::nextTransition() const {
    if (!held_)
        return std::nullopt;
    return release_;
}

std::optional<Mct> CrewControls::nextTransition() const {
    const std::optional<Mct> a = aca.nextTransition();
    if (!rod.held())
        return a;
    return a ? std::min(*a, rod.release()) : rod.release();
}


} // namespace lmg::vehicle
