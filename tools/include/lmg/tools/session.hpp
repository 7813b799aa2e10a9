// The run as the front ends see it. `Session` is the narrow interface the integration implements
// with the real simulation (the machine, the flight programs, the coupling and the vehicle):
// advance the run one centisecond, take crew inputs (it is the runner's ActionSink), and show
// the decoded DSKY, the events and a snapshot of the vehicle. `Driver` runs a crew script (and a
// person's inputs) against any Session: it steps the Runner at every centisecond boundary with
// an Observation built from the session, so `lmguide run`, `lmguide dsky` and the tests share
// one execution of crew scripts.
#pragma once

#include <lmg/tools/calc.hpp>
#include <lmg/tools/cli_options.hpp>
#include <lmg/tools/crew_recorder.hpp>
#include <lmg/tools/crew_runner.hpp>
#include <lmg/tools/mission.hpp>
#include <lmg/tools/outputs.hpp>

#include <lmg/agc/dsky.hpp>
#include <lmg/agc/machine.hpp>
#include <lmg/vehicle/crew.hpp>
#include <lmg/vehicle/propulsion.hpp>

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lmg::fixedpoint {
struct AgcArith;
}
namespace lmg::programs {
template <class A>
class PassObserver;
}

namespace lmg::tools {

/// The vehicle and the run at one moment, for the DSKY front end's side panel.
struct VehicleSnapshot {
    crew::Cs agcCs = 0;            //!< the AGC clock (TIME2/TIME1) in centiseconds
    int program = 0;               //!< major mode
    double altitudeFt = 0;         //!< above the terrain below the LM (truth)
    double altitudeRateFps = 0;    //!< + up
    double forwardVelocityFps = 0; //!< horizontal, along the approach direction
    double lateralVelocityFps = 0; //!< horizontal, + right
    double siteDownrangeFt = 0;    //!< the designated (LPD) site, landing-site axes
    double siteCrossrangeFt = 0;
    double lmDownrangeFt = 0;  //!< the LM, landing-site axes (truth)
    double lmCrossrangeFt = 0;
    double pitchDeg = 0;       //!< Table 1 pitch (+ thrust axis tilted back)
    double bankDeg = 0;        //!< Table 1 bank (+ thrust axis tilted right)
    double propellantLb = 0; //!< DPS propellant remaining
    double hoverTimeS = 0;   //!< hover time left at the present mass
    double throttlePct = 0;  //!< thrust, percent of rated
    vehicle::PgncsMode mode = vehicle::PgncsMode::Auto;
    vehicle::ThrottleMode throttle = vehicle::ThrottleMode::Auto;
    std::optional<RunResult> result; //!< set once the run is over
};

class Session : public crew::ActionSink {
  public:
    /// Mission time: centiseconds since the start of the run (crew scripts' T+).
    virtual crew::Cs now() const = 0;
    /// Runs the simulation to the next centisecond boundary. Not called once ended().
    virtual void advance() = 0;
    /// The run is over (touchdown, crash, abort, out of propellant, time limit).
    virtual bool ended() const = 0;
    /// The DSKY as Decoder::state() holds it.
    virtual const agc::dsky::DisplayState& display() const = 0;
    /// A number that stays the same while display() does not change (false: the session keeps
    /// none, and every display is compared).
    virtual bool displayVersion(std::uint64_t& v) const {
        (void)v;
        return false;
    }
    /// The flashing VERB/NOUN digits are lit now (Decoder::verbNounVisible at the present MCT).
    virtual bool verbNounVisible() const = 0;
    /// Moves the events since the last call to `out` (appends, in order).
    virtual void takeEvents(std::vector<crew::RunEvent>& out) = 0;
    /// The unit line of sight from the LM to a site (landing-site axes) in LM body axes (X
    /// thrust, Y right, Z forward), from vehicle truth.
    virtual crew::Vec3 lineOfSight_B(const crew::SiteOffset& site) const = 0;
    virtual VehicleSnapshot snapshot() const = 0;
    /// snapshot().agcCs alone (cheaper for a session that can read the clock directly).
    virtual crew::Cs agcCs() const { return snapshot().agcCs; }
    /// A lower bound on snapshot().altitudeFt that costs much less than the snapshot, in `ft`;
    /// false if the session has none (the Driver then takes the snapshot whenever the runner may
    /// read the altitude). (An out parameter, not an optional: returned in registers, the
    /// optional is read back from the bytes just stored, a store-forwarding stall at every
    /// centisecond.)
    virtual bool altitudeLowerBoundFt(double& ft) const {
        (void)ft;
        return false;
    }
    /// Guidance passes completed so far (SERVICER passes that ran the guidance equations).
    virtual std::uint64_t guidancePasses() const = 0;
    /// Moves the telemetry rows of the guidance passes since the last call to `out` (appends).
    virtual void takeTelemetry(std::vector<TelemetryRow>& out) = 0;
    /// The touchdown, once the vehicle is down (landed or crashed).
    virtual std::optional<TouchdownSummary> touchdown() const = 0;
    /// The LPD clicks the flight program counted and the designated site now.
    virtual RedesignationSummary redesignation() const = 0;
    /// Where the AGC's cycles have gone since the start of the run (agc::Machine::stats(): the
    /// duty cycle is the fraction not spent in the idle job); zero for a session without a
    /// machine.
    virtual agc::CycleStats cycleStats() const { return {}; }
    /// The executive's per-routine machine cycles since the start of the run
    /// (exec::Executive::profile(), kept for every run); empty for a session without one.
    virtual std::map<std::string, agc::Mct, std::less<>> execProfile() const { return {}; }
};

/// The simulation of a mission, as a Session (tools/src/open_session.cpp): the Simulation with the
/// Lgc and programs::LandingSoftware in `arith` (tools::attachLandingSoftware), from the mission's
/// start: an orbit start before P63 (the crew keys V37E63E) or an approach start in P64. The run ends at a crash, when the usable propellant is gone in flight, or once
/// landed when P68's PRO has taken the program to P00 (at most 120 s after touchdown). With
/// `trace`, the executive's job and task events are printed to it (exec::TracePrinter). Throws
/// InputError for a mission that does not make a run.
std::unique_ptr<Session> openSession(const Mission& mission, calc::Arith arith, std::ostream* trace);
std::unique_ptr<Session> openSession(const Mission& mission, calc::Arith arith);
/// The same in fixed point with `observer` on every LUNLAND pass of the flight software (the
/// shadow comparison of `lmguide compare`); it must outlive the session.
std::unique_ptr<Session> openSession(const Mission& mission, programs::PassObserver<fixedpoint::AgcArith>& observer);

/// Runs crew inputs against a session, one centisecond at a time.
class Driver {
  public:
    /// The script (may be empty) starts with the run; every fired action goes to `recorder`.
    Driver(Session& session, const crew::Script& script, crew::Recorder* recorder = nullptr,
           crew::InputTiming timing = {});

    Session& session() { return session_; }
    crew::Runner& runner() { return runner_; }
    const crew::Runner& runner() const { return runner_; }

    /// Advances n centiseconds (stepping the runner at each boundary). False if the run ended.
    bool advance(crew::Cs n);
    /// Advances to the end of the next guidance pass, at most `limit` cs. False if the run ended.
    bool advanceToNextPass(crew::Cs limit = 1000);
    /// Advances until the watch fires or `limit` cs have passed. True if it fired.
    bool advanceUntil(int watchId, crew::Cs limit);
    /// A person's input, now (it fires at the next centisecond).
    void act(const crew::Action& a) { runner_.act(a); }

    /// Every event so far, in order.
    const std::vector<crew::RunEvent>& events() const { return events_; }
    /// The same as summary entries: the major mode then (for a PROGRAM event the new one) and
    /// the altitude at the boundary the event was seen at.
    const std::vector<SummaryEvent>& summaryEvents() const { return summaryEvents_; }
    /// The alarm codes in the order raised.
    std::vector<std::uint16_t> alarms() const;
    /// Feeds the transcript the display at every centisecond boundary from now on (not owned;
    /// nullptr: none).
    void setTranscript(Transcript* t) {
        transcript_ = t;
        transcriptSeen_ = false;
    }

  private:
    void observe();
    /// observe()'s full step (events, the snapshot, the observation, the runner's step), out of
    /// line so that the quiet centiseconds do not pay its frame.
    [[gnu::noinline]] void observeStep(const std::optional<double>& altBound, bool vehicle,
                                       bool versioned, std::uint64_t version);
    /// The transcript's look at the boundary: `d` as read before the runner's step, with the
    /// session's display version then (`versioned` false: none kept).
    void observeTranscript(crew::Cs t, crew::Cs agcCs, const agc::dsky::DisplayState& d,
                           bool versioned, std::uint64_t version);

    Session& session_;
    crew::Runner runner_;
    std::vector<crew::RunEvent> events_;
    std::vector<crew::RunEvent> fresh_;
    std::vector<SummaryEvent> summaryEvents_;
    int program_ = 0;
    Transcript* transcript_ = nullptr;
    /// The display version the transcript last saw (transcriptSeen_: it saw one with a version).
    bool transcriptSeen_ = false;
    std::uint64_t transcriptVersion_ = 0;
};

/// A session driven by `driver` one centisecond at a time until the run ends or `limitCs` of
/// mission time have passed, its telemetry rows appended to `rows` as they come; the run's
/// result (`timeout` if the limit stopped it). The loop of `lmguide compare`'s and `lmguide
/// footprint`'s flights.
RunResult driveToEnd(Session& session, Driver& driver, crew::Cs limitCs, std::vector<TelemetryRow>& rows);

/// The body of `lmguide run` on any Session: flies the crew script until the run ends, `until`
/// fires or `limitCs` of mission time have passed; prints the DSKY transcript to `out` as it
/// goes and the touchdown summary at the end; then writes the --transcript, --summary and
/// --telemetry files (atomically) the request names, and draws the --plots figures from the run's
/// telemetry and events (drawPlots; InputError if gnuplot fails). A run stopped by --until or the limit has
/// the result `timeout`. Returns the summary.
RunSummary flyRun(const RunRequest& request, Session& session, std::ostream& out,
                  crew::Cs limitCs = 3 * 3600 * 100);

} // namespace lmg::tools
