// The footprint flown in-process (tools/include/lmg/tools/footprint_flight.hpp).
#include <lmg/tools/footprint_flight.hpp>

#include <lmg/tools/input_error.hpp>
#include <lmg/tools/objectives.hpp>
#include <lmg/tools/outputs.hpp>
#include <lmg/tools/session.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace lmg::tools {

namespace {

/// Mission time after which a case is given up (a Timeout outcome): an orbit start flies ten
/// minutes to PDI and about twelve more to touchdown; P68 ends the run at most 120 s after it.
constexpr crew::Cs kCaseLimitCs = 3 * 3600 * 100;

std::string num(double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

/// The mission's own crew script without its LPD clicks and commander: the undesignated landing
/// of an orbit start.
crew::Script undesignatedOrbitScript(const Mission& m) {
    crew::Script s;
    if (!m.crew.empty())
        s = crew::read(m.crew);
    crew::Script out;
    out.path = s.path;
    bool dropped = false;
    for (const crew::Line& l : s.lines) {
        const bool lpd = l.action.kind == crew::Action::Kind::Lpd ||
                         l.action.kind == crew::Action::Kind::Commander ||
                         l.action.kind == crew::Action::Kind::CommanderOff;
        // A THEN line is timed from the line before it: it goes with a removed line.
        const bool chained = l.trigger.kind == crew::Trigger::Kind::Then && dropped;
        dropped = lpd || chained;
        if (!dropped)
            out.lines.push_back(l);
    }
    return out;
}

struct Flight {
    RunResult result = RunResult::Timeout;
    std::vector<TelemetryRow> rows;
    std::optional<TouchdownSummary> touchdown;
};

Flight fly(const Mission& m, calc::Arith arith, const crew::Script& script) {
    Flight f;
    std::unique_ptr<Session> session = openSession(m, arith);
    Driver driver(*session, script);
    f.result = driveToEnd(*session, driver, kCaseLimitCs, f.rows);
    f.touchdown = session->touchdown();
    return f;
}

} // namespace

crew::Script footprintCrewScript(const Mission& m, double downrangeFt, double crossrangeFt) {
    const std::string site = " COMMANDER SITE " + num(downrangeFt) + " " + num(crossrangeFt) + "\n";
    const std::string name = "footprint site " + num(downrangeFt) + " " + num(crossrangeFt);
    if (m.start.kind == "approach")
        return crew::parse("WHEN FLASH V06N64 +1 PRO\n"
                           "AT T+" + num(kFootprintCommanderDelayS) + site +
                               "WHEN TOUCHDOWN +5 KEY V37E68E\n"
                               "WHEN FLASH V06N43 +3 PRO\n",
                           name);
    if (m.start.kind != "orbit")
        throw InputError(m.path + ": footprint: start.kind '" + m.start.kind +
                         "' is neither approach nor orbit");
    crew::Script s = undesignatedOrbitScript(m);
    const crew::Script add = crew::parse("WHEN P64 +" + num(kFootprintCommanderDelayS) + site, name);
    s.lines.insert(s.lines.end(), add.lines.begin(), add.lines.end());
    return s;
}

SiteOutcome flyFootprintCase(const Mission& m, calc::Arith arith, const FootprintCase& c,
                             const ObjectiveLimits& limits) {
    const Flight f = fly(m, arith, footprintCrewScript(m, c.downrangeFt, c.crossrangeFt));
    SiteOutcome o;
    o.downrangeFt = c.downrangeFt;
    o.crossrangeFt = c.crossrangeFt;
    o.landed = f.result == RunResult::Landed;
    if (f.touchdown)
        o.missFt = std::hypot(f.touchdown->downrangeFt - c.downrangeFt,
                              f.touchdown->crossrangeFt - c.crossrangeFt);
    const ObjectivesReport r = evaluateObjectives(f.rows, limits);
    for (const ObjectiveResult& x : r.results)
        if (x.verdict == Verdict::Fail)
            o.failed.push_back(x.id);
    o.objectivesMet = o.landed && r.passed();
    return o;
}

FlyCaseFn footprintFlight(const Mission& m, calc::Arith arith, const ObjectiveLimits& limits) {
    return [&m, arith, limits](const FootprintCase& c) { return flyFootprintCase(m, arith, c, limits); };
}

double footprintH0Ft(const Mission& m, calc::Arith arith) {
    if (m.start.kind == "approach")
        return m.start.altitudeFt;
    const Flight f = fly(m, arith, undesignatedOrbitScript(m));
    const ApproachPhase ap = findApproachPhase(f.rows);
    if (!ap.found)
        throw InputError(m.path + ": footprint: the undesignated landing never reached P64, so "
                                  "there is no approach-phase start altitude (give --h0-ft)");
    return f.rows[ap.startRow].altitudeFt;
}

double undesignatedDeltaVFps(const Mission& m, calc::Arith arith) {
    const Flight f = fly(m, arith, undesignatedOrbitScript(m));
    const ApproachPhase ap = findApproachPhase(f.rows);
    if (!ap.found || std::isnan(ap.deltaVUsedFps))
        throw InputError(m.path + ": objectives: the undesignated landing has no approach-phase "
                                  "terminus with a delta-v, so there is no reference");
    return ap.deltaVUsedFps;
}

} // namespace lmg::tools
