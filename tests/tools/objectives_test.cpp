// Klumpp 1968's design objectives on synthetic telemetry (synthetic_run.hpp gives the profile
// and the hand-worked values): each objective passes on the nominal profile and fails when one
// quantity is changed; the report's text and JSON.
#include "synthetic_run.hpp"

#include <lmg/tools/objectives.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace lmg::tools;
using test::SyntheticRun;

namespace {

const ObjectiveResult& get(const ObjectivesReport& r, const std::string& id) {
    const ObjectiveResult* x = r.find(id);
    if (!x)
        throw std::runtime_error("no objective " + id);
    return *x;
}

double value(const ObjectiveResult& r, const std::string& key) {
    for (const ObjectiveValue& v : r.values)
        if (v.key == key)
            return v.value;
    throw std::runtime_error(r.id + " has no value " + key);
}

ObjectivesReport run(const SyntheticRun& s, std::optional<double> ref = std::nullopt,
                     const ObjectiveLimits& l = {}) {
    return evaluateObjectives(s.rows(), l, ref);
}

constexpr double kTol = 1e-9;

} // namespace

TEST(ObjectivesPhase, FindsTheApproachAndItsTerminus) {
    const ApproachPhase ap = findApproachPhase(SyntheticRun{}.rows());
    ASSERT_TRUE(ap.found);
    EXPECT_DOUBLE_EQ(ap.startS, 100);
    EXPECT_DOUBLE_EQ(ap.terminusS, 200);
    EXPECT_TRUE(ap.ended);
    EXPECT_EQ(ap.terminusProgram, 65);
    EXPECT_DOUBLE_EQ(ap.terminusAltitudeFt, 410);
    EXPECT_FALSE(ap.redesignationS.has_value());
    EXPECT_DOUBLE_EQ(ap.deltaVUsedFps, 7000);
}

TEST(ObjectivesPhase, TelemetryEndingInP64HasNoTerminusProgram) {
    SyntheticRun s;
    s.t1 = 150;
    const ApproachPhase ap = findApproachPhase(s.rows());
    ASSERT_TRUE(ap.found);
    EXPECT_FALSE(ap.ended);
    EXPECT_DOUBLE_EQ(ap.terminusS, 150);
    EXPECT_EQ(ap.terminusProgram, 64);
}

TEST(ObjectivesPhase, RedesignationPointFromTheCommandCountOrTheSite) {
    SyntheticRun s;
    s.lpdCommands = [](double t) { return t >= 106 ? 5 : 0; };
    ApproachPhase ap = findApproachPhase(s.rows());
    ASSERT_TRUE(ap.redesignationS.has_value());
    EXPECT_DOUBLE_EQ(*ap.redesignationS, 104); // the last pass before the first command
    // Without the count, a move of the site by more than 10 ft says it; less is not a command.
    s.lpdCommands = [](double) { return -1; };
    s.siteCrossrange = [](double t) { return t >= 110 ? -5000.0 : t >= 104 ? -8.0 : 0.0; };
    ap = findApproachPhase(s.rows());
    ASSERT_TRUE(ap.redesignationS.has_value());
    EXPECT_DOUBLE_EQ(*ap.redesignationS, 108);
}

TEST(Objectives, NominalProfilePassesEveryObjectiveWithTheHandWorkedValues) {
    const ObjectivesReport r = run(SyntheticRun{}, 6900.0);
    EXPECT_TRUE(r.passed()) << objectivesText(r);
    ASSERT_EQ(r.results.size(), 13u);
    const char* order[] = {"3a",     "3b",       "3d",     "4b-pitch", "4b-bank",  "4c", "5a",
                           "5b-400", "5b-hover", "5c-400", "5c-200",   "5c-hover", "1"};
    for (std::size_t i = 0; i < 13; ++i)
        EXPECT_EQ(r.results[i].id, order[i]);
    EXPECT_NEAR(value(get(r, "3a"), "duration_s"), 80, kTol);
    EXPECT_NEAR(value(get(r, "3a"), "below_35_s"), 180, kTol);
    EXPECT_NEAR(value(get(r, "3b"), "recede_s"), 193 + 1.0 / 3, 1e-9);
    EXPECT_NEAR(value(get(r, "3b"), "slant_range_ft"), 200 + 10 * (20.0 / 3), 1e-6);
    EXPECT_NEAR(value(get(r, "3d"), "duration_s"), 50, kTol);
    EXPECT_NEAR(value(get(r, "3d"), "terminus_depression_deg"), 21.25, kTol);
    EXPECT_NEAR(value(get(r, "4b-pitch"), "min_deg"), 11.875, kTol);
    EXPECT_NEAR(value(get(r, "4b-pitch"), "max_deg"), 40, kTol);
    EXPECT_NEAR(value(get(r, "4b-bank"), "max_abs_deg"), 0, kTol);
    EXPECT_NEAR(value(get(r, "4c"), "pitch_deg"), 11.875, kTol);
    EXPECT_NEAR(value(get(r, "5a"), "reversal_deg"), 0, kTol);
    EXPECT_NEAR(value(get(r, "5a"), "from_s"), 100, kTol); // no redesignation: the approach start
    EXPECT_NEAR(value(get(r, "5b-400"), "at_s"), 201, kTol);
    EXPECT_NEAR(value(get(r, "5b-400"), "rate_of_descent_fps"), 19.5, kTol);
    EXPECT_NEAR(value(get(r, "5b-hover"), "at_s"), 230, kTol);
    EXPECT_NEAR(value(get(r, "5b-hover"), "hover_altitude_ft"), 110, kTol);
    EXPECT_NEAR(value(get(r, "5c-400"), "forward_velocity_fps"), 29, kTol);
    EXPECT_NEAR(value(get(r, "5c-200"), "at_s"), 221, kTol);
    EXPECT_NEAR(value(get(r, "5c-200"), "forward_velocity_fps"), 9, kTol);
    EXPECT_NEAR(value(get(r, "5c-hover"), "max_forward_velocity_fps"), 0, kTol);
    // 1: no limit given, so measured and compared but not judged.
    EXPECT_EQ(get(r, "1").verdict, Verdict::Info);
    EXPECT_NEAR(value(get(r, "1"), "delta_v_fps"), 7000, kTol);
    EXPECT_NEAR(value(get(r, "1"), "excess_fps"), 100, kTol);
    EXPECT_NEAR(value(get(r, "1"), "excess_hover_s"), 100 / (1.62 / 0.3048), 1e-9);
}

TEST(Objectives, LookAngleBelow35TooEarlyFails3aAndTheEarlyRecessionFails3b) {
    SyntheticRun s;
    s.look = [](double t) { return 40 - 0.25 * (t - 100); }; // 35 at 120, 25 at 160
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "3a"), "duration_s"), 20, kTol);
    EXPECT_EQ(get(r, "3b").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "3b"), "recede_s"), 160, kTol);
    EXPECT_NEAR(value(get(r, "3b"), "slant_range_ft"), 600, kTol);
    EXPECT_FALSE(r.passed());
}

TEST(Objectives, LookAngleUnder35AtTheStartMeasuresZero) {
    SyntheticRun s;
    s.look = [](double) { return 30.0; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "3a"), "duration_s"), 0, kTol);
    EXPECT_NE(get(r, "3a").detail.find("30.0 deg at the approach start"), std::string::npos);
}

TEST(Objectives, RecessionFartherThan300FtFails3b) {
    SyntheticRun s;
    s.slant = [](double t) { return 500 + 10 * (200 - t); };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Pass);
    EXPECT_EQ(get(r, "3b").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "3b"), "slant_range_ft"), 500 + 200.0 / 3, 1e-6);
}

TEST(Objectives, SiteInViewToTheTerminusPasses3b) {
    SyntheticRun s;
    s.look = [](double t) { return 40 - (t - 100) / 16; }; // 33.75 at the terminus
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "3a"), "duration_s"), 80, kTol);
    EXPECT_EQ(get(r, "3b").verdict, Verdict::Pass);
    EXPECT_TRUE(std::isnan(value(get(r, "3b"), "slant_range_ft")));
    EXPECT_NEAR(value(get(r, "3b"), "terminus_slant_range_ft"), 200, kTol);
    EXPECT_EQ(get(r, "3b").measured, "does not recede");
}

TEST(Objectives, LookAngleAbove35ThroughoutCountsTheWholePhase) {
    SyntheticRun s;
    s.look = [](double) { return 36.0; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "3a"), "duration_s"), 100, kTol);
    EXPECT_TRUE(std::isnan(value(get(r, "3a"), "below_35_s")));
}

TEST(Objectives, DepressionAbove15OnlyForTheLast10SecondsFails3d) {
    SyntheticRun s;
    s.depression = [](double t) { return 3.75 + (t - 100) / 8; }; // 15 at t = 190
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3d").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "3d"), "duration_s"), 10, kTol);
    // Crossing between two samples: 15 at t = 189, between the passes at 188 and 190.
    s.depression = [](double t) { return 3.875 + (t - 100) / 8; };
    EXPECT_NEAR(value(get(run(s), "3d"), "duration_s"), 11, kTol);
    // Not above 15 at the terminus at all.
    s.depression = [](double) { return 15.0; };
    EXPECT_NEAR(value(get(run(s), "3d"), "duration_s"), 0, kTol);
    EXPECT_EQ(get(run(s), "3d").verdict, Verdict::Fail);
}

TEST(Objectives, PitchOutsideZeroToFiftyFails4b) {
    SyntheticRun s;
    const auto nominal = s.pitch;
    s.pitch = [nominal](double t) { return t == 150 ? 52.0 : nominal(t); };
    ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "4b-pitch").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "4b-pitch"), "max_deg"), 52, kTol);
    s.pitch = [nominal](double t) { return t == 150 ? -0.5 : nominal(t); };
    r = run(s);
    EXPECT_EQ(get(r, "4b-pitch").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "4b-pitch"), "min_deg"), -0.5, kTol);
    // Outside the approach phase it does not count.
    s.pitch = [nominal](double t) { return t == 90 ? 70.0 : nominal(t); };
    EXPECT_EQ(get(run(s), "4b-pitch").verdict, Verdict::Pass);
}

TEST(Objectives, BankBeyond30Fails4b) {
    SyntheticRun s;
    s.bank = [](double t) { return t == 120 ? -31.0 : t == 110 ? 20.0 : 0.0; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "4b-bank").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "4b-bank"), "max_abs_deg"), 31, kTol);
    EXPECT_NEAR(value(get(r, "4b-bank"), "at_s"), 120, kTol);
    s.bank = [](double t) { return t == 120 ? -29.5 : 0.0; };
    EXPECT_EQ(get(run(s), "4b-bank").verdict, Verdict::Pass);
}

TEST(Objectives, PitchAtTheTerminus15OrMoreFails4c) {
    SyntheticRun s;
    s.pitch = [](double t) { return 40 - 0.25 * (t - 100); }; // 15 at the terminus: not under 15
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "4c").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "4c"), "pitch_deg"), 15, kTol);
}

TEST(Objectives, MonotonicTurnAfterRedesignationIsNoSTurn) {
    SyntheticRun s;
    s.lpdCommands = [](double t) { return t >= 106 ? 12 : 0; };
    s.headingDeg = [](double t) { return t < 104 ? 0.0 : -20 * (t - 104) / 96; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5a").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "5a"), "reversal_deg"), 0, 1e-9);
    EXPECT_NEAR(value(get(r, "5a"), "net_turn_deg"), -20, 1e-9);
    EXPECT_NEAR(value(get(r, "5a"), "from_s"), 104, kTol);
    EXPECT_NE(get(r, "5a").detail.find("20.0 deg left"), std::string::npos);
}

TEST(Objectives, TurnLeftThenRightIsAnSTurn) {
    SyntheticRun s;
    s.lpdCommands = [](double t) { return t >= 106 ? 12 : 0; };
    // Left to -10 deg at t = 140, then right to +5 deg at the terminus.
    s.headingDeg = [](double t) {
        if (t < 104)
            return 0.0;
        return t <= 140 ? -10 * (t - 104) / 36 : -10 + 15 * (t - 140) / 60;
    };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5a").verdict, Verdict::Fail);
    // The larger excursion (15 deg right, from the -10 low) is the turn; the 10 deg left
    // before it is the reversal.
    EXPECT_NEAR(value(get(r, "5a"), "reversal_deg"), 10, 1e-9);
    EXPECT_NEAR(value(get(r, "5a"), "net_turn_deg"), 5, 1e-9);
    // A wiggle under the tolerance is not one.
    s.headingDeg = [](double t) { return t < 140 ? -0.004 * (t - 100) : -0.16 + 0.01 * (t - 140); };
    EXPECT_EQ(get(run(s), "5a").verdict, Verdict::Pass);
    ObjectiveLimits strict;
    strict.sTurnToleranceDeg = 0.1;
    EXPECT_EQ(get(run(s, std::nullopt, strict), "5a").verdict, Verdict::Fail);
}

TEST(Objectives, HeadingsAcross180DegreesUnwrap) {
    SyntheticRun s;
    // A track turning right from 170 to 190 deg (written -170): monotonic, no S turn.
    s.headingDeg = [](double t) {
        const double h = 170 + 20 * (t - 100) / 100;
        return h > 180 ? h - 360 : h;
    };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5a").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "5a"), "net_turn_deg"), 20, 1e-9);
}

TEST(Objectives, DescentRateAbove20At400FtFails5b) {
    SyntheticRun s;
    s.descentRate = [](double t) { return t < 180 ? 90 : t < 230 ? 40 - 0.5 * (t - 180) : 5.0; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5b-400").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5b-400"), "rate_of_descent_fps"), 29.5, kTol);
}

TEST(Objectives, HoverBelow100FtFails5b) {
    SyntheticRun s;
    s.descentRate = [](double t) {
        return t < 180 ? 90 : t < 220 ? 30 - 0.5 * (t - 180) : 10 - 0.25 * (t - 220);
    };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5b-400").verdict, Verdict::Pass);
    EXPECT_EQ(get(r, "5b-hover").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5b-hover"), "at_s"), 240, kTol);
    EXPECT_NEAR(value(get(r, "5b-hover"), "hover_altitude_ft"), 10, kTol);
    // Never down to 5 ft/s: not measured, FAIL.
    s.descentRate = [](double) { return 12.0; };
    const ObjectivesReport r2 = run(s);
    EXPECT_EQ(get(r2, "5b-hover").verdict, Verdict::Fail);
    EXPECT_EQ(get(r2, "5b-hover").measured, "not measured");
    EXPECT_EQ(get(r2, "5c-hover").verdict, Verdict::Fail);
    // A looser reading of "nominally 0" finds the hover at once (400 ft).
    ObjectiveLimits loose;
    loose.hoverRodFps = 12;
    EXPECT_EQ(get(run(s, std::nullopt, loose), "5b-hover").verdict, Verdict::Pass);
}

TEST(Objectives, ForwardVelocityLimitsFail5c) {
    SyntheticRun s;
    s.speed = [](double t) { return t <= 180 ? 500 - 5.625 * (t - 100) : 95 - (t - 180); };
    ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5c-400").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5c-400"), "forward_velocity_fps"), 74, kTol);
    EXPECT_EQ(get(r, "5c-200").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5c-200"), "forward_velocity_fps"), 54, kTol);
    // 35 ft/s from t = 202 on: fine at 400 ft (32.5 by interpolation), not at 200 ft.
    s.speed = [](double t) {
        return t <= 180 ? 500 - 5.625 * (t - 100) : t <= 200 ? 50 - (t - 180) : 35.0;
    };
    r = run(s);
    EXPECT_EQ(get(r, "5c-400").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "5c-400"), "forward_velocity_fps"), 32.5, kTol);
    EXPECT_EQ(get(r, "5c-200").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5c-200"), "forward_velocity_fps"), 35, kTol);
}

TEST(Objectives, DriftAfterTheHoverPointFails5c) {
    SyntheticRun s;
    const auto nominal = s.speed;
    s.speed = [nominal](double t) { return t == 236 ? 12.0 : nominal(t); };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5c-hover").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5c-hover"), "max_forward_velocity_fps"), 12, kTol);
    EXPECT_NEAR(value(get(r, "5c-hover"), "at_s"), 236, kTol);
    EXPECT_EQ(get(r, "5c-200").verdict, Verdict::Pass);
}

TEST(Objectives, TelemetryStartingBelow400FtCannotMeasure5b) {
    SyntheticRun s;
    s.altitude = [](double t) { return 390 - t; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5b-400").verdict, Verdict::Fail);
    EXPECT_NE(get(r, "5b-400").detail.find("starts at or below 400"), std::string::npos);
}

TEST(Objectives, CharacteristicVelocityAgainstALimit) {
    ObjectiveLimits l;
    l.dvExcessLimitFps = 150;
    EXPECT_EQ(get(run(SyntheticRun{}, 6900.0, l), "1").verdict, Verdict::Pass);
    l.dvExcessLimitFps = 50;
    const ObjectivesReport r = run(SyntheticRun{}, 6900.0, l);
    EXPECT_EQ(get(r, "1").verdict, Verdict::Fail);
    EXPECT_FALSE(r.passed());
    // No reference: INFO, measured.
    const ObjectivesReport n = run(SyntheticRun{});
    EXPECT_EQ(get(n, "1").verdict, Verdict::Info);
    EXPECT_NEAR(value(get(n, "1"), "delta_v_fps"), 7000, kTol);
    EXPECT_TRUE(n.passed());
}

TEST(Objectives, NoApproachPhaseFailsTheApproachObjectives) {
    SyntheticRun s;
    s.program = [](double) { return 63; };
    const ObjectivesReport r = run(s);
    for (const char* id : {"3a", "3b", "3d", "4b-pitch", "4b-bank", "4c", "5a"}) {
        EXPECT_EQ(get(r, id).verdict, Verdict::Fail) << id;
        EXPECT_EQ(get(r, id).measured, "not measured") << id;
    }
    EXPECT_EQ(get(r, "5b-400").verdict, Verdict::Pass); // measured on every row all the same
    EXPECT_FALSE(r.passed());
}

TEST(Objectives, MissingValuesFailNeverPass) {
    SyntheticRun s;
    s.look = [](double t) { return t == 150 ? std::nan("") : 40.0; };
    const ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "3a").verdict, Verdict::Fail);
    EXPECT_EQ(get(r, "3b").verdict, Verdict::Fail);
    EXPECT_NE(get(r, "3a").detail.find("look_angle_deg has no value"), std::string::npos);
}

TEST(ObjectivesOutput, TextHasOneLinePerObjective) {
    const std::string t = objectivesText(run(SyntheticRun{}));
    EXPECT_NE(t.find("approach phase    T+100.0 to T+200.0 (terminus: P65 at 410.0 ft)"),
              std::string::npos)
        << t;
    EXPECT_NE(t.find("3a        PASS  80.0 s"), std::string::npos) << t;
    EXPECT_NE(t.find("5b-hover  PASS  110.0 ft"), std::string::npos) << t;
    EXPECT_NE(t.find("1         INFO  7000.0 ft/s"), std::string::npos) << t;
    EXPECT_NE(t.find("result            12 PASS, 0 FAIL, 1 INFO"), std::string::npos) << t;
}

TEST(ObjectivesOutput, JsonCarriesTheSameVerdictsAndValues) {
    SyntheticRun s;
    s.bank = [](double t) { return t == 120 ? -31.0 : 0.0; };
    const ObjectivesReport r = run(s, 6900.0);
    const auto j = nlohmann::json::parse(objectivesJson(r));
    EXPECT_EQ(j["approach"]["start_s"], 100.0);
    EXPECT_EQ(j["approach"]["terminus_s"], 200.0);
    EXPECT_EQ(j["approach"]["terminus_program"], 65);
    EXPECT_EQ(j["approach"]["delta_v_used_fps"], 7000.0);
    EXPECT_TRUE(j["approach"]["redesignation_s"].is_null());
    EXPECT_EQ(j["limits"]["bank_max_deg"], 30.0);
    EXPECT_TRUE(j["limits"]["dv_excess_limit_fps"].is_null());
    ASSERT_EQ(j["objectives"].size(), r.results.size());
    for (std::size_t i = 0; i < r.results.size(); ++i) {
        const auto& o = j["objectives"][i];
        EXPECT_EQ(o["id"], r.results[i].id);
        EXPECT_EQ(o["verdict"], verdictName(r.results[i].verdict));
        EXPECT_EQ(o["measured"], r.results[i].measured);
        for (const ObjectiveValue& v : r.results[i].values) {
            if (std::isnan(v.value))
                EXPECT_TRUE(o["values"][v.key].is_null()) << v.key;
            else
                EXPECT_DOUBLE_EQ(o["values"][v.key].get<double>(), v.value) << v.key;
        }
    }
    EXPECT_EQ(j["objectives"][4]["id"], "4b-bank");
    EXPECT_EQ(j["objectives"][4]["verdict"], "FAIL");
    EXPECT_EQ(j["objectives"][4]["values"]["max_abs_deg"], 31.0);
    EXPECT_EQ(j["passed"], false);
    // The document serves as the reference of another run.
    EXPECT_DOUBLE_EQ(referenceDvFromObjectivesJson(objectivesJson(r), "r.json"), 7000);
    EXPECT_THROW(referenceDvFromObjectivesJson("{\"approach\": {}}", "r.json"), InputError);
}

// Klumpp 1968 5b/5c: a hover is the LM stopped. The descent rate at 5 ft/s from t = 230 while the
// LM still moves at 30 ft/s is not yet a hover; it hovers when the speed too is down to 10 ft/s.
TEST(Objectives, TheHoverPointNeedsBothSpeedsNominallyZero) {
    SyntheticRun s;
    s.speed = [](double t) { return t <= 180 ? 500 - 5.625 * (t - 100) : std::max(0.0, 50 - 0.5 * (t - 180)); };
    // 0.5 ft/s per s from 50 at t = 180: 30 at 220, 10 at t = 260 (past the end: 240 has 20).
    ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5b-hover").verdict, Verdict::Fail);
    EXPECT_EQ(get(r, "5b-hover").measured, "not measured");
    // 50 ft/s to t = 196, then 1 ft/s less each second: 10 ft/s at t = 236.
    s.speed = [](double t) { return t <= 180 ? 500 - 5.625 * (t - 100) : t <= 196 ? 50.0 : 50 - (t - 196); };
    r = run(s);
    EXPECT_NEAR(value(get(r, "5b-hover"), "at_s"), 236, kTol);
    EXPECT_NEAR(value(get(r, "5b-hover"), "hover_forward_velocity_fps"), 10, kTol);
    EXPECT_NEAR(value(get(r, "5b-hover"), "hover_rate_of_descent_fps"), 5, kTol);
    EXPECT_EQ(get(r, "5c-hover").verdict, Verdict::Pass); // 10 at the hover point, less after
    // The old reading (the descent rate alone) would have put the hover at t = 230, 30 ft/s.
    EXPECT_NEAR(value(get(r, "5c-hover"), "hover_forward_velocity_fps"), 10, kTol);
}

// 5a per redesignation: a second command that turns the LM back starts a new path (no S turn in
// the path to either site); a reversal within one path is one.
TEST(Objectives, ACommandThatReversesTheTurnStartsANewPath) {
    SyntheticRun s;
    s.lpdCommands = [](double t) { return t >= 150 ? 13 : t >= 106 ? 12 : 0; };
    s.headingDeg = [](double t) {
        if (t < 104)
            return 0.0;
        return t <= 150 ? -10 * (t - 104) / 46 : -10 + 15 * (t - 150) / 50;
    };
    ObjectivesReport r = run(s);
    EXPECT_EQ(get(r, "5a").verdict, Verdict::Pass);
    EXPECT_NEAR(value(get(r, "5a"), "paths"), 2, 1e-9);
    EXPECT_NEAR(value(get(r, "5a"), "whole_track_reversal_deg"), 10, 1e-9);
    // The same track with the second command's rise at 170 instead: the turn back from 150 is
    // inside the first path.
    s.lpdCommands = [](double t) { return t >= 170 ? 13 : t >= 106 ? 12 : 0; };
    r = run(s);
    EXPECT_EQ(get(r, "5a").verdict, Verdict::Fail);
    EXPECT_NEAR(value(get(r, "5a"), "worst_path_s"), 104, kTol);
}
