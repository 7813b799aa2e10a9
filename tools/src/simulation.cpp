#include <lmg/tools/simulation.hpp>

#include <lmg/fixedpoint/assert.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace lmg::tools {

namespace {

bool actionLater(const auto& a, const auto& b) {
    return a.at != b.at ? a.at > b.at : a.seq > b.seq;
}

std::uint32_t clockCs(double seconds) {
    LMG_ASSERT(seconds >= 0 && seconds < 2.6e6, seconds);
    return static_cast<std::uint32_t>(std::llround(seconds * 100.0));
}

/// The LM DAP's load: T5RUPT every 100 ms (TIME5 rewritten for 10 cs each pass, Luminary099
/// T5RUPT / DAPIDLER), each pass taking `passMct` of the machine along its usual, coasting path.
/// As Luminary099's PAXIS does, only its first part runs with interrupts inhibited: from PAXIS
/// through the CDU reads and the desired angles' update to PAXFILT's set-up of the JASK (about 160
/// MCT counted); PAXFILT then RESUMEs "IN THE FORM OF A JASK, AT SUPERJOB" and the rest (the rate
/// derivation, the P-axis and Q,R-axes control, ENDJASK) runs with interrupts enabled before the
/// interrupted job goes on. The DAP's arithmetic is the coupling's stand-in (the vehicle's
/// attitude-control model); only its machine time is here, with the jet firings the stand-in's
/// demand calls for (DapJets below).
constexpr Mct kPaxisInhibitedMct = 158;

/// Machine time of the DAP's jet-firing paths beyond the coasting path that passMct counts,
/// counted instruction by instruction in Luminary099 (fixedpoint/basic.hpp's times):
/// - TJETLAW (TJET_LAW.agc): the coasting path (zone 4, COASTTJ) is 156; a firing in zone 5 with
///   FORMULA1 and CHKMINTJ (or zone 1 with FORMULA3) about 214, +58; a FULLTIME firing (250 ms,
///   TJ over 150 ms) 201, +45.
/// - the P-axis jet selection (P-AXIS_RCS_AUTOPILOT.agc, HEADTJET's -FOURDEG test, PJETSLEC,
///   SELECTP, NO.PJETS, WRITEP): JETSOFF's 37 when coasting; a long firing to its BZMF QRAXIS
///   78, +41; a short one also loads T6FURTHA, IBNKCALLs JTLST (25; IBNKCALL's two bank switches
///   about 20 [E]) and ALTSYST, 158, +121.
/// - the U- or V-axis selection (Q,R-AXES_RCS_AUTOPILOT.agc, AFTERTJ, DOROTAT, SELCTSUB, WRITEU or
///   WRITEV, FEEDBACK, LOOPER): NOROTAT's 42 when coasting; a long firing 94, +52; a short one
///   (DOSKIP, NOTMIN, T6FURTHA and JTLST) 134, +92.
/// - T6RUPT, once for each short firing as the jets go off (T6-RUPT_PROGRAMS.agc: DOT6RUPT,
///   T6JOBCHK, T6JOB with the next list entry, GOCH56 and WRITEx): 56, with the RUPT sequence,
///   lead-in and RESUME the executive adds.
namespace jetcost {
constexpr Mct kTjetlawShort = 58, kTjetlawLong = 45;
constexpr Mct kPSelectShort = 121, kPSelectLong = 41;
constexpr Mct kUvSelectShort = 92, kUvSelectLong = 52;
constexpr Mct kT6rupt = 56;
} // namespace jetcost

/// The jet firings of the DAP, derived from what the attitude-control stand-in asks of the
/// vehicle. Each pass TJETLAW turns the phase-plane state of an axis into a jet time; here the
/// stand-in's commanded angular acceleration a (body axes) over the axis's control period T,
/// as a fraction of the jets' authority (the stand-in's maxAccel, the RCS torques over the
/// descent inertias), is the jet time the axis needs: a saturated demand is a FULLTIME firing
/// (the jets stay on to the next pass, no T6RUPT); a partial one adds n T to the axis's pending
/// jet time, fired once it reaches the minimum impulse, +TJMINT6 = 22 T6 counts (13.75 ms,
/// Luminary099 Q,R-AXES "TIMES LESS THAN 14 MSEC ARE TAKEN TO CALL FOR A SINGLE-JET MINIMUM
/// IMPULSE"; P-AXIS MINTIMES), and no longer than 150 ms (-150MS, DEC -240) in one pass, its jets
/// turned off by T6RUPT. So a tracked attitude that moves smoothly costs a minimum impulse now and
/// then, a maneuver (the yaw-around, P64's pitch-up) long firings pass after pass.
/// The P axis (body X) is controlled by the RCS on every pass; the U and V axes (the jet couples
/// at 45 degrees between Y and Z: a pure pitch or roll fires both) on the Q,R-axes' RCS passes,
/// every other pass (T = 200 ms), and only while the trim gimbal does not hold them: in AUTO,
/// TRYGTS uses the gimbal while the jets are off, and the RCS takes the Q,R axes when an error
/// leaves the powered-flight deadband, 1.0 deg (DAP_INTERFACE_SUBROUTINES PFLITEDB, POWERDB) [E:
/// the gimbal-to-RCS boundary of GTS itself is not read]; in ATT HOLD they are always the RCS's.
class DapJets {
  public:
    DapJets(exec::Executive& x, const vehicle::World& w, DapJetStats& stats) : x_(x), w_(w), stats_(stats) {}

    /// The extra MCT of this pass's firings; queues the T6RUPTs of the short ones.
    Mct pass() {
        const vehicle::Vec3 a = w_.attitudeDemand();
        const vehicle::Vec3 alpha = w_.config().attitude.maxAccel;
        const vehicle::Vec3 e = w_.attitudeErrorNow();
        Mct extra = 0;
        extra += axis(std::abs(a.x) / alpha.x, kPassS, pendingP_, jetcost::kPSelectShort, jetcost::kPSelectLong,
                      stats_.pShort, stats_.pLong);
        rcsPass_ = !rcsPass_;
        if (rcsPass_) {
            constexpr double kPowerDb = 1.0 * 3.14159265358979323846 / 180.0;
            // In ATT HOLD the Q,R axes are the RCS's always (CHEKSTIK: "NOT IN GTS WHEN IN ATT HOLD").
            const bool attHold = w_.crew().mode == vehicle::PgncsMode::AttHold;
            if (attHold || std::abs(e.y) > kPowerDb || std::abs(e.z) > kPowerDb) {
                const double nY = a.y / alpha.y, nZ = a.z / alpha.z;
                extra += axis(std::min(1.0, std::abs(nY + nZ)), 2 * kPassS, pendingU_, jetcost::kUvSelectShort,
                              jetcost::kUvSelectLong, stats_.uvShort, stats_.uvLong);
                extra += axis(std::min(1.0, std::abs(nY - nZ)), 2 * kPassS, pendingV_, jetcost::kUvSelectShort,
                              jetcost::kUvSelectLong, stats_.uvShort, stats_.uvLong);
            } else {
                pendingU_ = pendingV_ = 0; // the trim gimbal holds Q and R
            }
        }
        arm();
        return extra;
    }

    /// T6RUPT: the jets of the earliest short firing go off; TIME6 again for the next.
    Mct t6rupt() {
        if (!offAt_.empty()) offAt_.erase(offAt_.begin()); // the entry TIME6 was counting to
        ++stats_.t6rupts;
        arm();
        return jetcost::kT6rupt;
    }

  private:
    static constexpr double kPassS = 0.1;
    static constexpr double kMinImpulseS = 22 * 0.000625;  // +TJMINT6
    static constexpr double kShortMaxS = 240 * 0.000625;   // -150MS

    Mct axis(double n, double periodS, double& pending, Mct selectShort, Mct selectLong, std::uint64_t& shorts,
             std::uint64_t& longs) {
        if (n >= 0.999) { // the stand-in's law is at the jets' authority: FULLTIME
            pending = 0;
            ++longs;
            return jetcost::kTjetlawLong + selectLong;
        }
        pending += n * periodS;
        if (pending < kMinImpulseS) return 0;
        const double tj = std::min(pending, kShortMaxS);
        pending = 0;
        ++shorts;
        constexpr double kMctPerS =
            static_cast<double>(agc::kMctPerSecondNum) / static_cast<double>(agc::kMctPerSecondDen);
        offAt_.push_back(x_.machine().now() + static_cast<Mct>(std::llround(tj * kMctPerS)));
        std::sort(offAt_.begin(), offAt_.end());
        return jetcost::kTjetlawShort + selectShort;
    }

    /// JTLST / T6JOB: TIME6 counts to the next jet-off time at 1600 Hz.
    void arm() {
        agc::Machine& m = x_.machine();
        const Mct now = m.now();
        if (offAt_.empty()) return;
        // An entry already due (its T6RUPT pending, or TIME6 stopped by a restart) comes next.
        const Mct d = offAt_.front() > now ? offAt_.front() - now : 0;
        // Whole T6 counts of 0.625 ms, rounded up so that the T6RUPT comes at or after the time.
        const Mct per = agc::kMctPerSecondNum;
        const auto counts = static_cast<std::uint16_t>(std::clamp<Mct>((d * 3 * 1600 + per - 1) / per, 1, 240));
        m.writeTimer(agc::Timer::Time6, fixedpoint::Word(counts));
        m.orChannel(agc::chan::kChan13, agc::ch13::kEnableT6);
    }

    exec::Executive& x_;
    const vehicle::World& w_;
    DapJetStats& stats_;
    double pendingP_ = 0, pendingU_ = 0, pendingV_ = 0; //!< jet time asked for and not yet fired [s]
    bool rcsPass_ = false;
    std::vector<Mct> offAt_; //!< the T6 list (JTLST): when the short firings' jets go off
};

void startDapLoad(exec::Executive& x, Mct passMct, const vehicle::World& world, DapJetStats& stats) {
    if (passMct == 0) return;
    constexpr fixedpoint::Word kTime5For100Ms(040000 - 10);
    auto jets = std::make_shared<DapJets>(x, world, stats);
    x.setInterruptHandler(agc::Interrupt::T5, [passMct, jets](exec::Executive& xx) {
        xx.machine().writeTimer(agc::Timer::Time5, kTime5For100Ms);
        const Mct first = std::min(passMct, kPaxisInhibitedMct);
        const Mct firing = jets->pass();
        if (passMct + firing > first) xx.jask(passMct + firing - first);
        return first;
    });
    x.setInterruptHandler(agc::Interrupt::T6, [jets](exec::Executive&) { return jets->t6rupt(); });
    x.machine().writeTimer(agc::Timer::Time5, kTime5For100Ms);
}

/// DOWNRUPT's down-telemetry program (Luminary099 DODOWNTM): its machine time only, the words
/// themselves go nowhere.
void startDownlinkLoad(exec::Executive& x, const CouplingConfig& c) {
    if (c.downruptPeriod == 0 || c.downlinkMct == 0) return;
    const Mct cost = c.downlinkMct;
    x.setInterruptHandler(agc::Interrupt::Downrupt, [cost](exec::Executive&) { return cost; });
}

} // namespace

Simulation::Simulation(const vehicle::WorldConfig& world, const vehicle::InitialState& initial,
                       const CouplingConfig& coupling, double agcClockS)
    : worldConfig_(world), initial_(initial), exec_(machine_), world_(world, initial),
      coupling_(world_, machine_, coupling) {
    LMG_ASSERT(initial.time == 0, initial.time);
    exec_.freshStart();
    machine_.writeClock(clockCs(agcClockS));
    coupling_.start();
    startDapLoad(exec_, coupling.dapPassMct, world_, jetStats_);
    startDownlinkLoad(exec_, coupling);
}

Simulation::Simulation(const RunSetup& setup)
    : worldConfig_(setup.world), initial_(setup.initial), exec_(machine_),
      world_(setup.world, setup.initial), coupling_(world_, machine_, setup.coupling),
      agcInit_(setup.agc) {
    LMG_ASSERT(setup.initial.time == 0, setup.initial.time);
    exec_.freshStart();
    machine_.writeClock(clockCs(setup.agc.clockS));
    world_.radar().setPowered(setup.radarPowered);
    if (setup.agc.engineOn) {
        // The approach start: P64 is flying, the engine burns and the throttle electronics hold
        // the command that gives the starting thrust.
        const std::uint16_t ch11 = machine_.outputChannel(agc::chan::kDsalmout);
        machine_.writeChannel(
            agc::chan::kDsalmout,
            static_cast<std::uint16_t>((ch11 & ~agc::ch11::kEngineOff) | agc::ch11::kEngineOn));
        world_.engine().addThrottlePulses(setup.throttlePulses);
    }
    coupling_.start();
    startDapLoad(exec_, setup.coupling.dapPassMct, world_, jetStats_);
    startDownlinkLoad(exec_, setup.coupling);
}

programs::Lgc& Simulation::attachLgc(programs::pinball::Luminary version) {
    LMG_ASSERT(lgc_ == nullptr, "the flight software is attached once");
    lgc_ = std::make_unique<programs::Lgc>(exec_, version);
    return *lgc_;
}

void Simulation::at(Mct t, std::function<void(Simulation&)> action) {
    LMG_ASSERT(t >= now(), t, now());
    actions_.push_back({t, seq_++, std::move(action)});
    std::push_heap(actions_.begin(), actions_.end(),
                   [](const Action& a, const Action& b) { return actionLater(a, b); });
}

void Simulation::runDueActions() {
    auto later = [](const Action& a, const Action& b) { return actionLater(a, b); };
    while (!actions_.empty() && actions_.front().at <= now()) {
        std::pop_heap(actions_.begin(), actions_.end(), later);
        Action a = std::move(actions_.back());
        actions_.pop_back();
        a.fn(*this);
    }
}

void Simulation::runUntil(Mct t) {
    LMG_ASSERT(t >= now(), t, now());
    const Mct step = coupling_.config().step;
    for (;;) {
        if (!actions_.empty() && actions_.front().at <= now()) // most intervals have none due
            runDueActions();
        if (now() >= t)
            break;
        // Intervals end on the step grid from MCT 0, and where an action is due.
        // (The next grid point is kept: a divide by the step at every interval otherwise.)
        const Mct n = now();
        if (step != gridStep_ || !(n < gridNext_ && n + step >= gridNext_)) {
            gridStep_ = step;
            gridNext_ = (n / step + 1) * step;
        }
        Mct end = std::min(gridNext_, t);
        if (!actions_.empty())
            end = std::min(end, actions_.front().at);
        coupling_.advance(end);
        for (auto& h : hooks_)
            h(*this);
    }
}

} // namespace lmg::tools
