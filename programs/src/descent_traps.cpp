// The redesignator trap and the rate-of-descent trap (descent.hpp): PITFALL (RUPT10), REDESMON,
// COUNT'EM and RESETRPT (Luminary099 LUNAR_LANDING_GUIDANCE_EQUATIONS pages 820-822), the paper's
// variant (Klumpp 1968, "Manual Steering"), and MARKRUPT's descent branch to DESCBITS (AOTMARK,
// LLGE page 822).
#include "descent_internal.hpp"

#include <lmg/fixedpoint/basic_code.hpp>

namespace lmg::programs {

namespace descent {

using fixedpoint::AgcArith;
using fixedpoint::FloatArith;

namespace {

constexpr std::uint16_t ALL4BITS = 000063;                    // OCT 00063: channel 31 bits 1, 2, 5, 6
constexpr std::uint16_t PLUS_ELBIT = 02, MINUS_ELBIT = 01;    // +ELBIT = BIT2 (-PITCH), -ELBIT = BIT1 (+PITCH)
constexpr std::uint16_t PLUS_AZBIT = 020, MINUS_AZBIT = 040;  // +AZBIT = BIT5, -AZBIT = BIT6
constexpr int kFirstLookCs = 5, kLookCs = 7;                  // CAF FIVE / TWIDDLE; CAF SEVEN / VARDELAY

/// READ CHAN31 / COM / MASK ALL4BITS: the deflection bits present (channel 31 is inverted).
std::uint16_t deflection(const Executive& x) {
    return static_cast<std::uint16_t>(~readChannel(x, agc::chan::kChan31) & ALL4BITS);
}

/// RESETRPT: CAF BIT12 / EXTEND / WOR CHAN13: RUPT10 is armed again.
Mct resetrpt(Executive& x) {
    x.machine().orChannel(agc::chan::kChan13, agc::ch13::kResetTrap31A);
    return 2 + 1 + 2;
}

/// COUNT'EM's increments for the deflection `bits` (page 821): AZINCR1 -/+ AZEACH for -AZBIT /
/// +AZBIT, ELINCR1 -/+ ELEACH for -ELBIT / +ELBIT, as CA L / MASK / CCS A / CS (CA) EACH / ADS.
template <class A>
Mct countIncrements(DescentPrograms<A>& p, std::uint16_t bits) {
    using namespace lmg::fixedpoint;
    auto& c = p.basicContext();
    auto& g = p.refs().g;
    const Mct start = c.mct();
    const auto AZEACH = decConst<A, 0, u::One>(.03491);       // AZEACH DEC .03491 (2 DEGREES)
    const auto ELEACH = decConst<A, 0, u::One>(.00873);       // ELEACH DEC .00873 (1/2 DEGREE)
    auto one = [&](std::uint16_t bit, bool minus, const auto& each, auto& incr) {
        c.charge(mct::kCa + mct::kMask + mct::kCcs);          // CA L / MASK -AZBIT / CCS A
        if ((bits & bit) == 0) {
            c.charge(mct::kAds);                              // +0 skips the CS: ADS adds +0 (no change)
            return;
        }
        auto a = minus ? cs(c, each) : ca(c, each);           // -AZ CS AZEACH / +AZ CA AZEACH
        (void)ads(c, a, incr);                                //     ADS AZINCR1
    };
    one(MINUS_AZBIT, true, AZEACH, g.AZINCR1);
    one(PLUS_AZBIT, false, AZEACH, g.AZINCR1);
    one(MINUS_ELBIT, true, ELEACH, g.ELINCR1);
    one(PLUS_ELBIT, false, ELEACH, g.ELINCR1);
    if (bits & (MINUS_AZBIT | PLUS_AZBIT)) ++p.log().azimuthClicks;
    if (bits & (MINUS_ELBIT | PLUS_ELBIT)) ++p.log().elevationClicks;
    return c.mct() - start;
}

/// COUNT'EM (page 821): in ATT HOLD (channel 31 bit 13 present) the click is ignored; otherwise
/// the increments of the last sample's bits. Either way RESETRPT.
template <class A>
Mct countem(DescentPrograms<A>& p, Executive& x, std::uint16_t bits) {
    Mct cost = 2 + 1 + 2 + 1 + 2;                             // CAF BIT13 / EXTEND / RAND CHAN31 / EXTEND / BZF RESETRPT
    if (!present(x, agc::chan::kChan31, agc::ch31::kAttitudeHold)) {
        cost += countIncrements(p, bits);
        ++p.log().redesmonClicks;
    }
    return cost + 1 + resetrpt(x);                            // TCF RESETRPT
}

/// REDESMON (page 820), every 70 ms from 50 ms after PITFALL: a click is counted when the stick
/// comes back to detent (bits last look, none this look); ZERLINA allows two empty looks.
template <class A>
class RedesmonTask final : public exec::PhasedTask<int, 1> {
  public:
    static constexpr std::array<std::string_view, 1> kNames = {"REDESMON"};
    explicit RedesmonTask(DescentPrograms<A>& p)
        : PhasedTask("REDESMON", kNames, 0, DescentPrograms<A>::kRedesmonKey), p_(p) {}
    TaskStep step(Executive& x) override {
        auto& b = p_.refs().burn;
        // REDESMON EXTEND / READ 31 / COM / MASK ALL4BITS / XCH ELVIRA / TS L / CCS ELVIRA
        const std::uint16_t now = deflection(x);
        const Word last = b.ELVIRA;
        b.ELVIRA = Word(now);
        Mct cost = 1 + 2 + 2 + 2 + 2 + 2 + 2;
        if (now != 0)                                          // Y: CONTINUE MONITOR (PREMON2 CAF SEVEN / TC VARDELAY)
            return TaskStep::delay(cost + 1 + 2 + 1, kLookCs);
        cost += 2;                                             // CCS L (N: ANY LAST PASS?)
        if (!last.isZero())                                    // Y: COUNT 'EM, RESET RUPT, TERMINATE
            return TaskStep::taskOver(cost + 1 + countem(p_, x, static_cast<std::uint16_t>(last.bits & ALL4BITS)));
        cost += 2;                                             // CCS ZERLINA (HAS ZERLINA REACHED ZERO YET?)
        const int z = b.ZERLINA.toInt();
        if (z > 0) {                                           // N: DIMINISH ZERLINA, CONTINUE (PREMON1 TS ZERLINA)
            b.ZERLINA = Word::fromInt(z - 1);
            return TaskStep::delay(cost + 1 + 2 + 2 + 1, kLookCs);
        }
        return TaskStep::taskOver(cost + resetrpt(x) + 1);     // Y: RESET RUPT. TERMINATE
    }

  private:
    DescentPrograms<A>& p_;
};

/// The paper's variant (Klumpp 1968): the count is taken in the interrupt, for the deflection
/// present when the trap fires; this task only waits for the stick to come back to detent and
/// re-arms the trap then (one count per manipulation).
template <class A>
class PaperRearmTask final : public exec::PhasedTask<int, 1> {
  public:
    static constexpr std::array<std::string_view, 1> kNames = {"PAPERMON"};
    explicit PaperRearmTask(DescentPrograms<A>& p)
        : PhasedTask("PAPERMON", kNames, 0, DescentPrograms<A>::kRedesmonKey), p_(p) {}
    TaskStep step(Executive& x) override {
        if (deflection(x) != 0)
            return TaskStep::delay(12, kLookCs);
        return TaskStep::taskOver(10 + resetrpt(x));
    }

  private:
    DescentPrograms<A>& p_;
};

} // namespace

template <class A>
Mct pitfall(DescentPrograms<A>& p, Executive& x) {
    // PITFALL XCH BANKRUPT / EXTEND / QXCH QRUPT / TC CHECKMM / DEC 64 (IF NOT IN P64, NO REASON TO
    // CONTINUE) / TCF RESUME: the trap then stays disarmed.
    Mct cost = 2 + 1 + 2 + kCheckmm;
    if (p.lgc().majorMode() != 64)
        return cost + 1;
    auto& b = p.refs().burn;
    const std::uint16_t bits = deflection(x);
    if (p.redesignationMode() == RedesignationMode::Paper) {
        // "it is necessary to interrupt the computer when a steering command is received and
        // increment or decrement the azimuth or elevation command count. On the coming pass, the
        // command counts are used ... and then reset to zero" - and "the commander may steer until
        // about 15 sec prior to the end of the phase, when the computer will stop accepting
        // steering commands" (Klumpp 1968, Manual Steering; the design objectives).
        // The cutoff is the one N64 shows: TDISPSET counts TREDES down to it in this variant
        // (GuidanceErasable::paperCutoff), so a click the commander makes while R1 reads more
        // than 0 is counted, and the next pass (RGVGCALC's TREDES test) uses it.
        if (intOf(p.refs().g.TREDES) > 0) {
            cost += countIncrements(p, bits);
            ++p.log().redesmonClicks;
        }
        (void)x.waitlist(kLookCs, std::make_unique<PaperRearmTask<A>>(p));
        return cost + 40;
    }
    b.ELVIRA = Word(bits);                                     // EXTEND / READ CHAN31 / COM / MASK ALL4BITS / TS ELVIRA
    b.ZERLINA = Word::fromInt(2);                              // CAF TWO / TS ZERLINA
    (void)x.waitlist(kFirstLookCs, std::make_unique<RedesmonTask<A>>(p)); // CAF FIVE / TC TWIDDLE / ADRES REDESMON
    return cost + 1 + 2 + 2 + 2 + 2 + 2 + 2 + 2 + 1 + 1;       // TCF RESUME
}

template <class A>
Mct markrupt(DescentPrograms<A>& p, Executive& x) {
    // MARKRUPT TS BANKRUPT; the CDUs and TIME2 into ITEMP1-5; XCH Q / TS QRUPT; CAF OCT34 / EXTEND
    // / RAND NAVKEYIN / CCS A: a mark or mark reject (not modelled: descent takes no marks) /
    // SOMEKEY: CAF OCT140 / EXTEND / RAND NAVKEYIN / EXTEND / BZF +3: no descent bit is ALARM 113.
    Mct cost = 2 + 3 * 4 + 1 + 3 + 3 + 2 + 2 + 2 + 1 + 2 + 2;
    const std::uint16_t ch16 = readChannel(x, agc::chan::kNavkeyin);
    if ((ch16 & 034) != 0)
        return cost + 2 + 1;
    cost += 2 + 1 + 2 + 1 + 2;
    const std::uint16_t rod = ch16 & 0140;
    if (rod == 0) {
        x.alarm(0113);
        return cost + 2 + 20 + 1;
    }
    // TC POSTJUMP / CADR DESCBITS: MASK BIT7 / CCS A / CS TWO / AD ONE / ADS RODCOUNT / TCF RESUME
    // ("BIT 7 MEANS - RATE INCREMENT, BIT 6 + INCREMENT"; TRAP IS RESET WHEN SWITCH IS RELEASED).
    using namespace lmg::fixedpoint;
    auto& c = p.basicContext();
    const Mct start = c.mct();
    const bool minus = (rod & 0100) != 0;
    c.charge(mct::kMask + mct::kCcs);
    auto a = ca(c, countOf<A>(minus ? -1 : 1));                // CS TWO (or CCS's +0) / AD ONE: -1 or +1
    c.charge(mct::kAd);
    (void)ads(c, a, p.refs().p66.rodcount);
    ++p.log().rodClicks;
    return cost + 1 + 24 + (c.mct() - start) + 1;
}

template Mct pitfall<AgcArith>(DescentPrograms<AgcArith>&, Executive&);
template Mct pitfall<FloatArith>(DescentPrograms<FloatArith>&, Executive&);
template Mct markrupt<AgcArith>(DescentPrograms<AgcArith>&, Executive&);
template Mct markrupt<FloatArith>(DescentPrograms<FloatArith>&, Executive&);

} // namespace descent

} // namespace lmg::programs
