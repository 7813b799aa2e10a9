// A scripted world for the crew-script runner tests: the display, the altitude and the events
// are set by the test as functions of time, and every input the runner gives is kept.
#pragma once

#include <lmg/tools/crew_recorder.hpp>
#include <lmg/tools/crew_runner.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lmg::tools::test {

inline agc::dsky::DisplayState blankDisplay() {
    agc::dsky::DisplayState d;
    for (auto& r : d.reg)
        r.fill(' ');
    return d;
}

/// A display showing PROG, VERB, NOUN and R1 (sign + 5 characters).
inline agc::dsky::DisplayState showing(const char* prog, const char* verb, const char* noun,
                                       const char* r1 = "      ", bool flash = false) {
    agc::dsky::DisplayState d = blankDisplay();
    d.prog = {prog[0], prog[1]};
    d.verb = {verb[0], verb[1]};
    d.noun = {noun[0], noun[1]};
    d.sign[0] = r1[0];
    for (int i = 0; i < 5; ++i)
        d.reg[0][static_cast<std::size_t>(i)] = r1[i + 1];
    d.verbNounFlash = flash;
    return d;
}

struct Harness {
    crew::InputLog log;
    crew::Recorder recorder;
    crew::Runner runner;
    agc::dsky::DisplayState display = blankDisplay();
    double altitudeFt = 50000;
    /// The rest of what the crew sees (cross-pointers, FDAI, the site out of the window).
    crew::Observation seen;
    std::optional<crew::Vec3> los;
    std::multimap<crew::Cs, crew::RunEvent> events; //!< delivered before the step after their time
    /// Called before each step with its time: the test's world.
    std::function<void(crew::Cs, Harness&)> world;
    crew::Cs t = -1;
    /// Step as the Driver does: a quiet step (Runner::quietStep) only moves the clock.
    bool quiet = false;
    int quietSteps = 0;

    explicit Harness(const std::string& script, crew::InputTiming timing = {})
        : recorder(timing), runner(log, crew::parse(script, "t.crew"), &recorder, timing) {}
    explicit Harness(const crew::Script& script, crew::InputTiming timing = {})
        : recorder(timing), runner(log, script, &recorder, timing) {}

    void event(crew::Cs at, crew::RunEvent::Kind k, int program = 0, std::uint16_t alarm = 0) {
        crew::RunEvent e;
        e.t = at;
        e.kind = k;
        e.program = program;
        e.alarm = alarm;
        events.emplace(at, e);
    }
    /// Steps up to and including `end`.
    void runTo(crew::Cs end) {
        while (t < end) {
            ++t;
            auto [b, e] = events.equal_range(t - 1);
            for (auto it = b; it != e; ++it)
                runner.notify(it->second);
            if (world)
                world(t, *this);
            if (quiet) {
                // The Driver's bound is below the altitude; 1 ft below here.
                const bool vehicle = runner.readsAltitudeBound()
                                         ? runner.needsVehicle(altitudeFt - 1.0)
                                         : runner.needsVehicle(std::nullopt);
                if (b == e && !vehicle && runner.quietStep(display)) {
                    runner.stepQuiet(t);
                    ++quietSteps;
                    continue;
                }
            }
            crew::Observation o = seen;
            o.t = t;
            o.display = display;
            o.altitudeFt = altitudeFt;
            if (runner.commanderSite())
                o.commanderLos_B = los;
            runner.step(o);
        }
    }
    std::vector<std::string> described() const {
        std::vector<std::string> out;
        for (const auto& in : log.inputs)
            out.push_back(crew::describe(in));
        return out;
    }
};

} // namespace lmg::tools::test
