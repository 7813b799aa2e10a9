#include <lmg/tools/simulation.hpp>

#include <lmg/fixedpoint/assert.hpp>

#include <algorithm>
#include <cmath>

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
/// T5RUPT / DAPIDLER), each pass taking `passMct` of the machine. As Luminary099's PAXIS does, only
/// its first part runs with interrupts inhibited: from PAXIS through the CDU reads and the desired
/// angles' update to PAXFILT's set-up of the JASK (about 160 MCT counted); PAXFILT then RESUMEs
/// "IN THE FORM OF A JASK, AT SUPERJOB" and the rest (the rate derivation, the P-axis and Q,R-axes
/// control, ENDJASK) runs with interrupts enabled before the interrupted job goes on. The DAP's
/// arithmetic is the coupling's stand-in (the vehicle's attitude-control model); only its machine
/// time is here.
constexpr Mct kPaxisInhibitedMct = 158;

void startDapLoad(exec::Executive& x, Mct passMct) {
    if (passMct == 0) return;
    constexpr fixedpoint::Word kTime5For100Ms(040000 - 10);
    x.setInterruptHandler(agc::Interrupt::T5, [passMct](exec::Executive& xx) {
        xx.machine().writeTimer(agc::Timer::Time5, kTime5For100Ms);
        const Mct first = std::min(passMct, kPaxisInhibitedMct);
        if (passMct > first) xx.jask(passMct - first);
        return first;
    });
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
    startDapLoad(exec_, coupling.dapPassMct);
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
    startDapLoad(exec_, setup.coupling.dapPassMct);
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
