// The hand-controller trap (PITFALL, REDESMON, COUNT'EM, RESETRPT) and the rate-of-descent trap
// (MARKRUPT -> DESCBITS) on a Simulation: the crew's LPD clicks and ROD clicks go through the
// coupling's channel 31 and 16 bits and interrupts; the counts are read in the erasable.
#include "descent_rig.hpp"

#include <lmg/programs/ttf8cl.hpp>

#include <gtest/gtest.h>

namespace lmg::testing {
namespace {

using tools::LpdDirection;
using fx::Word;

constexpr double kEl = .00873, kAz = .03491; // ELEACH, AZEACH (radians, B0)

struct Trap : DescentRig {
    explicit Trap(const char* name = "apollo12") : DescentRig(name, false) {}
    void enterP64() {
        lgc->displayErasable().modreg = Word::fromInt(64);
        sim->machine().orChannel(agc::chan::kChan13, agc::ch13::kResetTrap31A); // STARTP64's WOR CHAN13 BIT12
        runSeconds(0.2);
    }
    double el() const { return g.ELINCR1.toPhysical(); }
    double az() const { return g.AZINCR1.toPhysical(); }
    void lpd(LpdDirection d) {
        sim->coupling().clickLpd(d);
        runSeconds(0.8);
    }
};

TEST(Redesmon, SingleClicksCountWhenTheStickReturnsToDetent) {
    Trap r;
    r.enterP64();
    r.sim->coupling().clickLpd(LpdDirection::Forward);
    r.runSeconds(0.15); // still out of detent: REDESMON is looking, nothing counted yet
    EXPECT_EQ(r.el(), 0.0);
    EXPECT_EQ(r.prog->log().redesmonClicks, 0);
    r.runSeconds(0.65);
    EXPECT_NEAR(r.el(), kEl, 1e-4) << "FORWARD: +ELBIT (-pitch), +1/2 deg";
    EXPECT_EQ(r.az(), 0.0);
    r.lpd(LpdDirection::Forward);
    r.lpd(LpdDirection::Back);
    r.lpd(LpdDirection::Forward);
    EXPECT_NEAR(r.el(), 2 * kEl, 2e-4) << "RESETRPT re-armed the trap each time";
    r.lpd(LpdDirection::Left);
    r.lpd(LpdDirection::Left);
    r.lpd(LpdDirection::Right);
    EXPECT_NEAR(r.az(), -kAz, 1e-4) << "LEFT: -AZBIT, -2 deg; RIGHT +2 deg";
    EXPECT_EQ(r.prog->log().redesmonClicks, 7);
    // REDESMON's looks: the first 50 ms after PITFALL, then every 70 ms.
    const auto q = r.events(exec::EventKind::TaskQueue, "REDESMON");
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.front().arg, 5);
    const auto d = r.events(exec::EventKind::TaskDelay, "REDESMON");
    ASSERT_FALSE(d.empty());
    for (const auto& e : d)
        EXPECT_EQ(e.arg, 7);
}

TEST(Redesmon, ADiagonalDeflectionCountsBothAxes) {
    Trap r;
    r.enterP64();
    r.sim->coupling().clickAca(vehicle::AcaAxis::Pitch, -1); // forward
    r.sim->coupling().clickAca(vehicle::AcaAxis::Roll, -1);  // left
    r.runSeconds(0.8);
    EXPECT_NEAR(r.el(), kEl, 1e-4);
    EXPECT_NEAR(r.az(), -kAz, 1e-4);
    EXPECT_EQ(r.prog->log().redesmonClicks, 1) << "one COUNT'EM for the one deflection";
}

TEST(Redesmon, AttHoldClicksAreIgnoredAndTheTrapIsReArmed) {
    Trap r;
    r.enterP64();
    r.sim->coupling().setMode(vehicle::PgncsMode::AttHold);
    r.runSeconds(0.1);
    r.lpd(LpdDirection::Forward);
    r.lpd(LpdDirection::Left);
    EXPECT_EQ(r.el(), 0.0);
    EXPECT_EQ(r.az(), 0.0);
    EXPECT_EQ(r.prog->log().redesmonClicks, 0);
    EXPECT_EQ(r.events(exec::EventKind::TaskStart, "REDESMON").size() >= 2, true) << "REDESMON ran for both";
    r.sim->coupling().setMode(vehicle::PgncsMode::Auto);
    r.runSeconds(0.1);
    r.lpd(LpdDirection::Forward);
    EXPECT_NEAR(r.el(), kEl, 1e-4) << "RESETRPT had re-armed it";
}

TEST(Redesmon, NotInP63) {
    Trap r;
    r.lgc->displayErasable().modreg = Word::fromInt(63);
    r.sim->machine().orChannel(agc::chan::kChan13, agc::ch13::kResetTrap31A);
    r.runSeconds(0.2);
    r.lpd(LpdDirection::Forward);
    EXPECT_EQ(r.el(), 0.0);
    EXPECT_EQ(r.events(exec::EventKind::Interrupt).empty(), false);
    EXPECT_TRUE(r.events(exec::EventKind::TaskQueue, "REDESMON").empty()) << "PITFALL: CHECKMM 64, TCF RESUME";
    // The trap stays disarmed: P64 alone (STARTP64) arms it again.
    r.lgc->displayErasable().modreg = Word::fromInt(64);
    r.lpd(LpdDirection::Forward);
    EXPECT_EQ(r.el(), 0.0);
    r.enterP64();
    r.lpd(LpdDirection::Forward);
    EXPECT_NEAR(r.el(), kEl, 1e-4);
}

TEST(Redesmon, BothArithmeticsCountTheSame) {
    // COUNT'EM's ADS in the double twin: the same increments as the words.
    Trap r;
    r.enterP64();
    for (int i = 0; i < 5; ++i)
        r.lpd(LpdDirection::Forward);
    const double fixedEl = r.el();
    fx::FloatArith::Context c;
    programs::GuidanceErasable<fx::FloatArith> g;
    auto e = fx::decConst<fx::FloatArith, 0, fx::unit::One>(kEl);
    for (int i = 0; i < 5; ++i) {
        auto a = fx::ca(c, e);
        (void)fx::ads(c, a, g.ELINCR1);
    }
    EXPECT_NEAR(g.ELINCR1.toPhysical(), fixedEl, 5.0 / 16384);
}

TEST(PaperRedesignation, CountsAtTheInterruptAndStops15sBeforeTheEndOfThePhase) {
    Trap r("klumpp1968");
    ASSERT_EQ(r.prog->redesignationMode(), programs::RedesignationMode::Paper);
    ASSERT_TRUE(r.g.paperCutoff);
    r.enterP64();
    // The pass's TDISPSET sets TREDES from TTF: in this variant it counts down to TENDAPPR
    // (12 s) + 15 s before the terminus, the cutoff N64 shows the commander.
    auto atTtf = [&](double ttfS) {
        r.g.TTF8 = fx::AgcArith::Dp<14, fx::unit::Cs>::fromPhysical(ttfS * 100 / 8).value;
        fx::AgcArith::Context c;
        programs::tdispset(c, r.g);
        return programs::intOf(r.g.TREDES);
    };
    EXPECT_EQ(atTtf(-100), 100 - 12 - 15);
    r.sim->coupling().clickLpd(LpdDirection::Forward);
    r.runSeconds(0.05);
    EXPECT_NEAR(r.el(), kEl, 1e-4) << "counted in the interrupt, the stick still out of detent";
    r.runSeconds(0.8);
    EXPECT_NEAR(r.el(), kEl, 1e-4) << "once per manipulation";
    r.lpd(LpdDirection::Left);
    EXPECT_NEAR(r.az(), -kAz, 1e-4);
    // TTF -28 s: TREDES 1, still taken.
    EXPECT_EQ(atTtf(-28), 1);
    r.lpd(LpdDirection::Forward);
    EXPECT_NEAR(r.el(), 2 * kEl, 1e-4);
    // TTF -27 s: TREDES 0, the computer takes no more commands.
    EXPECT_EQ(atTtf(-27), 0);
    r.lpd(LpdDirection::Forward);
    EXPECT_NEAR(r.el(), 2 * kEl, 1e-4);
    EXPECT_EQ(r.prog->log().redesmonClicks, 3);
}

// Luminary's TDISPSET for the same TTF (apollo12): TREDES counts down to two passes before
// TCGFAPPR, whatever the end of the phase.
TEST(PaperRedesignation, LuminaryTredesIsUnchanged) {
    Trap r("apollo12");
    ASSERT_FALSE(r.g.paperCutoff);
    r.g.TTF8 = fx::AgcArith::Dp<14, fx::unit::Cs>::fromPhysical(-100.0 * 100 / 8).value;
    fx::AgcArith::Context c;
    programs::tdispset(c, r.g);
    const double tcgf = 8 * r.g.appr.TCGF.toPhysical() / 100;
    EXPECT_EQ(programs::intOf(r.g.TREDES), static_cast<int>(100 - tcgf) - 4);
}

TEST(Descbits, RodClicksCountPlusAndMinusOneAndReleaseQuietly) {
    Trap r;
    auto rodcount = [&] { return r.p66.rodcount.w.toInt(); };
    EXPECT_TRUE(r.sim->coupling().clickRod(vehicle::RodDirection::Up));
    r.runSeconds(0.5);
    EXPECT_EQ(rodcount(), 1);
    EXPECT_TRUE(r.sim->coupling().clickRod(vehicle::RodDirection::Up));
    r.runSeconds(0.5);
    EXPECT_TRUE(r.sim->coupling().clickRod(vehicle::RodDirection::Down));
    r.runSeconds(0.5);
    EXPECT_EQ(rodcount(), 1);
    EXPECT_TRUE(r.sim->coupling().clickRod(vehicle::RodDirection::Down));
    r.runSeconds(0.1);
    EXPECT_FALSE(r.sim->coupling().clickRod(vehicle::RodDirection::Down)) << "still held";
    r.runSeconds(0.5);
    EXPECT_EQ(rodcount(), 0);
    EXPECT_EQ(r.prog->log().rodClicks, 4) << "one KEYRUPT2 per click, none on the release";
    EXPECT_EQ(r.events(exec::EventKind::Alarm).size(), 0u);
}

} // namespace
} // namespace lmg::testing
