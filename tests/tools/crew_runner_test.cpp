// The crew-script runner: every trigger kind, every action, exact centisecond timing, device
// serialization and the ordering of simultaneous inputs, against scripted observations.
#include "runner_harness.hpp"

#include <lmg/tools/input_error.hpp>

#include <gtest/gtest.h>

using namespace lmg::tools;
using namespace lmg::tools::crew;
using test::Harness;
using test::showing;
using Strings = std::vector<std::string>;
namespace dk = lmg::agc::dsky::key;

TEST(CrewRunnerAt, KeysGoOutOneKeyboardSlotApart) {
    Harness h("AT T+1.5 KEY V37E\n");
    h.runTo(400);
    EXPECT_EQ(h.described(), (Strings{"T+1.50 KEY 21 (VERB)", "T+1.75 KEY 03 (3)",
                                      "T+2.00 KEY 07 (7)", "T+2.25 KEY 34 (ENTR)"}));
    EXPECT_TRUE(h.runner.idle());
}

TEST(CrewRunnerAt, EveryKeyHasItsChannel15Code) {
    Harness h("AT T+0 KEY 0123456789VN+-ECRK\n");
    h.runTo(600);
    const std::uint16_t want[] = {dk::k0,     dk::k1,     dk::k2,     dk::k3,     dk::k4,
                                  dk::k5,     dk::k6,     dk::k7,     dk::k8,     dk::k9,
                                  dk::kVerb,  dk::kNoun,  dk::kPlus,  dk::kMinus, dk::kEnter,
                                  dk::kClear, dk::kReset, dk::kKeyRel};
    ASSERT_EQ(h.log.inputs.size(), std::size(want));
    for (std::size_t i = 0; i < std::size(want); ++i) {
        EXPECT_EQ(h.log.inputs[i].kind, CrewInput::Kind::Key);
        EXPECT_EQ(h.log.inputs[i].keyCode, want[i]) << i;
        EXPECT_EQ(h.log.inputs[i].t, static_cast<Cs>(25 * i));
    }
}

TEST(CrewRunnerAt, ProIsHeldLongerThanOneT4rupt) {
    Harness h("AT T+1 PRO\nAT T+1 KEY 5\nAT T+3 KEY PP\n");
    h.runTo(500);
    EXPECT_EQ(h.described(),
              (Strings{"T+1.00 PRO pressed", "T+1.20 PRO released", "T+1.40 KEY 05 (5)",
                       "T+3.00 PRO pressed", "T+3.20 PRO released", "T+3.40 PRO pressed",
                       "T+3.60 PRO released"}));
    // Held over more than one 120 ms sample, and released for more than one before the next.
    const InputTiming tm;
    EXPECT_GT(tm.proHold, 12);
    EXPECT_GT(tm.proSlot - tm.proHold, 12);
}

TEST(CrewRunnerWhen, EventDelayCountsFromTheEventsCentisecond) {
    Harness h("WHEN IGNITION +2 PRO\nWHEN IGNITION KEY 1\nAFTER THROTTLE_DOWN +0.25 KEY 2\n");
    h.event(300, RunEvent::Kind::Ignition);
    h.event(1000, RunEvent::Kind::ThrottleDown);
    h.runTo(1200);
    // The event in centisecond 300 is seen at the boundary 301.
    EXPECT_EQ(h.described(), (Strings{"T+3.01 KEY 01 (1)", "T+5.00 PRO pressed",
                                      "T+5.20 PRO released", "T+10.25 KEY 02 (2)"}));
}

TEST(CrewRunnerWhen, NthOccurrenceOfAProgram) {
    Harness h("WHEN P64 NTH 2 +0.5 KEY 2\nWHEN P64 KEY 1\nWHEN P66 KEY 6\n");
    h.event(100, RunEvent::Kind::Program, 64);
    h.event(200, RunEvent::Kind::Program, 65);
    h.event(400, RunEvent::Kind::Program, 64);
    h.event(600, RunEvent::Kind::Program, 64);
    h.runTo(800);
    EXPECT_EQ(h.described(), (Strings{"T+1.01 KEY 01 (1)", "T+4.50 KEY 02 (2)"}));
}

TEST(CrewRunnerWhen, EveryEventKind) {
    Harness h(
        "WHEN THROTTLE_UP KEY 1\nWHEN CONTACT KEY 2\nWHEN TOUCHDOWN KEY 3\nWHEN RESTART KEY 4\n"
        "WHEN ALARM KEY 5\nWHEN IGNITION KEY 6\n");
    h.event(100, RunEvent::Kind::ThrottleUp);
    h.event(200, RunEvent::Kind::Contact);
    h.event(300, RunEvent::Kind::Touchdown);
    h.event(400, RunEvent::Kind::Restart);
    h.event(500, RunEvent::Kind::Alarm, 0, 01210);
    h.event(600, RunEvent::Kind::Ignition);
    h.runTo(700);
    EXPECT_EQ(h.described(),
              (Strings{"T+1.01 KEY 01 (1)", "T+2.01 KEY 02 (2)", "T+3.01 KEY 03 (3)",
                       "T+4.01 KEY 04 (4)", "T+5.01 KEY 05 (5)", "T+6.01 KEY 06 (6)"}));
}

TEST(CrewRunnerWhenever, AlarmCodeFiltersAndThenFollowsEachFiring) {
    Harness h("WHENEVER ALARM 1202 +1 RSET\nTHEN +0.5 KEY 9\n");
    h.event(100, RunEvent::Kind::Alarm, 0, 01202);
    h.event(200, RunEvent::Kind::Alarm, 0, 01201);
    h.event(300, RunEvent::Kind::Alarm, 0, 01202);
    h.runTo(600);
    EXPECT_EQ(h.described(), (Strings{"T+2.00 KEY 22 (RSET)", "T+2.50 KEY 11 (9)",
                                      "T+4.00 KEY 22 (RSET)", "T+4.50 KEY 11 (9)"}));
}

TEST(CrewRunnerWhenever, AnyAlarm) {
    Harness h("WHENEVER ALARM KEY 1\n");
    h.event(100, RunEvent::Kind::Alarm, 0, 01202);
    h.event(200, RunEvent::Kind::Alarm, 0, 01201);
    h.runTo(300);
    EXPECT_EQ(h.described(), (Strings{"T+1.01 KEY 01 (1)", "T+2.01 KEY 01 (1)"}));
}

TEST(CrewRunnerThen, ChainsWithDelaysAndInTheSameStep) {
    Harness h("AT T+1 MODE ATTHOLD\nTHEN ROD DOWN 1\nTHEN +2 ROD UP 1\nTHEN +0.01 THROTTLE MAN\n");
    h.runTo(400);
    EXPECT_EQ(h.described(), (Strings{"T+1.00 MODE ATTHOLD", "T+1.00 ROD DOWN hold 20 cs",
                                      "T+3.00 ROD UP hold 20 cs", "T+3.01 THROTTLE MAN"}));
}

TEST(CrewRunnerConditions, FlashDisplayAndR1Patterns) {
    Harness h("WHEN FLASH V06N64 +1 PRO\n"
              "WHENEVER FLASH V06N64 KEY 1\n"
              "WHEN DISPLAY V06N64 NTH 2 KEY 2\n"
              "WHEN FLASH V06N64 R1=15B42 KEY 3\n"
              "WHEN FLASH V06N64 R1=+15_42 KEY 4\n"
              "WHEN FLASH V06N64 R1=-15B42 KEY 5\n"
              "WHEN DISPLAY V16N68 KEY 6\n");
    h.world = [](Cs t, Harness& w) {
        if (t == 1000)
            w.display = showing("64", "06", "64", "+15 42", true);
        if (t == 1300)
            w.display.verbNounFlash = false; // still V06 N64, steady
        if (t == 1500)
            w.display.verbNounFlash = true;
        if (t == 1700)
            w.display = showing("64", "16", "68", "+00000");
    };
    h.runTo(2000);
    EXPECT_EQ(h.described(),
              (Strings{"T+10.00 KEY 01 (1)", "T+10.25 KEY 03 (3)", "T+10.50 KEY 04 (4)",
                       "T+11.00 PRO pressed", "T+11.20 PRO released", "T+15.00 KEY 01 (1)",
                       "T+17.00 KEY 06 (6)"}));
}

TEST(CrewRunnerConditions, DisplayCountsEachTimeThePairReturns) {
    Harness h("WHEN DISPLAY V06N63 NTH 2 KEY 2\nWHENEVER DISPLAY V06N63 KEY 1\n");
    h.world = [](Cs t, Harness& w) {
        if (t == 100)
            w.display = showing("63", "06", "63");
        if (t == 200)
            w.display = showing("63", "16", "68");
        if (t == 300)
            w.display = showing("63", "06", "63");
        if (t == 301)
            w.display = showing("63", "06", "63", "+00120"); // a value changes: still showing
    };
    h.runTo(500);
    EXPECT_EQ(h.described(),
              (Strings{"T+1.00 KEY 01 (1)", "T+3.00 KEY 02 (2)", "T+3.25 KEY 01 (1)"}));
}

TEST(CrewRunnerConditions, AltitudeFallsBelow) {
    Harness h("WHEN ALT < 500 KEY 1\nWHENEVER ALT < 900 +0.1 KEY 2\nWHEN ALT < 100 FT KEY 3\n");
    // Down 1 ft per cs from 1000 ft, then back up over 900 at 450 and down again.
    h.world = [](Cs t, Harness& w) {
        if (t < 400)
            w.altitudeFt = 1000 - static_cast<double>(t);
        else if (t < 450)
            w.altitudeFt = 950;
        else
            w.altitudeFt = 950 - 2.0 * static_cast<double>(t - 450);
    };
    h.runTo(1000);
    // Below 900 at t = 101 (899 ft), again at t = 476 (898 ft); below 500 at t = 676 (498 ft);
    // below 100 at t = 876 (98 ft).
    EXPECT_EQ(h.described(), (Strings{"T+1.11 KEY 02 (2)", "T+4.86 KEY 02 (2)", "T+6.76 KEY 01 (1)",
                                      "T+8.76 KEY 03 (3)"}));
}

TEST(CrewRunnerClicks, LpdTrainHeldAndSpaced) {
    Harness h("AT T+1 LPD LEFT 3 EVERY 0.4\n");
    h.runTo(300);
    EXPECT_EQ(h.described(), (Strings{"T+1.00 LPD LEFT hold 15 cs", "T+1.40 LPD LEFT hold 15 cs",
                                      "T+1.80 LPD LEFT hold 15 cs"}));
    EXPECT_EQ(h.log.inputs[0].lpd, LpdDirection::Left);
}

TEST(CrewRunnerClicks, TheStickTakesOneClickAtATime) {
    Harness h("AT T+1 LPD FORWARD 2 EVERY 0.3\nAT T+1.1 LPD RIGHT\nAT T+1.1 LPD BACK\n");
    h.runTo(300);
    EXPECT_EQ(h.described(),
              (Strings{"T+1.00 LPD FORWARD hold 15 cs", "T+1.30 LPD FORWARD hold 15 cs",
                       "T+1.60 LPD RIGHT hold 15 cs", "T+1.90 LPD BACK hold 15 cs"}));
}

TEST(CrewRunnerClicks, RodAndStickAreSeparateDevices) {
    Harness h("AT T+1 ROD DOWN 2 EVERY 0.5\nAT T+1 LPD BACK\nAT T+1.2 ROD UP\n");
    h.runTo(300);
    EXPECT_EQ(h.described(), (Strings{"T+1.00 ROD DOWN hold 20 cs", "T+1.00 LPD BACK hold 15 cs",
                                      "T+1.50 ROD DOWN hold 20 cs", "T+1.80 ROD UP hold 20 cs"}));
    EXPECT_EQ(h.log.inputs[0].rod, lmg::vehicle::RodDirection::Down);
    EXPECT_EQ(h.log.inputs[3].rod, lmg::vehicle::RodDirection::Up);
}

TEST(CrewRunnerSwitches, AcaModeAndThrottle) {
    Harness h(
        "AT T+2 ACA YAW -2.5 FOR 1.5\nAT T+3 MODE ATTHOLD\nAT T+4 THROTTLE MAN\nAT T+5 MODE AUTO\n"
        "AT T+6 THROTTLE AUTO\nAT T+7 ACA PITCH 3 FOR 0.5\nAT T+7 ACA ROLL -1 FOR 2\n");
    h.runTo(800);
    EXPECT_EQ(h.described(), (Strings{"T+2.00 ACA YAW -2.5 deg/s for 150 cs", "T+3.00 MODE ATTHOLD",
                                      "T+4.00 THROTTLE MAN", "T+5.00 MODE AUTO",
                                      "T+6.00 THROTTLE AUTO", "T+7.00 ACA PITCH 3 deg/s for 50 cs",
                                      "T+7.00 ACA ROLL -1 deg/s for 200 cs"}));
    EXPECT_EQ(h.log.inputs[0].axis, lmg::vehicle::AcaAxis::Yaw);
    EXPECT_EQ(h.log.inputs[1].mode, lmg::vehicle::PgncsMode::AttHold);
    EXPECT_EQ(h.log.inputs[2].throttle, lmg::vehicle::ThrottleMode::Manual);
}

TEST(CrewRunnerN69, KeysVerb25AndThreeSignedFiveDigitLoads) {
    Harness h("AT T+1 N69 4199.6 -0.4 -120\n");
    h.runTo(1000);
    std::string keyed;
    for (const CrewInput& in : h.log.inputs) {
        ASSERT_EQ(in.kind, CrewInput::Kind::Key);
        switch (in.keyCode) {
        case dk::kVerb:
            keyed += 'V';
            break;
        case dk::kNoun:
            keyed += 'N';
            break;
        case dk::kEnter:
            keyed += 'E';
            break;
        case dk::kPlus:
            keyed += '+';
            break;
        case dk::kMinus:
            keyed += '-';
            break;
        case dk::k0:
            keyed += '0';
            break;
        default:
            keyed += static_cast<char>('0' + in.keyCode);
        }
    }
    EXPECT_EQ(keyed, "V25N69E+04200E+00000E-00120E");
    EXPECT_EQ(h.log.inputs.front().t, 100);
    EXPECT_EQ(h.log.inputs.back().t, 100 + 27 * 25);
}

TEST(CrewRunnerOrdering, SimultaneousInputsGoInScriptOrder) {
    Harness a("AT T+1 MODE ATTHOLD\nAT T+1 THROTTLE MAN\nAT T+1 KEY V\n");
    a.runTo(200);
    EXPECT_EQ(a.described(),
              (Strings{"T+1.00 MODE ATTHOLD", "T+1.00 THROTTLE MAN", "T+1.00 KEY 21 (VERB)"}));
    Harness b("AT T+1 KEY V\nAT T+1 THROTTLE MAN\nAT T+1 MODE ATTHOLD\n");
    b.runTo(200);
    EXPECT_EQ(b.described(),
              (Strings{"T+1.00 KEY 21 (VERB)", "T+1.00 THROTTLE MAN", "T+1.00 MODE ATTHOLD"}));
    // The line order decides, not the kind of trigger: a WHEN due now comes before a later AT.
    Harness c("WHEN IGNITION KEY 1\nAT T+1.01 KEY 2\n");
    c.event(100, RunEvent::Kind::Ignition);
    c.runTo(200);
    EXPECT_EQ(c.described(), (Strings{"T+1.01 KEY 01 (1)", "T+1.26 KEY 02 (2)"}));
}

TEST(CrewRunnerPerson, ActsAtTheNextCentisecondAfterTheScript) {
    Harness h("AT T+1 KEY 1\n");
    h.runTo(99);
    Action a;
    a.kind = Action::Kind::Keys;
    a.keys = {Key::D2};
    h.runner.act(a);
    h.runTo(200);
    EXPECT_EQ(h.described(), (Strings{"T+1.00 KEY 01 (1)", "T+1.25 KEY 02 (2)"}));
    ASSERT_EQ(h.recorder.actions().size(), 2u);
    EXPECT_EQ(h.recorder.actions()[1].first, 100);
}

TEST(CrewRunnerStop, HandOverDropsTheScriptButNotQueuedInputs) {
    Harness h("WHEN IGNITION +5 KEY 1\nAT T+10 KEY 2\nAT T+1.9 KEY 34567\nWHEN P64 KEY 8\n");
    h.event(100, RunEvent::Kind::Ignition);
    h.runTo(200);
    h.runner.stopScript();
    EXPECT_TRUE(h.runner.scriptStopped());
    h.event(300, RunEvent::Kind::Program, 64);
    h.runTo(1200);
    EXPECT_EQ(h.described(), (Strings{"T+1.90 KEY 03 (3)", "T+2.15 KEY 04 (4)", "T+2.40 KEY 05 (5)",
                                      "T+2.65 KEY 06 (6)", "T+2.90 KEY 07 (7)"}));
}

TEST(CrewRunnerWatch, UntilConditionsFire) {
    Harness h("");
    const int p64 = h.runner.watch(parseUntil("P64 +1", "--until"));
    const int at = h.runner.watch(parseUntil("T+2.5", "--until"));
    const int alarm = h.runner.watch(parseUntil("ALARM 1202 NTH 2", "--until"));
    const int alt = h.runner.watch(parseUntil("ALT < 100", "--until"));
    h.event(300, RunEvent::Kind::Program, 64);
    h.event(310, RunEvent::Kind::Alarm, 0, 01202);
    h.event(320, RunEvent::Kind::Alarm, 0, 01202);
    h.world = [](Cs t, Harness& w) { w.altitudeFt = 1000 - static_cast<double>(t); };
    h.runTo(600);
    EXPECT_EQ(h.runner.watchFired(p64), std::optional<Cs>(400));
    EXPECT_EQ(h.runner.watchFired(at), std::optional<Cs>(250));
    EXPECT_EQ(h.runner.watchFired(alarm), std::optional<Cs>(321));
    EXPECT_FALSE(h.runner.watchFired(alt).has_value());
    EXPECT_TRUE(h.log.inputs.empty());
}

TEST(CrewRunnerUntil, ParseErrorsNameTheOption) {
    auto err = [](const char* s) {
        try {
            parseUntil(s, "--until");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(
        err("LANDED"),
        "--until 'LANDED': column 1: unknown event 'LANDED' (IGNITION, THROTTLE_UP, THROTTLE_DOWN, "
        "P63..P68, TOUCHDOWN, CONTACT, ALARM [code], RESTART, FLASH VxxNyy, DISPLAY VxxNyy, ALT < "
        "ft, HVEL < fps, LAT < fps, LAT > fps)");
    EXPECT_NE(err("T+1.234").find("centisecond resolution"), std::string::npos);
    EXPECT_NE(err("P64 now").find("column 5: unexpected 'now'"), std::string::npos);
    EXPECT_NE(err("").find("expected T+seconds"), std::string::npos);
    EXPECT_EQ(parseUntil("123.4", "--until").time, 12340);
}

TEST(CrewRunnerHelpers, AlarmCodesAndR1Patterns) {
    EXPECT_EQ(alarmValue(1202), 01202);
    EXPECT_EQ(alarmValue(31502), 031502);
    EXPECT_EQ(alarmValue(1208), -1);
    EXPECT_EQ(alarmText(01202), "1202");
    EXPECT_EQ(alarmText(0), "0");
    auto d = showing("64", "06", "64", "-15 42");
    EXPECT_TRUE(r1Matches(d, "15B42"));
    EXPECT_TRUE(r1Matches(d, "-15_42"));
    EXPECT_FALSE(r1Matches(d, "+15B42"));
    EXPECT_FALSE(r1Matches(d, "15042"));
    EXPECT_FALSE(r1Matches(d, "1542"));
    EXPECT_EQ(displayedNumber({'0', '6'}), 6);
    EXPECT_EQ(displayedNumber({' ', '6'}), -1);
}

TEST(CrewRunnerDeterminism, SameFeedSameStream) {
    const char* script = "AT T+1 KEY V37E63E\nWHENEVER ALARM +1 RSET\nWHEN FLASH V99N62 PRO\n"
                         "WHEN ALT < 300 MODE ATTHOLD\nTHEN ROD DOWN 3 EVERY 0.5\n";
    auto run = [&]() {
        Harness h(script);
        h.event(250, RunEvent::Kind::Alarm, 0, 01202);
        h.world = [](Cs t, Harness& w) {
            w.altitudeFt = 2000 - 2.0 * static_cast<double>(t);
            if (t == 400)
                w.display = showing("63", "99", "62", "      ", true);
        };
        h.runTo(1200);
        return h.log.inputs;
    };
    const auto a = run();
    EXPECT_EQ(a.size(), 7u + 1 + 2 + 1 + 3);
    EXPECT_EQ(a, run());
}

TEST(CrewRunnerDeathTest, StepsMustBeConsecutive) {
    Harness h("");
    h.runTo(5);
    Observation o;
    o.t = 7;
    EXPECT_DEATH(h.runner.step(o), "invariant broken");
}

TEST(CrewRunnerConditions, HorizontalAndLateralSpeed) {
    Harness h("WHEN HVEL < 5 KEY 1\nWHENEVER LAT < -0.5 KEY 2\nWHEN LAT > 1 FPS KEY 3\n");
    // The speed falls 0.1 ft/s per cs from 20 ft/s; the lateral velocity swings +2 .. -2.
    h.world = [](Cs t, Harness& w) {
        w.seen.horizontalSpeedFps = 20 - 0.1 * static_cast<double>(t);
        w.seen.lateralVelocityFps = t < 100 ? 2.0 : t < 200 ? -2.0 : t < 300 ? 0.0 : -1.0;
    };
    h.runTo(400);
    // LAT > 1 at t = 0; LAT < -0.5 at t = 100 and again at t = 300; HVEL < 5 at t = 151.
    EXPECT_EQ(h.described(), (Strings{"T+0.00 KEY 03 (3)", "T+1.00 KEY 02 (2)", "T+1.51 KEY 01 (1)",
                                      "T+3.00 KEY 02 (2)"}));
}

TEST(CrewRunnerHover, FliesTowardTheSiteAndUprightOverIt) {
    Harness h("AT T+1 HOVER\nAT T+3 HOVER OFF\n");
    // Moving at 40 ft/s toward a site 1,000 ft ahead and 50 ft to the left, upright, holding
    // altitude (the tape reads 0: he wants 3 ft/s down).
    h.seen.forwardVelocityFps = 40;
    h.seen.siteAheadFt = 1000;
    h.seen.siteRightFt = -50;
    h.runTo(250);
    // A look every 0.5 s while he flies (T+1.0, 1.5, 2.0, 2.5), each with both axes: he wants to
    // go toward the site on the braking curve (20 ft/s at most: pitch back to brake from 40) and
    // left (bank left); one ROD DOWN click (then 1.5 s before the next, which HOVER OFF forestalls).
    std::vector<crew::CrewInput> aca, rod;
    for (const crew::CrewInput& in : h.log.inputs)
        (in.kind == crew::CrewInput::Kind::AcaRate ? aca : rod).push_back(in);
    ASSERT_EQ(aca.size(), 8u);
    for (std::size_t i = 0; i < aca.size(); ++i) {
        const crew::CrewInput& in = aca[i];
        EXPECT_EQ(in.t, 100 + 50 * static_cast<Cs>(i / 2));
        EXPECT_EQ(in.hold, 50);
        if (in.axis == lmg::vehicle::AcaAxis::Pitch) EXPECT_GT(in.rateDegS, 0) << i; // tilt back: brake
        else EXPECT_LT(in.rateDegS, 0) << i;                                         // bank left
    }
    ASSERT_EQ(rod.size(), 2u);
    EXPECT_EQ(rod[0].kind, crew::CrewInput::Kind::RodClick);
    EXPECT_EQ(rod[0].rod, lmg::vehicle::RodDirection::Down);
    EXPECT_EQ(rod[0].t, 100);
    EXPECT_EQ(rod[1].t, 250);
    // Over the site, at rest, upright and at 3 ft/s down: nothing to do.
    Harness still("AT T+1 HOVER\n");
    still.seen.altitudeRateFps = -3;
    still.runTo(300);
    EXPECT_TRUE(still.log.inputs.empty());
}

// Runner::quietStep/stepQuiet (the Driver's quiet centiseconds): stepping only the clock when the
// runner says the step is quiet gives the same inputs at the same centiseconds as stepping every
// centisecond, and most centiseconds are quiet.
namespace {
void expectQuietSame(const std::string& script, const std::function<void(Cs, Harness&)>& world,
                     const std::function<void(Harness&)>& events, Cs end, int minQuiet) {
    Harness full(script), quiet(script);
    quiet.quiet = true;
    full.world = quiet.world = world;
    events(full);
    events(quiet);
    full.runTo(end);
    quiet.runTo(end);
    EXPECT_FALSE(full.described().empty());
    EXPECT_EQ(quiet.described(), full.described());
    EXPECT_EQ(quiet.runner.lastStep(), full.runner.lastStep());
    EXPECT_GE(quiet.quietSteps, minQuiet);
    EXPECT_LT(quiet.quietSteps, end + 1);
}
} // namespace

TEST(CrewRunnerQuiet, DisplayConditionsAndTimedLines) {
    expectQuietSame("AT T+1 KEY V37E63E\n"
                    "WHEN FLASH V06N64 +1 PRO\n"
                    "WHENEVER FLASH V06N64 KEY 1\n"
                    "WHEN DISPLAY V06N64 NTH 2 KEY 2\n"
                    "WHEN FLASH V06N64 R1=15B42 KEY 3\n"
                    "THEN +2 KEY 4\n"
                    "WHEN DISPLAY V16N68 LPD FORWARD 3 EVERY 0.5\n",
                    [](Cs t, Harness& w) {
                        if (t == 1000)
                            w.display = showing("64", "06", "64", "+15 42", true);
                        if (t == 1300)
                            w.display.verbNounFlash = false;
                        if (t == 1500)
                            w.display.verbNounFlash = true;
                        if (t == 1510)
                            w.display.compActy = true; // a change no condition reads
                        if (t == 1700)
                            w.display = showing("64", "16", "68", "+00000");
                    },
                    [](Harness&) {}, 2500, 2000);
}

TEST(CrewRunnerQuiet, AltitudeLinesDecidedByTheBound) {
    // Below 900 ft (the highest ALT line) the bound no longer decides: full steps there. The
    // climb back over 900 ft is seen only through the bound (quiet steps), and the drop at 450
    // straight from 950 to 850 ft must count as the WHENEVER line's second occurrence.
    expectQuietSame("WHEN ALT < 500 KEY 1\nWHENEVER ALT < 900 +0.1 KEY 2\n"
                    "WHEN ALT < 100 FT KEY 3\n",
                    [](Cs t, Harness& w) {
                        if (t < 400)
                            w.altitudeFt = 1000 - static_cast<double>(t);
                        else if (t < 450)
                            w.altitudeFt = 950;
                        else
                            w.altitudeFt = 850 - static_cast<double>(t - 450);
                    },
                    [](Harness&) {}, 1000, 100);
}

TEST(CrewRunnerQuiet, EventsDevicesAndTheHoverPilot) {
    expectQuietSame("WHEN P64 +12 LPD RIGHT 1\n"
                    "THEN +8 LPD FORWARD 2 EVERY 0.5\n"
                    "WHEN THROTTLE_UP +30 N69 -4200 0 0\n"
                    "WHENEVER ALARM +1 KEY KEYREL\n"
                    "WHEN P66 MODE ATTHOLD\n"
                    "THEN +0.5 ROD UP 2 EVERY 0.5\n"
                    "THEN +1 ACA PITCH +2 FOR 1\n"
                    "THEN +2 HOVER\n"
                    "WHEN TOUCHDOWN HOVER OFF\n",
                    [](Cs t, Harness& w) {
                        w.seen.siteAheadFt = 200 - 0.05 * static_cast<double>(t);
                        w.seen.forwardVelocityFps = 5;
                        w.seen.altitudeRateFps = t % 700 < 300 ? -5.0 : -2.0;
                    },
                    [](Harness& h) {
                        h.event(100, RunEvent::Kind::Program, 64);
                        h.event(300, RunEvent::Kind::ThrottleUp);
                        h.event(900, RunEvent::Kind::Alarm, 0, 01202);
                        h.event(1200, RunEvent::Kind::Program, 66);
                        h.event(2600, RunEvent::Kind::Touchdown);
                    },
                    3000, 1500);
}
