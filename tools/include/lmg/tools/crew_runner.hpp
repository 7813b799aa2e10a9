// The crew-script runner: executes a parsed crew::Script against a run. The simulation feeds it
// what the crew can see or is told (an Observation at every centisecond boundary, and RunEvents
// as they happen); the runner decides what the crew does and hands the resulting inputs, one
// device action at a time and stamped with their centisecond, to an ActionSink that the
// coupling applies to the machine and the vehicle. docs/crew-scripts.md "Execution" is the
// reference for the timing and ordering rules.
//
// The runner is a pure state machine on the centisecond clock: it never reads a wall clock, and
// the same script, observations and events always give the same input stream.
#pragma once

#include <lmg/tools/commander.hpp>
#include <lmg/tools/coupling.hpp>
#include <lmg/tools/crew_script.hpp>

#include <lmg/agc/dsky.hpp>
#include <lmg/fixedpoint/assert.hpp>
#include <lmg/vehicle/crew.hpp>
#include <lmg/vehicle/propulsion.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lmg::tools::crew {

class Recorder;

// ---- the inputs the runner produces
// --------------------------------------------------------------

/// An LPD click, named by where it moves the designated site (FORWARD = farther downrange,
/// LEFT = to the left), not by the stick: the coupling's LpdDirection, whose lpdClick() gives
/// the ACA axis and sign (Luminary099 COUNT'EM; docs/coupling.md "LPD directions").
using lmg::tools::LpdDirection;

/// How long the runner holds each control, and how long a device stays busy after it. A device
/// (the DSKY keyboard incl. PRO, the ACA for LPD clicks, the ROD switch) takes one input at a
/// time: an input waits until the device is free again (first come, first served).
struct InputTiming {
    Cs keySlot = 25; //!< a DSKY key (channel 15, KEYRUPT1): the next key no sooner than this
    Cs proHold = 20; //!< PRO held (channel 32 bit 14): > one 120 ms T4RUPT sample period
    Cs proSlot = 40; //!< PRO press to the next key: the release must be sampled too
    Cs lpdHold = 15; //!< an LPD click: REDESMON's first look is 50 ms after RUPT10, then 70 ms
    Cs lpdSlot = kMinClickSpacing; //!< click to click: the release is counted and RUPT10 re-armed
    Cs rodHold = 20; //!< a ROD click (channel 16 bits 6/7, KEYRUPT2); vehicle RodSwitchConfig
    Cs rodSlot = kMinClickSpacing; //!< click to click: DESCBITS re-arms on the release
    /// The time a KEY sequence occupies the keyboard (the sum of its keys' slots).
    Cs keysTime(const std::vector<Key>& keys) const;
};

/// One input to the machine or the vehicle, at the centisecond boundary t.
struct CrewInput {
    enum class Kind : std::uint8_t {
        Key,        //!< a DSKY key: keyCode into channel 15 with KEYRUPT1
        ProPress,   //!< PRO pressed: channel 32 bit 14 to 0
        ProRelease, //!< PRO released
        LpdClick,   //!< hand controller out of detent for `hold` cs in `lpd`'s direction (lpdClick)
        AcaRate,    //!< hand controller held for a rate of rateDegS about `axis` for `hold` cs
        RodClick,   //!< ROD switch held `rod` for `hold` cs
        Mode,       //!< PGNCS mode control switch to `mode`
        Throttle    //!< throttle auto/manual switch to `throttle`
    };
    Cs t = 0;
    Kind kind = Kind::Key;
    std::uint16_t keyCode = 0;                                    //!< Key: agc::dsky key code
    LpdDirection lpd = LpdDirection::Forward;                     //!< LpdClick
    vehicle::RodDirection rod = vehicle::RodDirection::Up;        //!< RodClick (Up: slower descent)
    vehicle::AcaAxis axis = vehicle::AcaAxis::Pitch;              //!< AcaRate
    double rateDegS = 0;                                          //!< AcaRate (signs as crew.hpp)
    Cs hold = 0;                                                  //!< LpdClick, RodClick, AcaRate
    vehicle::PgncsMode mode = vehicle::PgncsMode::Auto;           //!< Mode
    vehicle::ThrottleMode throttle = vehicle::ThrottleMode::Auto; //!< Throttle
    friend bool operator==(const CrewInput&, const CrewInput&) = default;
};
/// One line of text: "T+12.25 KEY 21 (VERB)", "T+40.00 LPD FORWARD hold 15 cs", ...
std::string describe(const CrewInput& in);
/// The agc::dsky key code of a crew key (PRO has none: it is a channel 32 bit).
std::uint16_t keyCode(Key k);

/// Receives the inputs, in order, at the boundary of their centisecond.
class ActionSink {
  public:
    virtual ~ActionSink() = default;
    virtual void apply(const CrewInput& in) = 0;
};

/// Keeps every input (tests, the record/replay identity check).
class InputLog final : public ActionSink {
  public:
    void apply(const CrewInput& in) override { inputs.push_back(in); }
    std::vector<CrewInput> inputs;
};

// ---- what the runner is told -----------------------------------------------------------------

/// Something that happened in the run, at the centisecond it happened in (TIME1 then).
struct RunEvent {
    enum class Kind : std::uint8_t {
        Program,      //!< the major mode changed to `program` (MODREG)
        Ignition,     //!< the descent engine lit
        ThrottleUp,   //!< throttle to the fixed throttle position
        ThrottleDown, //!< throttle recovery (back to the throttleable range)
        Contact,      //!< the lunar contact light
        Touchdown,    //!< the vehicle is down (landed or crashed)
        Alarm,        //!< a program alarm, `alarm` is its code
        Restart       //!< a software or hardware restart
    };
    Cs t = 0;
    Kind kind = Kind::Program;
    int program = 0;         //!< Program: the new major mode (63, 64, ...)
    std::uint16_t alarm = 0; //!< Alarm: the code's value (01202 for the "1202" alarm)
    friend bool operator==(const RunEvent&, const RunEvent&) = default;
};
/// "PROGRAM", "IGNITION", "THROTTLE_UP", "THROTTLE_DOWN", "CONTACT", "TOUCHDOWN", "ALARM",
/// "RESTART".
std::string_view runEventName(RunEvent::Kind k);
/// An alarm code as scripts and people write it (1202, the octal digits read as decimal) to its
/// value (01202); -1 if a digit is not octal.
int alarmValue(int written);
/// The code's octal digits as written ("1202" for 01202).
std::string alarmText(std::uint16_t value);

/// What the crew sees at one centisecond boundary.
struct Observation {
    Cs t = 0;                        //!< mission time (cs since the start of the run)
    agc::dsky::DisplayState display; //!< the decoded DSKY (Decoder::state()), incl. flashing
    double altitudeFt = 0;           //!< altitude above the terrain below the LM (truth)
    /// Horizontal speed over the surface (truth): what the cross-pointers show the crew.
    double horizontalSpeedFps = 0;
    double lateralVelocityFps = 0; //!< its lateral part, + right (truth)
    double forwardVelocityFps = 0; //!< its part along the approach direction (truth)
    /// The designated site from the LM, horizontal, along the approach direction and to the
    /// right [ft] (what the commander sees through the window; for HOVER).
    double siteAheadFt = 0, siteRightFt = 0;
    double altitudeRateFps = 0; //!< + up (truth): the altitude-rate tape
    double pitchDeg = 0; //!< Table 1 pitch (+ thrust axis tilted back), the FDAI
    double bankDeg = 0;  //!< Table 1 bank (+ thrust axis tilted right)
    /// When the runner's commanderSite() is set: the unit line of sight from the LM to that site
    /// in LM body axes (X along the thrust axis, Y right, Z forward), from vehicle truth.
    std::optional<Vec3> commanderLos_B;
    /// False when the vehicle fields above (altitude .. bank) were not filled in because
    /// Runner::needsVehicle() said the step does not read them; altitudeLowerBoundFt then bounds
    /// the altitude from below.
    bool vehicle = true;
    double altitudeLowerBoundFt = 0;
};

/// True when the display's R1 matches a trigger's R1= pattern (crew_script.hpp).
bool r1Matches(const agc::dsky::DisplayState& d, const std::string& pattern);
/// The displayed verb or noun as a number, or -1 when the two digits are not both shown.
int displayedNumber(const std::array<char, 2>& digits);

// ---- the runner --------------------------------------------------------------------------------

class Runner {
  public:
    /// `sink` and `recorder` are not owned. Every action that fires is given to the recorder.
    Runner(ActionSink& sink, const Script& script, Recorder* recorder = nullptr,
           InputTiming timing = {});

    /// An event that happened in centisecond e.t; it is seen at the next step (e.t must not be
    /// later than that step's time).
    void notify(const RunEvent& e);
    /// One centisecond boundary: the steps must come at consecutive centiseconds. Fires what is
    /// due at obs.t and gives the sink every input due at obs.t.
    void step(const Observation& obs);
    /// A person's input, made now: it fires at the next step, after that step's script lines.
    void act(const Action& a);
    /// Ends the script (the `--replay-until` hand-over): no script line fires any more, pending
    /// delayed firings are dropped, and a running commander is switched off by a COMMANDER OFF
    /// that fires (and is recorded) like a person's input. Inputs already queued still go out.
    void stopScript();
    bool scriptStopped() const { return stopped_; }

    /// Watches a condition (an At or When trigger, as parseUntil gives) without an action;
    /// returns its id.
    int watch(const Trigger& t);
    /// When the watch fired (the step's time), if it has.
    std::optional<Cs> watchFired(int id) const;

    /// The site the simulated commander steers to (the simulation fills commanderLos_B for it).
    std::optional<SiteOffset> commanderSite() const;
    /// Every decision the commander took (clicks issued or not).
    const std::vector<CommanderDecision>& commanderDecisions() const { return decisions_; }
    /// The LPD clicks the simulated commander has made (sent to the sink), over all his turns.
    int commanderClicks() const { return commanderClicks_; }
    /// The other LPD clicks made: the crew script's and a person's.
    int otherLpdClicks() const { return otherLpdClicks_; }

    /// Whether the next step reads the observation's vehicle fields, given a lower bound on the
    /// altitude [ft] (nullopt: none known): a HOVER pilot's look reads them, and so does an armed
    /// speed condition or an altitude condition the bound does not already decide as false.
    bool needsVehicle(const std::optional<double>& altitudeLowerBoundFt) const {
        if (hoverLooksNext())
            return true;
        const VehicleNeeds& needs = vehicleNeeds();
        if (needs.always)
            return true;
        // Some armed ALT < line the bound does not decide as false.
        return needs.altitude &&
               (!altitudeLowerBoundFt || *altitudeLowerBoundFt < needs.maxAltitudeFt);
    }
    /// Whether needsVehicle()'s answer depends on the altitude bound (an armed ALT < condition and
    /// nothing that needs the vehicle anyway); otherwise the bound need not be computed.
    bool readsAltitudeBound() const {
        if (hoverLooksNext())
            return false;
        const VehicleNeeds& needs = vehicleNeeds();
        return !needs.always && needs.altitude;
    }

    /// Whether the next step (at lastStep() + 1) would do nothing but move the clock, for an
    /// observation with display `d`, no vehicle fields (needsVehicle() false) and no event
    /// notified: every condition line already judged on this display or decided false by the
    /// altitude bound with its last value false, no firing and no input due, no commander and no
    /// HOVER look. The Driver then calls stepQuiet() instead of building the observation.
    bool quietStep(const agc::dsky::DisplayState& d) const {
        // The runner's part is kept until its state changes (a step, an event, a line added):
        // quiet steps change nothing but the clock.
        if (!quietValid_)
            refreshQuiet();
        return last_ + 1 < quietUntil_ && events_.empty() && displayUnchanged(d);
    }
    /// The step at t when quietStep() is true: the same state step() would leave.
    void stepQuiet(Cs t) {
        // What step() would leave: the same display, lines and condition values (the ALT lines
        // false again, the display lines skipped), nothing fired or served.
        LMG_ASSERT(t == last_ + 1, t, last_);
        last_ = t;
    }

    /// The last step's time (-1 before the first).
    Cs lastStep() const { return last_; }
    /// Nothing is pending: no delayed firing, no queued input (AT lines still to come and armed
    /// WHEN lines do not count).
    bool idle() const;
    const InputTiming& timing() const { return timing_; }

  private:
    enum class Origin : std::uint8_t { Script, Watch, Person };
    struct LineState {
        Line line;
        Origin origin = Origin::Script;
        bool armed = true;
        int occurrences = 0;
        bool lastCondition = false;
        std::optional<Cs> firedAt;
    };
    struct Firing {
        Cs due = 0;
        std::size_t index = 0;
        std::uint64_t seq = 0;
    };
    struct Queued {
        Cs requested = 0;
        std::uint64_t seq = 0;
        CrewInput input;
        bool commander = false;
    };
    struct Device {
        std::deque<Queued> queue;
        Cs freeAt = 0;
    };

    void occur(std::size_t index, Cs when);
    void schedule(std::size_t index, Cs due);
    void fire(std::size_t index, Cs t);
    void execute(const Action& a, Cs t);
    void enqueue(Device& d, Cs requested, const CrewInput& in, bool commander = false);
    void timed(Cs at, const CrewInput& in);
    void runCommander(const Observation& obs);
    void runHover(const Observation& obs);
    void dropCommanderClicks();
    bool displayUnchanged(const agc::dsky::DisplayState& d) const {
        // Every field, in one comparison: the characters, the lamp word and the flags fill the
        // struct without padding (34 bytes), and copies copy every byte.
        static_assert(sizeof(agc::dsky::DisplayState) == 24 + 2 + 8,
                      "DisplayState has padding or new fields: compare it field by field");
        return std::memcmp(&d, &lastDisplay_, sizeof d) == 0;
    }
    /// Works out quietUntil_ (quietStep()).
    void refreshQuiet() const;

    ActionSink& sink_;
    Recorder* recorder_;
    InputTiming timing_;
    std::vector<LineState> lines_;
    std::vector<std::size_t> watchIndex_;
    std::vector<RunEvent> events_;
    std::vector<Firing> firings_;
    Device keyboard_, stick_, rod_;
    std::vector<Queued> timed_;
    std::optional<Commander> commander_;
    bool hover_ = false;  //!< the P66 pilot flies (HOVER)
    Cs hoverNext_ = 0;    //!< his next look
    Cs hoverRodNext_ = 0; //!< his next ROD correction
    Cs commanderBusyUntil_ = 0;
    int commanderClicks_ = 0;
    int otherLpdClicks_ = 0;
    std::vector<CommanderDecision> decisions_;
    std::uint64_t seq_ = 0;
    Cs last_ = -1;
    bool stopped_ = false;
    /// The display the conditions were last judged on, and how many lines there were then.
    agc::dsky::DisplayState lastDisplay_;
    bool haveDisplay_ = false;
    std::size_t judgedLines_ = 0;
    /// Some armed ALT < line was true at the last step (a step with the bound would make it false).
    bool altitudeTrue_ = false;
    /// The condition lines (indices, ascending), for lines_[0, conditionScanned_).
    std::vector<std::size_t> conditionLines_;
    std::size_t conditionScanned_ = 0;
    /// Lines disarmed so far (a count: what needsVehicle's cache is keyed on, with the lines).
    std::uint64_t disarmed_ = 0;
    struct VehicleNeeds {
        std::size_t lines = static_cast<std::size_t>(-1);
        std::uint64_t disarmed = 0;
        bool always = false;   //!< an armed speed condition
        bool altitude = false; //!< an armed ALT < condition
        double maxAltitudeFt = -std::numeric_limits<double>::infinity();
    };
    mutable VehicleNeeds needs_;
    const VehicleNeeds& vehicleNeeds() const {
        // The armed lines' needs change only when a line is added or disarmed: judged again then.
        if (needs_.lines != lines_.size() || needs_.disarmed != disarmed_)
            rebuildNeeds();
        return needs_;
    }
    void rebuildNeeds() const;
    /// The HOVER pilot looks at the vehicle in the next step.
    bool hoverLooksNext() const {
        // runHover reads the vehicle only at its looks (every kHoverLook); the next step is at
        // last_ + 1.
        return hover_ && last_ + 1 >= hoverNext_;
    }
    /// quietStep(): the runner's own part holds for steps before quietUntil_ (0: not at all);
    /// valid until the runner's state changes.
    mutable bool quietValid_ = false;
    mutable Cs quietUntil_ = 0;
};

} // namespace lmg::tools::crew
