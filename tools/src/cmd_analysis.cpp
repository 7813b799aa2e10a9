// `lmguide objectives`, `lmguide plot` and `lmguide footprint`: the tools that work from what a
// run wrote (docs/analysis.md).
#include "commands.hpp"

#include <lmg/tools/atomic_file.hpp>
#include <lmg/tools/footprint.hpp>
#include <lmg/tools/footprint_flight.hpp>
#include <lmg/tools/mission.hpp>
#include <lmg/tools/parallel.hpp>
#include <lmg/tools/objectives.hpp>
#include <lmg/tools/plots.hpp>
#include <lmg/tools/run_files.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace lmg::tools {

namespace {

bool endsWith(const std::string& s, const std::string& e) {
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// The undesignated run's delta-v at its approach terminus, from its telemetry or its
/// `objectives --json` document.
double referenceDv(const std::string& path) {
    if (endsWith(path, ".json"))
        return referenceDvFromObjectivesJson(readTextFile(path), path);
    if (!endsWith(path, ".csv"))
        throw InputError("--reference " + path +
                         ": give the undesignated run's telemetry (.csv) or its `lmguide "
                         "objectives --json` output (.json)");
    const TelemetryTable t = readTelemetryCsv(path);
    requireColumns(t, {"delta_v_used_fps"}, "the characteristic velocity reference");
    const ApproachPhase ap = findApproachPhase(t.rows);
    if (!ap.found)
        throw InputError(path + ": no approach phase (no row with program 64) to take the "
                                "reference delta-v at");
    const std::size_t b = ap.terminusRow;
    if (std::isnan(t.rows[b].deltaVUsedFps))
        throw InputError::at(path, t.lines[b], t.fieldColumn(b, "delta_v_used_fps"),
                             "column 'delta_v_used_fps' is empty at the approach terminus");
    return t.rows[b].deltaVUsedFps;
}

struct ObjectivesOptions {
    std::string telemetry, reference, referenceMission;
    std::string arith = "fixed";
    double referenceDvFps = std::numeric_limits<double>::quiet_NaN();
    bool json = false;
    ObjectiveLimits limits;
    double dvLimitFps = std::numeric_limits<double>::quiet_NaN();
};

struct PlotOptions {
    std::string telemetry, summary, compare, footprint, out, title;
    double h0Ft = 0;
};

struct FootprintOptions {
    std::string outcomes, mission, plots, out;
    std::string arith = "fixed";
    unsigned threads = 0;
    double stepH0 = 0.25;
    double h0Ft = 0;
    bool json = false, quiet = false;
    ObjectiveLimits limits;
};

} // namespace

void addObjectivesCommand(CLI::App& app) {
    auto o = std::make_shared<ObjectivesOptions>();
    CLI::App* cmd = app.add_subcommand(
        "objectives", "Evaluate a run against Klumpp 1968's design objectives (items 1, 3-5)");
    cmd->footer(R"(Reads the run's --telemetry CSV (written by `lmguide run --telemetry FILE`)
and prints each objective with PASS, FAIL or INFO and the measured value. docs/analysis.md says
how each one is measured. Exit status: 0 if none failed, 1 if one did, 2 on an input error.
  lmguide objectives --telemetry run.csv
  lmguide objectives --telemetry redesignated.csv --reference undesignated.csv --json
  lmguide objectives --telemetry run.csv --reference-mission klumpp1968 --arith fixed)");
    cmd->add_option("--telemetry", o->telemetry, "the run's telemetry CSV")->required();
    cmd->add_option("--reference", o->reference,
                    "the undesignated run (telemetry .csv or objectives --json .json) for the "
                    "characteristic velocity");
    cmd->add_option("--reference-dv-fps", o->referenceDvFps,
                    "or the undesignated run's delta-v at its approach terminus, ft/s");
    cmd->add_option("--reference-mission", o->referenceMission,
                    "or fly the undesignated landing of this mission (built-in name or file) for "
                    "the reference");
    cmd->add_option("--arith", o->arith, "the arithmetic of the --reference-mission flight")
        ->check(CLI::IsMember({"fixed", "float"}))
        ->capture_default_str();
    cmd->add_option("--dv-limit-fps", o->dvLimitFps,
                    "judge objective 1: PASS if the excess over the reference is at most this");
    cmd->add_option("--hover-rod-fps", o->limits.hoverRodFps,
                    "a descent rate at most this is 'nominally 0 (hover)' (default 5)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--hover-speed-fps", o->limits.hoverFwdFps,
                    "a horizontal speed at most this is 'nominally 0' (default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--s-turn-tolerance-deg", o->limits.sTurnToleranceDeg,
                    "a track-heading reversal up to this is not an S turn (default 1)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--json", o->json, "print the result as JSON");
    cmd->callback([o]() {
        const int given = int(!o->reference.empty()) + int(!std::isnan(o->referenceDvFps)) +
                          int(!o->referenceMission.empty());
        if (given > 1)
            throw InputError("objectives: give one of --reference, --reference-dv-fps and "
                             "--reference-mission");
        std::optional<double> ref;
        if (!o->reference.empty())
            ref = referenceDv(o->reference);
        else if (!std::isnan(o->referenceDvFps))
            ref = o->referenceDvFps;
        else if (!o->referenceMission.empty())
            ref = undesignatedDeltaVFps(resolveMission(o->referenceMission),
                                        o->arith == "float" ? calc::Arith::Float : calc::Arith::Fixed);
        ObjectiveLimits limits = o->limits;
        if (!std::isnan(o->dvLimitFps)) {
            if (!ref)
                throw InputError("--dv-limit-fps: needs a reference (--reference or "
                                 "--reference-dv-fps)");
            limits.dvExcessLimitFps = o->dvLimitFps;
        }
        const TelemetryTable t = readTelemetryCsv(o->telemetry);
        checkObjectiveInputs(t, ref.has_value());
        const ObjectivesReport r = evaluateObjectives(t.rows, limits, ref);
        std::cout << (o->json ? objectivesJson(r) : objectivesText(r));
        std::cout.flush();
        if (!r.passed())
            throw ExitStatus{1};
    });
}

void addPlotCommand(CLI::App& app) {
    auto o = std::make_shared<PlotOptions>();
    CLI::App* cmd = app.add_subcommand("plot", "Draw a run's figures (PNG and SVG) with gnuplot");
    cmd->footer(R"(Figures beside Klumpp 1968: fig11_trajectory (elevation and plan views), descent,
fig13_speeds(_low), fig14_attitude, fig15_look, throttle; from --compare DIR (shadow.csv,
closed_fixed.csv, closed_float.csv): compare_lsb, compare_VARIABLE, compare_closed; from
--footprint: footprint. The data files and gnuplot scripts stay in --out beside the images.
  lmguide plot --telemetry run.csv --summary run.json --out figs)");
    cmd->add_option("--telemetry", o->telemetry, "the run's telemetry CSV");
    cmd->add_option("--summary", o->summary, "the run's summary JSON (marks alarms and programs)");
    cmd->add_option("--compare", o->compare, "the output directory of `lmguide compare`");
    cmd->add_option("--footprint", o->footprint, "footprint outcomes CSV (needs --h0-ft)");
    cmd->add_option("--h0-ft", o->h0Ft, "H0, the altitude at the approach start, ft")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--title", o->title, "names the run in the figures");
    cmd->add_option("--out", o->out, "the directory for the figures")->required();
    cmd->callback([o]() {
        if (o->telemetry.empty() && o->compare.empty() && o->footprint.empty())
            throw InputError("plot: give --telemetry, --compare or --footprint");
        PlotInputs in;
        in.title = o->title;
        if (!o->telemetry.empty()) {
            TelemetryTable t = readTelemetryCsv(o->telemetry);
            requireColumns(t,
                           {"altitude_ft", "altitude_rate_fps", "forward_velocity_fps",
                            "lateral_velocity_fps", "throttle_pct"},
                           "the figures");
            in.telemetry = std::move(t.rows);
            if (in.title.empty())
                in.title = std::filesystem::path(o->telemetry).stem().string();
        }
        if (!o->summary.empty()) {
            const RunSummary s = readSummaryJson(o->summary);
            in.events = s.events;
            if (o->title.empty())
                in.title = s.mission + ", " + s.arith;
        }
        if (!o->compare.empty()) {
            namespace fs = std::filesystem;
            const fs::path d(o->compare);
            if (!fs::is_directory(d))
                throw InputError("--compare " + o->compare + ": not a directory");
            bool any = false;
            if (fs::exists(d / "shadow.csv")) {
                in.shadow = readCompareCsv((d / "shadow.csv").string());
                any = true;
            }
            const bool fx = fs::exists(d / "closed_fixed.csv"),
                       fl = fs::exists(d / "closed_float.csv");
            if (fx != fl)
                throw InputError("--compare " + o->compare +
                                 ": closed_fixed.csv and closed_float.csv go together");
            if (fx) {
                in.closedFixed = readTelemetryCsv((d / "closed_fixed.csv").string()).rows;
                in.closedFloat = readTelemetryCsv((d / "closed_float.csv").string()).rows;
                any = true;
            }
            if (!any)
                throw InputError("--compare " + o->compare +
                                 ": no shadow.csv or closed_fixed.csv/closed_float.csv in it");
        }
        if (!o->footprint.empty()) {
            if (!(o->h0Ft > 0))
                throw InputError("--footprint: needs --h0-ft");
            in.footprint = readFootprintCsv(o->footprint);
            in.footprintGrid = FootprintGrid::of(in.footprint, o->footprint);
            in.footprintH0Ft = o->h0Ft;
        }
        const PlotSet set = makePlots(in);
        for (const std::string& s : set.skipped)
            std::cerr << "lmguide plot: skipped " << s << '\n';
        writePlotSet(set, o->out);
        renderPlotSet(set, o->out);
        for (const std::string& i : set.images())
            std::cout << o->out << "/" << i << '\n';
    });
}

void addFootprintCommand(CLI::App& app) {
    auto o = std::make_shared<FootprintOptions>();
    CLI::App* cmd = app.add_subcommand(
        "footprint", "Fly or read a landing footprint and report its extent next to Klumpp 1968's ellipse");
    cmd->footer(R"(With --mission, flies the grid itself (docs/analysis.md): every site from -0.5 to 3.5 H0
downrange and -1 to +1 H0 crossrange in steps of --step-h0 H0, each a closed-loop landing whose
simulated commander is handed the site 5 s into the approach phase (approach start: AT T+5;
orbit start: the mission's crew script without its LPD clicks, and WHEN P64 +5), judged by the
objectives on its own telemetry. Cases fly on --threads workers; one line per finished case goes
to stderr. --out DIR writes DIR/footprint.csv, which --outcomes reads back.
With --outcomes, reads per-site outcomes (downrange_ft, crossrange_ft, landed, objectives_met,
miss_ft, failed) instead. Either way it prints the reached region's extent in ft and H0 beside
the paper's ellipse (3 H0 forward, 5/8 H0 to either side).
  lmguide footprint --mission klumpp1968 --out fp --plots figs
  lmguide footprint --outcomes fp/footprint.csv --h0-ft 8000)");
    CLI::Option* outcomes = cmd->add_option("--outcomes", o->outcomes, "the per-site outcomes CSV");
    CLI::Option* mission =
        cmd->add_option("--mission", o->mission, "fly the grid: a built-in mission name or a mission file");
    outcomes->excludes(mission);
    mission->excludes(outcomes);
    cmd->add_option("--h0-ft", o->h0Ft,
                    "H0, the altitude at the approach start, ft (default with --mission: the "
                    "mission's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--step-h0", o->stepH0, "grid step in H0 (--mission)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--arith", o->arith, "fixed | float (--mission)")
        ->capture_default_str()
        ->check(CLI::IsMember({"fixed", "float"}));
    cmd->add_option("--threads", o->threads, "worker threads, 0: all cores (--mission)")->capture_default_str();
    cmd->add_option("--out", o->out, "write the outcomes to DIR/footprint.csv (--mission)");
    cmd->add_option("--hover-rod-fps", o->limits.hoverRodFps,
                    "objectives: a descent rate at most this is 'nominally 0 (hover)' (default 5)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--hover-speed-fps", o->limits.hoverFwdFps,
                    "objectives: a horizontal speed at most this is 'nominally 0' (default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--s-turn-tolerance-deg", o->limits.sTurnToleranceDeg,
                    "objectives: a track-heading reversal up to this is not an S turn (default 1)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--plots", o->plots, "also draw the footprint figure into this directory");
    cmd->add_flag("--quiet", o->quiet, "no progress lines");
    cmd->add_flag("--json", o->json, "print the result as JSON");
    cmd->callback([o]() {
        if (o->outcomes.empty() == o->mission.empty())
            throw InputError("footprint: give --mission (fly the grid) or --outcomes (read one)");
        std::vector<SiteOutcome> out;
        FootprintGrid grid;
        double h0Ft = o->h0Ft;
        if (!o->outcomes.empty()) {
            if (!(h0Ft > 0))
                throw InputError("footprint: --outcomes needs --h0-ft");
            if (!o->out.empty())
                throw InputError("footprint: --out is for --mission (the outcomes are already in " +
                                 o->outcomes + ")");
            out = readFootprintCsv(o->outcomes);
            grid = FootprintGrid::of(out, o->outcomes);
        } else {
            const Mission m = resolveMission(o->mission);
            const calc::Arith arith = o->arith == "float" ? calc::Arith::Float : calc::Arith::Fixed;
            // Every site's crew script is built (and the mission's own read) before any flies.
            (void)footprintCrewScript(m, 0, 0);
            if (!(h0Ft > 0))
                h0Ft = footprintH0Ft(m, arith);
            grid = FootprintGrid::aroundEllipse(h0Ft, o->stepH0);
            const unsigned threads = resolveThreads(o->threads);
            std::fprintf(stderr, "footprint: %s (%s start), H0 %.0f ft, %zu sites, %s, %u threads\n",
                         m.name.c_str(), m.start.kind.c_str(), h0Ft, grid.size(), o->arith.c_str(), threads);
            const auto t0 = std::chrono::steady_clock::now();
            auto progress = [&](const FootprintProgress& p) {
                if (o->quiet)
                    return;
                const SiteOutcome& s = *p.outcome;
                std::string failed;
                for (const std::string& f : s.failed)
                    failed += (failed.empty() ? " failed " : ",") + f;
                std::fprintf(stderr, "[%zu/%zu] site %+.0f ft downrange %+.0f ft crossrange: %s%s, miss %.0f ft%s\n",
                             p.done, p.total, p.justDone->downrangeFt, p.justDone->crossrangeFt,
                             s.landed ? "landed" : "not landed", s.reached() ? ", reached" : "", s.missFt,
                             failed.c_str());
                std::fflush(stderr);
            };
            out = runFootprint(grid, footprintFlight(m, arith, o->limits), threads, progress);
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "footprint: %zu sites flown in %.1f s wall on %u threads\n", out.size(), wall,
                         threads);
            if (!o->out.empty()) {
                std::filesystem::create_directories(o->out);
                writeFileAtomically(o->out + "/footprint.csv", footprintCsv(out));
                std::fprintf(stderr, "footprint: wrote %s/footprint.csv\n", o->out.c_str());
            }
        }
        const FootprintExtent e = footprintExtent(grid, out, h0Ft);
        std::cout << (o->json ? footprintJson(e) : footprintText(e));
        std::cout.flush();
        if (!o->plots.empty()) {
            PlotInputs in;
            in.footprint = out;
            in.footprintGrid = grid;
            in.footprintH0Ft = h0Ft;
            drawPlots(in, o->plots);
        }
    });
}

} // namespace lmg::tools
