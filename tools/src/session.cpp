// The Driver: a crew script against a Session. See session.hpp.
#include <lmg/tools/atomic_file.hpp>
#include <lmg/tools/plots.hpp>
#include <lmg/tools/session.hpp>

#include <cmath>
#include <ostream>

namespace lmg::tools {

Driver::Driver(Session& session, const crew::Script& script, crew::Recorder* recorder,
               crew::InputTiming timing)
    : session_(session), runner_(session, script, recorder, timing) {
    // The first boundary is the session's present time: AT T+0 lines fire there.
    observe();
}

void Driver::observeTranscript(crew::Cs t, crew::Cs agcCs, const agc::dsky::DisplayState& d,
                               bool versioned, std::uint64_t version) {
    // The same version as the transcript's last look: the same display, which that look
    // compared (the comparison is an equivalence): only a settled change can be written.
    if (versioned && transcriptSeen_ && version == transcriptVersion_) {
        transcript_->observeSame(t);
        return;
    }
    transcript_->observe(t, agcCs, d);
    transcriptSeen_ = versioned;
    transcriptVersion_ = version;
}

void Driver::observe() {
    fresh_.clear();
    session_.takeEvents(fresh_);
    // The vehicle snapshot only when something reads it: an event's summary entry (its
    // altitude), or the runner's conditions and pilots (Runner::needsVehicle, which an altitude
    // bound often answers without it).
    double boundFt = 0;
    const std::optional<double> altBound =
        fresh_.empty() && runner_.readsAltitudeBound() && session_.altitudeLowerBoundFt(boundFt)
            ? std::optional<double>(boundFt)
            : std::nullopt;
    const bool vehicle = !fresh_.empty() || runner_.needsVehicle(altBound);
    // Most centiseconds nothing can fire: only the runner's clock moves (Runner::quietStep).
    std::uint64_t version = 0;
    const bool versioned = session_.displayVersion(version);
    if (!vehicle && runner_.quietStep(session_.display())) {
        const crew::Cs t = session_.now();
        runner_.stepQuiet(t);
        if (transcript_) {
            if (versioned && transcriptSeen_ && version == transcriptVersion_)
                transcript_->observeSame(t); // no agcCs() needed
            else
                observeTranscript(t, session_.agcCs(), session_.display(), versioned, version);
        }
        return;
    }
    observeStep(altBound, vehicle, versioned, version);
}

void Driver::observeStep(const std::optional<double>& altBound, bool vehicle, bool versioned,
                         std::uint64_t version) {
    const VehicleSnapshot snap = vehicle ? session_.snapshot() : VehicleSnapshot{};
    for (const crew::RunEvent& e : fresh_) {
        runner_.notify(e);
        events_.push_back(e);
        summaryEvents_.push_back(summaryEvent(e, program_, snap.altitudeFt));
        if (e.kind == crew::RunEvent::Kind::Program)
            program_ = e.program;
    }
    crew::Observation obs;
    obs.t = session_.now();
    obs.display = session_.display();
    obs.altitudeFt = snap.altitudeFt;
    // Without the snapshot every vehicle field is the default 0 (and hypot(0, 0) is 0).
    obs.horizontalSpeedFps =
        vehicle ? std::hypot(snap.forwardVelocityFps, snap.lateralVelocityFps) : 0.0;
    obs.lateralVelocityFps = snap.lateralVelocityFps;
    obs.forwardVelocityFps = snap.forwardVelocityFps;
    obs.siteAheadFt = snap.siteDownrangeFt - snap.lmDownrangeFt;
    obs.siteRightFt = snap.siteCrossrangeFt - snap.lmCrossrangeFt;
    obs.altitudeRateFps = snap.altitudeRateFps;
    obs.pitchDeg = snap.pitchDeg;
    obs.bankDeg = snap.bankDeg;
    obs.vehicle = vehicle;
    obs.altitudeLowerBoundFt = altBound.value_or(0.0);
    if (std::optional<crew::SiteOffset> site = runner_.commanderSite())
        obs.commanderLos_B = session_.lineOfSight_B(*site);
    runner_.step(obs);
    if (transcript_)
        observeTranscript(obs.t, vehicle ? snap.agcCs : session_.agcCs(), obs.display, versioned,
                          version);
}

std::vector<std::uint16_t> Driver::alarms() const {
    std::vector<std::uint16_t> out;
    for (const crew::RunEvent& e : events_)
        if (e.kind == crew::RunEvent::Kind::Alarm)
            out.push_back(e.alarm);
    return out;
}

bool Driver::advance(crew::Cs n) {
    for (crew::Cs i = 0; i < n; ++i) {
        if (session_.ended())
            return false;
        session_.advance();
        observe();
    }
    return !session_.ended();
}

bool Driver::advanceToNextPass(crew::Cs limit) {
    const std::uint64_t start = session_.guidancePasses();
    for (crew::Cs i = 0; i < limit && session_.guidancePasses() == start; ++i)
        if (!advance(1))
            return false;
    return !session_.ended();
}

bool Driver::advanceUntil(int watchId, crew::Cs limit) {
    for (crew::Cs i = 0; i < limit && !runner_.watchFired(watchId); ++i)
        if (!advance(1))
            break;
    return runner_.watchFired(watchId).has_value();
}

RunResult driveToEnd(Session& session, Driver& driver, crew::Cs limitCs, std::vector<TelemetryRow>& rows) {
    const crew::Cs start = session.now();
    while (!session.ended() && session.now() - start < limitCs) {
        driver.advance(1);
        session.takeTelemetry(rows);
    }
    session.takeTelemetry(rows);
    const VehicleSnapshot snap = session.snapshot();
    return session.ended() && snap.result ? *snap.result : RunResult::Timeout;
}

RunSummary flyRun(const RunRequest& request, Session& session, std::ostream& out,
                  crew::Cs limitCs) {
    Driver driver(session, request.crew);
    Transcript transcript;
    driver.setTranscript(&transcript);
    TelemetryWriter telemetry;
    std::vector<TelemetryRow> rows, allRows;
    const bool plots = !request.plotsDir.empty();
    const std::optional<int> until =
        request.until ? std::optional<int>(driver.runner().watch(*request.until)) : std::nullopt;
    auto stopped = [&] { return until && driver.runner().watchFired(*until).has_value(); };
    auto drain = [&] {
        if (transcript.hasNewText()) // a line or two in a run of 130,000 centiseconds
            out << transcript.takeNewText();
        rows.clear();
        session.takeTelemetry(rows);
        if (!request.telemetryPath.empty()) // formatted only for the file that asks for it
            for (const TelemetryRow& r : rows)
                telemetry.add(r);
        if (plots)
            allRows.insert(allRows.end(), rows.begin(), rows.end());
    };
    const crew::Cs start = session.now();
    while (!session.ended() && !stopped() && session.now() - start < limitCs) {
        driver.advance(1);
        drain();
    }
    transcript.finish();
    drain();

    RunSummary s;
    s.mission = request.mission.name;
    s.arith = request.arith == calc::Arith::Fixed ? "fixed" : "float";
    const VehicleSnapshot snap = session.snapshot();
    s.result = session.ended() && snap.result ? *snap.result : RunResult::Timeout;
    s.touchdown = session.touchdown();
    s.events = driver.summaryEvents();
    s.redesignation = session.redesignation();
    s.redesignation.commanderClicks = driver.runner().commanderClicks();
    s.redesignation.scriptedClicks = driver.runner().otherLpdClicks();
    s.redesignation.referenceCommands = request.mission.referenceLpdCommands;
    s.alarms = driver.alarms();
    out << touchdownText(s);

    if (!request.transcriptPath.empty())
        writeFileAtomically(request.transcriptPath, transcript.text());
    if (!request.summaryPath.empty())
        writeFileAtomically(request.summaryPath, summaryJson(s));
    if (!request.telemetryPath.empty())
        telemetry.write(request.telemetryPath);
    if (plots) {
        const std::vector<std::string> images =
            drawPlots(plotInputsOfRun(s, std::move(allRows)), request.plotsDir);
        out << "figures: " << images.size() << " images in " << request.plotsDir << '\n';
    }
    return s;
}

} // namespace lmg::tools
