// openSession(): a mission's closed-loop run as a Session - the Simulation (machine, executive,
// coupling, vehicle) with the Lgc and the whole descent flight software (LandingSoftware: P63 ..
// P68 with SERVICER) in the run's arithmetic, the crew's inputs applied through SimulationSink,
// the DSKY read through agc::dsky::Decoder only. Everything the session reports is read from the
// simulation: the events from MODREG, the channels, the vehicle and the executive's trace; the
// telemetry from vehicle truth and the flight erasable at the end of each guidance pass.
#include <lmg/tools/crew_sink.hpp>
#include <lmg/tools/flight.hpp>
#include <lmg/tools/input_error.hpp>
#include <lmg/tools/run_setup.hpp>
#include <lmg/tools/session.hpp>
#include <lmg/tools/simulation.hpp>

#include <lmg/agc/channels.hpp>
#include <lmg/executive/trace.hpp>

#include <cmath>
#include <tuple>
#include <utility>
#include <iostream>
#include <numbers>

namespace lmg::tools {

namespace {

namespace fx = lmg::fixedpoint;
namespace pg = lmg::programs;
using vehicle::Vec3;

constexpr double kFt = 0.3048;
constexpr double kLb = 0.45359237;
constexpr double kRatedN = 46706.3; //!< 10,500 lbf
constexpr double kBitPerN = 0.0797959872; //!< BITPERF (THROTTLE's SCALEFAC)
constexpr double kDeg = 180.0 / std::numbers::pi;
/// The ATT HOLD rate at full ACA deflection (the DAP's rate-command scaling, 20 deg/s).
constexpr double kAcaFullScaleDegS = 20.0;
/// Thrust fractions that mark the throttle-up to the fixed throttle position and the throttle
/// recovery back into the throttleable range (with hysteresis between them).
constexpr double kThrottleUpFraction = 0.85, kThrottleDownFraction = 0.75;
/// A landed run ends this long after touchdown if P68 has not taken the program back to P00.
constexpr crew::Cs kAfterTouchdownCs = 120 * 100;

/// The executive's alarms and restarts for the session, and the --trace exec printer.
class ExecEvents final : public exec::TraceSink {
  public:
    void record(const exec::Event& e) override {
        if (e.kind == exec::EventKind::Alarm || e.kind == exec::EventKind::Restart) pending.push_back(e);
        if (printer) printer->record(e);
    }
    std::vector<exec::Event> pending;
    exec::TracePrinter* printer = nullptr;
};

template <class A>
class SimSession final : public Session {
  public:
    SimSession(const Mission& mission, std::ostream* trace, pg::PassObserver<A>* observer = nullptr)
        : setup_(buildRun(mission)), sim_(setup_), sink_(sim_, kAcaFullScaleDegS) {
        sim_.machine().addObserver(&dsky_);
        if (trace) {
            printer_ = std::make_unique<exec::TracePrinter>(*trace);
            execEvents_.printer = printer_.get();
        }
        sim_.executive().setTraceSink(&execEvents_);
        sim_.executive().setProfiling(true);
        (void)sim_.attachLgc(mission.program.version == "luminary099" ? pg::pinball::Luminary::L099
                                                                       : pg::pinball::Luminary::L116);
        ls_ = attachLandingSoftware<A>(sim_, mission.name);
        ls_->flight().setPassHook([this](const pg::FlightErasable<A>& e) { pass(e); });
        ls_->flight().setPassObserver(observer);
        site_ = {0, 0};
        program_ = ls_->erasable().modreg().toInt();
        lastDpsKg_ = sim_.world().state().dpsPropellant;
        lastMassKg_ = sim_.world().mass();
    }
    ~SimSession() override {
        sim_.executive().setTraceSink(nullptr);
        ls_.reset(); // before the simulation
    }

    crew::Cs now() const override { return missionCsAt(sim_.now()); }
    void advance() override {
        sim_.runUntil(mctOfMissionCs(now() + 1));
        observe();
    }
    bool ended() const override { return result_.has_value(); }
    const agc::dsky::DisplayState& display() const override { return dsky_.state(); }
    bool displayVersion(std::uint64_t& v) const override {
        v = dsky_.version();
        return true;
    }
    bool verbNounVisible() const override { return dsky_.verbNounVisible(sim_.now()); }
    void takeEvents(std::vector<crew::RunEvent>& out) override {
        if (events_.empty()) // most centiseconds
            return;
        out.insert(out.end(), events_.begin(), events_.end());
        events_.clear();
    }
    crew::Vec3 lineOfSight_B(const crew::SiteOffset& s) const override {
        const auto& w = sim_.world();
        const Vec3 target = siteFixed(s.downrangeFt * kFt, s.crossrangeFt * kFt);
        const Vec3 los = vehicle::unit(target - w.position_MF());
        const vehicle::Mat3 b = w.bodyToFixed();
        return {dot(los, b.column(0)), dot(los, b.column(1)), dot(los, b.column(2))};
    }
    VehicleSnapshot snapshot() const override {
        const auto& w = sim_.world();
        const auto rel = w.siteRelative();
        VehicleSnapshot s;
        s.agcCs = static_cast<crew::Cs>(sim_.machine().clockCs());
        s.program = ls_->erasable().modreg().toInt();
        s.altitudeFt = w.altitudeAboveTerrain() / kFt;
        s.altitudeRateFps = rel.vUp / kFt;
        s.forwardVelocityFps = rel.vDownrange / kFt;
        s.lateralVelocityFps = rel.vCrossrange / kFt;
        s.siteDownrangeFt = site_[0];
        s.siteCrossrangeFt = site_[1];
        s.lmDownrangeFt = rel.downrange / kFt;
        s.lmCrossrangeFt = rel.crossrange / kFt;
        const auto [pitch, bank] = pitchBank();
        s.pitchDeg = pitch;
        s.bankDeg = bank;
        s.propellantLb = w.usablePropellant() / kLb;
        s.hoverTimeS = w.hoverTimeRemaining();
        s.throttlePct = w.state().dpsThrust / kRatedN * 100;
        s.mode = w.crew().mode;
        s.throttle = w.crew().throttle;
        s.result = result_;
        return s;
    }
    crew::Cs agcCs() const override { return static_cast<crew::Cs>(sim_.machine().clockCs()); }
    bool altitudeLowerBoundFt(double& ft) const override {
        // |r_MF| = |r_I| (a rotation), so the height above the highest terrain point, less a
        // metre for the rounding of the two norms, is below altitudeAboveTerrain().
        const auto& w = sim_.world();
        // A function of r_I alone, which changes at the vehicle's steps (every few
        // centiseconds): kept with the r_I it was computed from.
        const vehicle::Vec3& r = w.state().r_I;
        if (!(r.x == boundR_.x && r.y == boundR_.y && r.z == boundR_.z) || !boundValid_) {
            boundR_ = r;
            boundValid_ = true;
            boundFt_ = (vehicle::norm(r) - w.site().config().radius -
                        w.site().terrain().maxHeight() - 1.0) /
                       kFt;
        }
        ft = boundFt_;
        return true;
    }
    std::uint64_t guidancePasses() const override { return passes_; }
    void takeTelemetry(std::vector<TelemetryRow>& out) override {
        if (rows_.empty()) // a row a guidance pass
            return;
        out.insert(out.end(), rows_.begin(), rows_.end());
        rows_.clear();
    }
    std::optional<TouchdownSummary> touchdown() const override { return touchdown_; }
    RedesignationSummary redesignation() const override {
        const auto& log = ls_->descent().log();
        return {log.elevationClicks, log.azimuthClicks, site_[0], site_[1]};
    }
    void apply(const crew::CrewInput& in) override { sink_.apply(in); }
    agc::CycleStats cycleStats() const override { return sim_.machine().stats(); }
    std::map<std::string, agc::Mct, std::less<>> execProfile() const override { return sim_.executive().profile(); }

  private:
    /// The Moon-fixed point at (downrange, crossrange) metres from the original site on its
    /// sphere (the landing-site axes of the summary).
    Vec3 siteFixed(double downrange, double crossrange) const {
        const auto& site = sim_.world().site();
        vehicle::SiteRelativeState s;
        s.downrange = downrange;
        s.crossrange = crossrange;
        Vec3 r_I, v_I;
        const Mct t = sim_.now();
        site.toInertial(sim_.world().moon(), t, s, r_I, v_I);
        return sim_.world().moon().positionToFixed(r_I, t);
    }

    /// Table 1 pitch (+ the thrust axis tilted back, decelerating) and bank (+ tilted right), from
    /// the body X axis in the local horizontal axes at the LM (the site's downrange and crossrange).
    std::pair<double, double> pitchBank() const {
        const auto& w = sim_.world();
        const Vec3 up = vehicle::unit(w.position_MF());
        const auto& ax = w.site().axes();
        const Vec3 fwd = vehicle::unit(ax.downrange - dot(ax.downrange, up) * up);
        const Vec3 right = vehicle::unit(ax.crossrange - dot(ax.crossrange, up) * up);
        const Vec3 x = w.bodyToFixed().column(0);
        return {std::atan2(-dot(x, fwd), dot(x, up)) * kDeg, std::atan2(dot(x, right), dot(x, up)) * kDeg};
    }

    void event(crew::RunEvent::Kind k, int program = 0, std::uint16_t alarm = 0) {
        crew::RunEvent e;
        e.t = now();
        e.kind = k;
        e.program = program;
        e.alarm = alarm;
        events_.push_back(e);
    }

    void observe() {
        using K = crew::RunEvent::Kind;
        for (const exec::Event& x : execEvents_.pending) {
            if (x.kind == exec::EventKind::Alarm) event(K::Alarm, 0, static_cast<std::uint16_t>(x.value));
            else if (x.arg != 0) event(K::Restart); // software or hardware (not the fresh start)
        }
        execEvents_.pending.clear();
        const int mm = ls_->erasable().modreg().toInt();
        if (mm != program_) {
            if (program_ == 68 && mm == 0) p68Done_ = true;
            program_ = mm;
            event(K::Program, mm);
        }
        const auto& w = sim_.world();
        const bool engineOn = (sim_.machine().outputChannel(agc::chan::kDsalmout) & agc::ch11::kEngineOn) != 0;
        if (engineOn && !ignited_) {
            ignited_ = true;
            event(K::Ignition);
        }
        const double f = w.state().dpsThrust / kRatedN;
        if (!fixedThrottle_ && f > kThrottleUpFraction) {
            fixedThrottle_ = true;
            event(K::ThrottleUp);
        } else if (fixedThrottle_ && f < kThrottleDownFraction && w.phase() == vehicle::FlightPhase::Flying) {
            fixedThrottle_ = false;
            event(K::ThrottleDown);
        }
        // The vehicle may lead the machine by up to a step (CouplingConfig::vehicleLeads): its
        // contact and touchdown are seen once the run's time has reached them.
        const double tS = vehicle::toSeconds(static_cast<vehicle::Mct>(sim_.now()));
        if (w.contactLight() && !contact_ && (!w.contactTime() || *w.contactTime() <= tS)) {
            contact_ = true;
            event(K::Contact);
        }
        if (w.touchdown() && !touchdown_ && w.touchdown()->time <= tS) {
            const auto& td = *w.touchdown();
            event(K::Touchdown);
            TouchdownSummary s;
            s.timeS = td.time;
            s.verticalSpeedFps = td.verticalSpeed / kFt;
            s.horizontalSpeedFps = td.horizontalSpeed / kFt;
            s.downrangeFt = td.site.downrange / kFt;
            s.crossrangeFt = td.site.crossrange / kFt;
            s.missFt = std::hypot(s.downrangeFt - site_[0], s.crossrangeFt - site_[1]);
            s.propellantRemainingLb = td.usablePropellant / kLb;
            s.hoverTimeRemainingS = td.hoverTimeRemaining;
            touchdown_ = s;
            touchdownCs_ = now();
        }
        if (result_) return;
        if (w.phase() == vehicle::FlightPhase::Crashed && touchdown_) result_ = RunResult::Crashed;
        else if (w.phase() == vehicle::FlightPhase::Landed && touchdown_ && (p68Done_ || now() - touchdownCs_ >= kAfterTouchdownCs))
            result_ = RunResult::Landed;
        else if (w.phase() == vehicle::FlightPhase::Flying && ignited_ && w.usablePropellant() <= 0)
            result_ = RunResult::OutOfPropellant;
    }

    /// A guidance pass ended: the designated site (LAND on the surface at PIPTIME) and a telemetry
    /// row from the vehicle's truth and the pass's words.
    void pass(const pg::FlightErasable<A>& e) {
        ++passes_;
        const auto& w = sim_.world();
        const auto& ic = setup_.agc;
        // LAND (SM) at PIPTIME -> inertial (REFSMMAT^T) -> Moon-fixed at that time -> site axes.
        const auto land = e.guid.LAND.toPhysical();
        const Vec3 land_I = transpose(ic.refsmmat) * Vec3{land[0], land[1], land[2]};
        const double pipS = e.nav.pipTime.toPhysical() / 100.0 - ic.clockS;
        const Mct pipMct = vehicle::mctFromSeconds(std::max(0.0, pipS));
        // The site the crew sees designated: LAND where the AGC believes it, moved by the
        // navigation error (true minus navigated position, the navigated state carried from
        // PIPTIME to now at its velocity), since the LPD angle is computed from the navigated
        // state but looked along from the true one.
        const auto rNav = e.nav.r_SM.toPhysical();
        const auto vNav = e.nav.v_SM.toPhysical();
        // At the vehicle's time: it may lead the machine by up to a step (vehicleLeads).
        const double dtS = vehicle::toSeconds(w.now()) - pipS;
        const Vec3 rNav_I = transpose(ic.refsmmat) * (Vec3{rNav[0], rNav[1], rNav[2]} +
                                                       dtS * 100.0 * Vec3{vNav[0], vNav[1], vNav[2]});
        const Vec3 navError_MF = w.moon().positionToFixed(w.state().r_I - rNav_I, w.now());
        const Vec3 land_MF = w.moon().positionToFixed(land_I, pipMct) + navError_MF;
        const auto siteRel = w.site().relative(w.moon(), sim_.now(), w.moon().positionToInertial(land_MF, sim_.now()), Vec3{});
        if (e.modreg().toInt() >= 63 && e.modreg().toInt() <= 65) site_ = {siteRel.downrange / kFt, siteRel.crossrange / kFt};

        const auto rel = w.siteRelative();
        const Vec3 p = w.position_MF();
        const Vec3 up = vehicle::unit(p);
        const auto& ax = w.site().axes();
        const Vec3 fwd = vehicle::unit(ax.downrange - dot(ax.downrange, up) * up);
        const Vec3 right = vehicle::unit(ax.crossrange - dot(ax.crossrange, up) * up);
        const vehicle::Mat3 b = w.bodyToFixed();
        const Vec3 x = b.column(0), z = b.column(2);
        const Vec3 los = land_MF - p;
        const Vec3 ulos = vehicle::unit(los);
        TelemetryRow r;
        r.tS = static_cast<double>(now()) / 100.0;
        r.program = e.modreg().toInt();
        r.altitudeFt = w.altitudeAboveTerrain() / kFt;
        r.altitudeRateFps = rel.vUp / kFt;
        r.forwardVelocityFps = rel.vDownrange / kFt;
        r.lateralVelocityFps = rel.vCrossrange / kFt;
        r.rangeFt = vehicle::norm(los - dot(los, up) * up) / kFt;
        r.ttfS = e.guid.TTF8.toPhysical() * 8 / 100;
        r.lpdAngleDeg = r.program == 64 ? static_cast<double>(pg::intOf(e.guid.LOOKANGL)) : TelemetryRow::kNoValue;
        r.lookAngleDeg = std::acos(std::clamp(-dot(ulos, x), -1.0, 1.0)) * kDeg;
        r.depressionAngleDeg = std::asin(std::clamp(-dot(ulos, up), -1.0, 1.0)) * kDeg;
        std::tie(r.pitchDeg, r.bankDeg) = pitchBank();
        r.throttlePct = w.state().dpsThrust / kRatedN * 100;
        r.massKg = w.mass();
        r.siteDownrangeFt = site_[0];
        r.siteCrossrangeFt = site_[1];
        r.lmDownrangeFt = rel.downrange / kFt;
        r.lmCrossrangeFt = rel.crossrange / kFt;
        r.lmUpFt = rel.altitude / kFt;
        r.slantRangeFt = vehicle::norm(los) / kFt;
        r.headingDeg = std::atan2(-dot(z, right), dot(z, fwd)) * kDeg;
        r.thrustN = w.state().dpsThrust;
        r.commandedThrustN = e.thr.fc.toPhysical() / kBitPerN;
        r.lpdCommands = ls_->descent().log().redesmonClicks;
        // The characteristic velocity since the start of the run, the integral of F/m dt: the
        // DPS's mass flow is F/ve, so each pass adds ve dm / m for the DPS propellant used since
        // the last (the mass at the midpoint; zero until ignition).
        const double dpsKg = w.state().dpsPropellant, massKg = w.mass();
        deltaVMps_ += w.engine().exhaustVelocity() * (lastDpsKg_ - dpsKg) / (0.5 * (lastMassKg_ + massKg));
        lastDpsKg_ = dpsKg;
        lastMassKg_ = massKg;
        r.deltaVUsedFps = deltaVMps_ / kFt;
        rows_.push_back(r);
    }

    RunSetup setup_;
    Simulation sim_;
    SimulationSink sink_;
    agc::dsky::Decoder dsky_;
    ExecEvents execEvents_;
    std::unique_ptr<exec::TracePrinter> printer_;
    std::unique_ptr<pg::LandingSoftware<A>> ls_;
    std::vector<crew::RunEvent> events_;
    std::vector<TelemetryRow> rows_;
    std::uint64_t passes_ = 0;
    std::array<double, 2> site_{};
    double deltaVMps_ = 0, lastDpsKg_ = 0, lastMassKg_ = 0; //!< the telemetry's delta_v_used_fps
    int program_ = 0;
    bool ignited_ = false, fixedThrottle_ = false, contact_ = false, p68Done_ = false;
    std::optional<TouchdownSummary> touchdown_;
    crew::Cs touchdownCs_ = 0;
    std::optional<RunResult> result_;
    mutable vehicle::Vec3 boundR_{};  //!< altitudeLowerBoundFt's r_I
    mutable double boundFt_ = 0;      //!< and its answer
    mutable bool boundValid_ = false;
};

} // namespace

std::unique_ptr<Session> openSession(const Mission& mission, calc::Arith arith, std::ostream* trace) {
    if (arith == calc::Arith::Fixed) return std::make_unique<SimSession<fx::AgcArith>>(mission, trace);
    return std::make_unique<SimSession<fx::FloatArith>>(mission, trace);
}

std::unique_ptr<Session> openSession(const Mission& mission, calc::Arith arith) {
    return openSession(mission, arith, nullptr);
}

std::unique_ptr<Session> openSession(const Mission& mission, pg::PassObserver<fx::AgcArith>& observer) {
    return std::make_unique<SimSession<fx::AgcArith>>(mission, nullptr, &observer);
}

} // namespace lmg::tools
