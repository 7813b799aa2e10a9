// The crew's controls as pure state machines on the integer clock: the attitude controller
// assembly (ACA, the hand controller) with its detent, the rate-of-descent (ROD) switch, the
// PGNCS mode control switch and the throttle auto/manual switch with the manual throttle. The
// coupling maps their states to channel bits (ACA out-of-detent: channel 31; ROD: channel 16;
// mode: channel 31 bits 13/14; throttle: channel 30) and raises the interrupts; vehicle/ knows no
// channel.
#pragma once

#include <lmg/vehicle/clock.hpp>
#include <lmg/vehicle/propulsion.hpp>

#include <algorithm>
#include <array>
#include <optional>

namespace lmg::vehicle {

/// ACA axes. Signs follow the body axes: + pitch is a rotation about +Y, + roll about +Z,
/// + yaw about +X.
enum class AcaAxis { Pitch = 0, Roll = 1, Yaw = 2 };

struct AcaConfig {
    /// Deflection (fraction of full travel) beyond which the axis is out of detent [estimate:
    /// the ACA's detent switches close a few degrees into the stick's travel].
    double detentFraction = 0.10;
    /// How long one LPD "click" holds the stick out of detent [s] (long enough for the LGC's
    /// 50/70 ms REDESMON sampling to see it, Luminary099 LUNAR_LANDING_GUIDANCE_EQUATIONS).
    Mct clickHold = mctFromSeconds(0.25);
};

class Aca {
  public:
    explicit Aca(const AcaConfig& cfg = {}) : cfg_(cfg) {}

    const AcaConfig& config() const { return cfg_; }

    /// Holds an axis at a deflection (fraction, -1 ... 1) from now for hold MCT, then releases it
    /// to the detent. A new command on the axis replaces the old one.
    void deflect(AcaAxis axis, double fraction, Mct now, Mct hold);
    /// One redesignation click: full deflection in the direction of sign for clickHold.
    void click(AcaAxis axis, int sign, Mct now);
    /// Holds an axis at the deflection that commands the given fraction (-1 ... 1) of the ATT
    /// HOLD full-scale rate, for hold MCT. Any non-zero fraction is out of detent.
    void commandRate(AcaAxis axis, double rateFraction, Mct now, Mct hold);
    /// The fraction of the full-scale rate the axis commands: 0 in detent, then linear from the
    /// detent edge (0) to full travel (1).
    double rateFraction(AcaAxis axis) const;
    /// Releases all axes whose hold time has run out by now.
    void update(Mct now);
    /// The next time an axis returns to detent (for the physics to break its step there).
    std::optional<Mct> nextTransition() const;
    /// Some axis is deflected (nextTransition() has a value).
    bool anyDeflected() const {
        return std::any_of(axes_.begin(), axes_.end(),
                           [](const AxisState& a) { return a.deflection != 0; });
    }

    double deflection(AcaAxis axis) const { return axes_[index(axis)].deflection; }
    /// Out of detent in the direction of sign (+1 or -1).
    bool outOfDetent(AcaAxis axis, int sign) const;
    bool anyOutOfDetent() const;

  private:
    struct AxisState {
        double deflection = 0;
        Mct release = 0;
    };
    static std::size_t index(AcaAxis a) { return static_cast<std::size_t>(a); }
    AcaConfig cfg_;
    std::array<AxisState, 3> axes_{};
};

enum class RodDirection { Up, Down };

struct RodSwitchConfig {
    /// How long one momentary click holds the switch [s] [estimate].
    Mct clickHold = mctFromSeconds(0.2);
};

/// The momentary ROD switch: each click holds "+" (Up: slower descent) or "-" (Down) for
/// clickHold, then springs back.
class RodSwitch {
  public:
    explicit RodSwitch(const RodSwitchConfig& cfg = {}) : cfg_(cfg) {}

    /// One click at now. Returns false (and does nothing) while the switch is still held.
    bool click(RodDirection d, Mct now);
    void update(Mct now);
    std::optional<Mct> nextTransition() const;
    bool held() const { return held_; }
    /// The release time of the click held (meaningful while held()).
    Mct release() const { return release_; }
    bool upHeld() const { return held_ && dir_ == RodDirection::Up; }
    bool downHeld() const { return held_ && dir_ == RodDirection::Down; }
    /// Clicks made so far in each direction.
    int upClicks() const { return upClicks_; }
    int downClicks() const { return downClicks_; }

  private:
    RodSwitchConfig cfg_;
    bool held_ = false;
    RodDirection dir_ = RodDirection::Up;
    Mct release_ = 0;
    int upClicks_ = 0, downClicks_ = 0;
};

/// PGNCS mode control switch.
enum class PgncsMode { Auto, AttHold, Off };

struct CrewControls {
    Aca aca;
    RodSwitch rod;
    PgncsMode mode = PgncsMode::Auto;
    ThrottleMode throttle = ThrottleMode::Auto;
    /// Manual throttle (TTCA) setting, fraction of rated thrust; its low stop is 10 %.
    double manualThrottle = 0.10;

    void update(Mct now) {
        aca.update(now);
        rod.update(now);
    }
    std::optional<Mct> nextTransition() const;
    /// nextTransition().has_value(), without building it.
    bool transitionPending() const { return rod.held() || aca.anyDeflected(); }
};

} // namespace lmg::vehicle
